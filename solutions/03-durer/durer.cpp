// Lab 03-durer: your file. Book chapter 3, "An Ancient Renderer Made Modern" (§3.1-3.5).
//
// Tasks, in order (handouts/03-durer.md has the details and the pictures):
//   03.1 projectToPicturePlane  the ray from the eye through a point, met with the plane z = 1
//   03.2 viewSquareToUnit       flip x and normalize the view square to [0,1]^2 (Eq. 3.3)
//   03.3 clipToNearPlane,       cut edges at z = nearZ, then draw the edge table on graph paper
//        drawEdgeTable
//   03.4 parseModel             read the tagged model file, naming the line of any error
//   03.5 turntableFrame         turn the model about a vertical axis, one frame of an animation
//
// Each CG_TODO throws "not implemented" until you replace it with your code.
#include "durer.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <type_traits>
#include <vector>

namespace durer {

// Task 03.1 (§3.3): a point p = (x, y, z) with z > 0 is seen at (x/z, y/z) on the plane z = 1.
glm::vec2 projectToPicturePlane(glm::vec3 p) {
    return glm::vec2(p.x / p.z, p.y / p.z); // similar triangles: eye, p, and its foot on z = 1
}

// Task 03.2 (§3.3, Eq. 3.3): flip x, then map the view square onto the unit square:
// view.min.x -> u = 1, view.max.x -> u = 0, view.min.y -> v = 0, view.max.y -> v = 1.
glm::vec2 viewSquareToUnit(glm::vec2 q, const ViewSquare& view) {
    const glm::vec2 size = view.max - view.min;
    return glm::vec2((view.max.x - q.x) / size.x,  // flipped: larger x is further left
                     (q.y - view.min.y) / size.y); // y keeps its direction
}

// Task 03.3 (§3.3.1): projecting both ends of an edge and joining them is only right when the
// whole edge is in front of the eye. Keep the part with z >= nearZ; false if none is left.
bool clipToNearPlane(glm::vec3& a, glm::vec3& b, float nearZ) {
    const bool aIn = a.z >= nearZ, bIn = b.z >= nearZ;
    if (aIn && bIn) return true;    // wholly in front
    if (!aIn && !bIn) return false; // wholly behind the near plane: nothing to draw
    // One end on each side: the crossing a + t (b - a) with z = nearZ. b.z != a.z here.
    const float t = (nearZ - a.z) / (b.z - a.z);
    glm::vec3 cut = a + t * (b - a);
    cut.z = nearZ; // exactly on the plane, whatever the rounding of t
    (aIn ? b : a) = cut;
    return true;
}

// Task 03.3 (§3.3): for each edge (i, j): clip it, project both ends, map them to the unit
// square, scale to millimetres, and draw the segment on the canvas.
void drawEdgeTable(const Model& model, const ViewSquare& view, cg::Canvas& canvas) {
    const glm::vec2 paper(canvas.widthMm(), canvas.heightMm());
    for (size_t i = 0; i < model.edges.size(); ++i) {
        const glm::ivec2 e = model.edges[i];
        glm::vec3 a = model.vertices[e.x], b = model.vertices[e.y];
        if (!clipToNearPlane(a, b, kNearZ)) continue;
        const glm::vec2 pa = viewSquareToUnit(projectToPicturePlane(a), view) * paper;
        const glm::vec2 pb = viewSquareToUnit(projectToPicturePlane(b), view) * paper;
        canvas.segment(pa, pb);
    }
}

// Task 03.4 (§3.5): the file is a sequence of tagged sections, '#' starting a comment:
//   nVerts: N      then vertTable: and N lines "x y z"
//   nEdges: M      then edgeTable: and M lines "i j"   (0-based vertex indices)
// A table's rows may also start with their row number, as the book prints them ("0 x y z",
// "0 i j"): from 0, in order, and then every row of that table or none of them.
// On any problem throw cg::InputError(fileName, lineNumber, "what is wrong").
Model parseModel(std::istream& in, const std::string& fileName) {
    Model model;
    int lineNo = 0;
    std::string line;
    // The next line with something on it, comments removed; false at the end of the file.
    auto next = [&](std::istringstream& words) {
        while (std::getline(in, line)) {
            ++lineNo;
            line = line.substr(0, line.find('#'));
            if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
            words = std::istringstream(line);
            return true;
        }
        return false;
    };
    auto fail = [&](const std::string& what) {
        throw cg::InputError(fileName, std::max(lineNo, 1), what); // an empty file: line 1
    };
    // "tag: count" or "tag:" alone.
    auto expectTag = [&](const std::string& tag, bool withCount) {
        std::istringstream words;
        if (!next(words)) fail("file ends where '" + tag + "' was expected");
        std::string word;
        words >> word;
        if (word != tag) fail("expected '" + tag + "', found '" + word + "'");
        long count = 0;
        if (withCount && !(words >> count)) fail("'" + tag + "' needs a whole number");
        if (withCount && count < 0) fail("'" + tag + "' cannot be negative");
        std::string extra;
        if (words >> extra) fail("unexpected '" + extra + "' after '" + tag + "'");
        return count;
    };
    auto wholeNumber = [](const std::string& word) {
        std::istringstream number(word);
        long value;
        return (number >> value) && number.eof();
    };
    // A row of exactly n numbers of type T, bare or (the book's layout) after its row number.
    // The table's first row decides which: one value more than n, the first a whole number.
    bool numbered = false;
    auto row = [&](auto* values, int n, const char* what, long index, long count,
                   const std::string& table) {
        std::istringstream words;
        if (!next(words))
            fail("file ends after " + std::to_string(index) + " of " + std::to_string(count) +
                 " rows of " + table);
        std::vector<std::string> tokens;
        for (std::string w; words >> w;) tokens.push_back(w);
        const bool looksNumbered = int(tokens.size()) == n + 1 && wholeNumber(tokens[0]);
        if (index == 0) numbered = looksNumbered;
        size_t k0 = 0;
        if (numbered) {
            if (int(tokens.size()) == n)
                fail("a row of " + std::to_string(n) + " values, but the rows of " + table +
                     " are numbered: each is its row number and " + what +
                     " (number every row or none)");
            if (!wholeNumber(tokens[0]))
                fail("'" + tokens[0] + "' is not a row number: the rows of " + table +
                     " are numbered (number every row or none)");
            if (std::stol(tokens[0]) != index)
                fail("row number " + tokens[0] + " where " + std::to_string(index) +
                     " was expected (" + table + " is numbered from 0, in order)");
            k0 = 1;
        }
        for (int k = 0; k < n; ++k) {
            if (k0 + k >= tokens.size())
                fail("expected " + std::string(what) + " in " + table + ", found " +
                     std::to_string(k) + " number(s)" + (numbered ? " after the row number" : ""));
            const std::string& word = tokens[k0 + k];
            std::istringstream number(word);
            if (!(number >> values[k]) || !number.eof() ||
                (std::is_floating_point_v<std::remove_pointer_t<decltype(values)>> &&
                 !std::isfinite(double(values[k]))))
                fail("'" + word + "' is not a " +
                     (std::is_integral_v<std::remove_pointer_t<decltype(values)>>
                          ? "vertex index"
                          : "finite number"));
        }
        if (tokens.size() > k0 + n)
            fail("too many values in a row of " + table + ": '" + tokens[k0 + n] + "'" +
                 (looksNumbered && !numbered
                      ? " (a row number? the table's first row has none: number every row or none)"
                      : ""));
    };

    const long nVerts = expectTag("nVerts:", true);
    expectTag("vertTable:", false);
    for (long i = 0; i < nVerts; ++i) {
        float v[3];
        row(v, 3, "3 numbers (x y z)", i, nVerts, "vertTable");
        model.vertices.emplace_back(v[0], v[1], v[2]);
    }
    const long nEdges = expectTag("nEdges:", true);
    expectTag("edgeTable:", false);
    for (long i = 0; i < nEdges; ++i) {
        long e[2];
        row(e, 2, "2 vertex indices (i j)", i, nEdges, "edgeTable");
        for (long k : e)
            if (k < 0 || k >= nVerts)
                fail("vertex index " + std::to_string(k) + " out of range 0.." +
                     std::to_string(nVerts - 1));
        model.edges.emplace_back(int(e[0]), int(e[1]));
    }
    std::istringstream words;
    if (next(words)) {
        // The line's words, one space apart: its own blanks may hold a '\r' (a CRLF file).
        std::string rest, word;
        while (words >> word) rest += (rest.empty() ? "" : " ") + word;
        fail("unexpected '" + rest + "' after the edge table (wrong nEdges?)");
    }
    return model;
}

// Task 03.5 (§3.5): rotate every vertex by angle 2*pi*frame/frameCount about the vertical axis
// through the centre of the model's bounding box; the edges stay as they are.
Model turntableFrame(const Model& model, int frame, int frameCount) {
    if (frameCount < 1) throw std::invalid_argument("turntableFrame: frameCount must be >= 1");
    Model turned = model;
    if (model.vertices.empty()) return turned;
    glm::vec3 lo = model.vertices[0], hi = lo;
    for (const glm::vec3& v : model.vertices) {
        lo = glm::min(lo, v);
        hi = glm::max(hi, v);
    }
    const glm::vec3 centre = 0.5f * (lo + hi);
    // The angle from the frame number reduced first, so frame n is exactly frame 0.
    const double angle = 2 * M_PI * double(frame % frameCount) / frameCount;
    const float c = float(std::cos(angle)), s = float(std::sin(angle));
    for (glm::vec3& v : turned.vertices) {
        const glm::vec3 d = v - centre;
        v = centre + glm::vec3(c * d.x + s * d.z, d.y, -s * d.x + c * d.z); // R_y(angle) d
    }
    return turned;
}

} // namespace durer

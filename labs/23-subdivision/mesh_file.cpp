// The control-mesh file (given): mesh_file.h says the format.
#include "mesh_file.h"
#include "cg/error.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include <tuple>
#include <utility>

namespace subdiv {

namespace {

// One vertex index as written ("12", "12/3", "12//7", "-1"), turned into a 0-based index.
int vertexIndex(const std::string& word, int vertexCount, const std::string& path, int line) {
    const std::string head = word.substr(0, word.find('/'));
    std::size_t used = 0;
    long index = 0;
    try {
        index = std::stol(head, &used);
    } catch (const std::exception&) {
        used = 0;
    }
    if (head.empty() || used != head.size())
        throw cg::InputError(path, line, "'" + word + "' is not a vertex index");
    if (index < 0) index += vertexCount + 1; // -1 is the last vertex read
    if (index < 1 || index > vertexCount)
        throw cg::InputError(path, line,
                             "vertex " + head + " is not defined (" + std::to_string(vertexCount) +
                                 " so far)");
    return int(index - 1);
}

double number(std::istringstream& in, const std::string& path, int line) {
    std::string word;
    if (!(in >> word)) throw cg::InputError(path, line, "expected 3 numbers (x y z)");
    return cg::finiteNumber(word, path, line);
}

// The surface checks, each naming the line of the face or crease at fault. Edges (from, to,
// line) sorted: an undirected pair in three faces is not a surface; a directed pair written
// twice is two faces that disagree about which side is out.
using Sides = std::vector<std::tuple<int, int, int>>; // (from, to, line of the face)

void checkSurface(const ControlMesh& m, Sides directed, const std::vector<int>& creaseLine,
                  const std::vector<int>& vertexLine, const std::string& path) {
    Sides undirected;
    for (const auto& [from, to, line] : directed)
        undirected.emplace_back(std::min(from, to), std::max(from, to), line);
    std::sort(directed.begin(), directed.end());
    std::sort(undirected.begin(), undirected.end());
    auto edgeName = [](int a, int b) {
        return std::to_string(a + 1) + "-" + std::to_string(b + 1);
    };
    for (std::size_t i = 2; i < undirected.size(); ++i) {
        const auto [a, b, line] = undirected[i];
        if (std::get<0>(undirected[i - 2]) == a && std::get<1>(undirected[i - 2]) == b)
            throw cg::InputError(path, line,
                                 "the edge " + edgeName(a, b) + " is in more than two faces");
    }
    for (std::size_t i = 1; i < directed.size(); ++i) {
        const auto [a, b, line] = directed[i];
        if (std::get<0>(directed[i - 1]) == a && std::get<1>(directed[i - 1]) == b)
            throw cg::InputError(path, std::max(line, std::get<2>(directed[i - 1])),
                                 "the edge " + edgeName(a, b) +
                                     " runs the same way in two faces: one of them is "
                                     "turned inside out");
    }
    for (std::size_t c = 0; c < m.creases.size(); ++c) {
        const int a = std::min(m.creases[c][0], m.creases[c][1]);
        const int b = std::max(m.creases[c][0], m.creases[c][1]);
        if (!std::binary_search(undirected.begin(), undirected.end(), std::make_tuple(a, b, 0),
                                [](const auto& x, const auto& y) {
                                    return std::tie(std::get<0>(x), std::get<1>(x)) <
                                           std::tie(std::get<0>(y), std::get<1>(y));
                                }))
            throw cg::InputError(path, creaseLine[c],
                                 "the crease " + edgeName(a, b) + " is not an edge of a face");
    }
    std::vector<bool> used(m.positions.size(), false);
    for (const std::vector<int>& face : m.faces)
        for (int v : face)
            used[std::size_t(v)] = true;
    for (std::size_t v = 0; v < used.size(); ++v)
        if (!used[v])
            throw cg::InputError(path, vertexLine[v],
                                 "vertex " + std::to_string(v + 1) + " is in no face");
}

} // namespace

ControlMesh readControlMesh(const std::string& path) {
    std::ifstream file(path);
    if (!file) throw cg::InputError(path + ": cannot open the control-mesh file");
    ControlMesh m;
    std::vector<int> creaseLine, vertexLine;
    Sides sides;
    std::string text;
    int line = 0;
    while (std::getline(file, text)) {
        ++line;
        const std::string body = text.substr(0, text.find('#'));
        std::istringstream in(body);
        std::string key;
        if (!(in >> key)) continue;
        if (key == "v") {
            const double x = number(in, path, line), y = number(in, path, line),
                         z = number(in, path, line);
            std::string extra;
            if (in >> extra) // "v x y z w" and vertex colours are not for this lab
                throw cg::InputError(
                    path, line, "a vertex is 3 numbers (x y z); '" + extra + "' is one too many");
            m.positions.emplace_back(x, y, z);
            vertexLine.push_back(line);
        } else if (key == "f") {
            std::vector<int> face;
            std::string word;
            while (in >> word) {
                const int v = vertexIndex(word, int(m.positions.size()), path, line);
                if (std::find(face.begin(), face.end(), v) != face.end())
                    throw cg::InputError(
                        path, line, "vertex " + std::to_string(v + 1) + " is in this face twice");
                face.push_back(v);
            }
            if (face.size() < 3)
                throw cg::InputError(path, line,
                                     "a face needs 3 or more vertices, not " +
                                         std::to_string(face.size()));
            int previous = face.back(); // the side into each corner, the last corner's first
            for (int corner : face) {
                sides.emplace_back(previous, corner, line);
                previous = corner;
            }
            m.faces.push_back(face);
        } else if (key == "crease") {
            std::string a, b, extra;
            if (!(in >> a >> b) || (in >> extra))
                throw cg::InputError(path, line, "a crease is two vertex indices (crease i j)");
            const int i = vertexIndex(a, int(m.positions.size()), path, line);
            const int j = vertexIndex(b, int(m.positions.size()), path, line);
            if (i == j) throw cg::InputError(path, line, "a crease joins two different vertices");
            m.creases.push_back({i, j});
            creaseLine.push_back(line);
        } else if (key == "vn" || key == "vt" || key == "o" || key == "g" || key == "s" ||
                   key == "usemtl" || key == "mtllib") {
            continue;
        } else {
            throw cg::InputError(path, line,
                                 "unknown statement '" + key + "' (v, f and crease are read)");
        }
    }
    if (m.faces.empty()) throw cg::InputError(path, line, "no faces");
    checkSurface(m, std::move(sides), creaseLine, vertexLine, path);
    return m;
}

} // namespace subdiv

// Lab 09-mesh-functions: the given surfaces (surfaces.h says what each is).
#include "surfaces.h"

#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <glm/geometric.hpp>
#include <numbers>
#include <set>
#include <tiny_obj_loader.h>

namespace meshfn {

const char* diagonalName(Diagonal d) {
    switch (d) {
    case Diagonal::Rising:
        return "rising";
    case Diagonal::Falling:
        return "falling";
    case Diagonal::Adaptive:
        return "adaptive";
    }
    return "?";
}

namespace {

// One face corner's index ("3", "-1"): 1-based among the `count` read so far, or negative,
// counted back from the last. Returns the 0-based index; throws naming the line.
int cornerIndex(const std::string& word, int count, const char* what, const char* plural,
                int corner, const std::string& path, int line) {
    int value = 0;
    const char* end = word.data() + word.size();
    const auto [ptr, ec] = std::from_chars(word.data(), end, value);
    if (ec != std::errc() || ptr != end || value == 0)
        throw cg::InputError(path, line,
                             "face corner " + std::to_string(corner) + ": '" + word +
                                 "' is not a " + what + " index (1, 2, ... or -1, -2, ...)");
    const long index = value > 0 ? long(value) - 1 : long(count) + value;
    if (index < 0 || index >= count)
        throw cg::InputError(path, line,
                             "face corner " + std::to_string(corner) + " names " + what + " " +
                                 word + ", but the file has " + std::to_string(count) + " " +
                                 (count == 1 ? std::string(what) : plural) + " before this line");
    return int(index);
}

// Every line checked before tinyobjloader reads the file (it reads "nan" or a missing number as
// 0, and an index out of range without a word): what it then reads is sound.
void checkObjLines(const std::string& path) {
    static const std::set<std::string> known{"v", "vt", "vn",     "f",     "o",
                                             "g", "s",  "usemtl", "mtllib"};
    std::ifstream in(path, std::ios::binary);
    std::string text;
    int vertices = 0, uvs = 0, normals = 0;
    for (int n = 1; std::getline(in, text); ++n) {
        if (!text.empty() && text.back() == '\r') text.pop_back();
        const std::vector<std::string> w = cg::lineWords(text);
        if (w.empty()) continue;
        if (!known.count(w[0]))
            throw cg::InputError(path, n,
                                 "'" + w[0].substr(0, 20) +
                                     "' is not an OBJ statement this lab reads (v, vt, vn, f, "
                                     "o, g, s, usemtl, mtllib)");
        if (w[0] == "v" || w[0] == "vt" || w[0] == "vn") {
            const size_t want = w[0] == "vt" ? 2 : 3;
            if (w.size() - 1 < want)
                throw cg::InputError(path, n,
                                     "'" + w[0] + "' needs " + std::to_string(want) +
                                         " numbers, found " + std::to_string(w.size() - 1) +
                                         " (is the file cut short?)");
            for (size_t k = 1; k < w.size(); ++k)
                cg::finiteNumber(w[k], path, n);
            (w[0] == "v" ? vertices : w[0] == "vt" ? uvs : normals) += 1;
        } else if (w[0] == "f") {
            if (w.size() < 4)
                throw cg::InputError(path, n,
                                     "a face needs at least 3 corners, this one has " +
                                         std::to_string(w.size() - 1) +
                                         " (is the file cut short?)");
            for (size_t k = 1; k < w.size(); ++k) {
                const std::string& c = w[k];
                const size_t s1 = c.find('/');
                if (s1 == std::string::npos || s1 + 1 >= c.size() || c[s1 + 1] == '/')
                    throw cg::InputError(path, n,
                                         "face corner " + std::to_string(k) + " ('" + c +
                                             "') has no texture coordinate: corners are v/vt "
                                             "or v/vt/vn");
                const size_t s2 = c.find('/', s1 + 1);
                cornerIndex(c.substr(0, s1), vertices, "vertex", "vertices", int(k), path, n);
                cornerIndex(
                    c.substr(s1 + 1, s2 == std::string::npos ? std::string::npos : s2 - s1 - 1),
                    uvs, "texture coordinate", "texture coordinates", int(k), path, n);
                if (s2 != std::string::npos)
                    cornerIndex(c.substr(s2 + 1), normals, "normal", "normals", int(k), path, n);
            }
        }
    }
}

} // namespace

CornerMesh readCornerObj(const std::string& path) {
    if (!std::filesystem::is_regular_file(path)) throw cg::InputError(path + ": no such mesh file");
    checkObjLines(path);
    tinyobj::attrib_t attrib;
    std::vector<tinyobj::shape_t> shapes;
    std::vector<tinyobj::material_t> ignored;
    std::string warn, err;
    std::ifstream in(path);
    if (!tinyobj::LoadObj(&attrib, &shapes, &ignored, &warn, &err, &in, nullptr, true))
        throw cg::InputError(
            path + ": " +
            (err.empty() ? "not a readable OBJ file" : err.substr(0, err.find('\n'))));
    CornerMesh m;
    for (size_t i = 0; i + 2 < attrib.vertices.size(); i += 3)
        m.positions.push_back({attrib.vertices[i], attrib.vertices[i + 1], attrib.vertices[i + 2]});
    for (size_t i = 0; i + 1 < attrib.texcoords.size(); i += 2)
        m.uvs.push_back({attrib.texcoords[i], attrib.texcoords[i + 1]});
    for (const glm::dvec3& p : m.positions)
        for (int axis = 0; axis < 3; ++axis)
            if (!std::isfinite(p[axis]))
                throw cg::InputError(path + ": tinyobjloader read a vertex as not finite "
                                            "(an exponent out of range?)");
    for (const tinyobj::shape_t& shape : shapes)
        for (size_t f = 0; f + 2 < shape.mesh.indices.size(); f += 3) {
            glm::ivec3 p, t;
            for (int k = 0; k < 3; ++k) {
                p[k] = shape.mesh.indices[f + size_t(k)].vertex_index;
                t[k] = shape.mesh.indices[f + size_t(k)].texcoord_index;
            }
            m.positionIndex.push_back(p);
            m.uvIndex.push_back(t);
        }
    if (m.positionIndex.empty())
        throw cg::InputError(path + ": no faces (an OBJ mesh needs 'f' lines)");
    return m;
}

CornerMesh cylinderMesh(int around, int rows) {
    CornerMesh m;
    for (int j = 0; j <= rows; ++j)
        for (int i = 0; i < around; ++i) {
            const double a = 2 * std::numbers::pi * i / around;
            // u grows counter-clockwise seen from above, starting at +z (the seam faces +z)
            m.positions.push_back({std::sin(a), -1.0 + 2.0 * j / rows, std::cos(a)});
        }
    for (int j = 0; j <= rows; ++j)
        for (int i = 0; i <= around; ++i)
            m.uvs.push_back({double(i) / around, double(j) / rows});
    auto pos = [&](int i, int j) { return j * around + i % around; }; // column `around` is 0
    auto uv = [&](int i, int j) { return j * (around + 1) + i; };
    for (int j = 0; j < rows; ++j)
        for (int i = 0; i < around; ++i) {
            m.positionIndex.push_back({pos(i, j), pos(i + 1, j), pos(i + 1, j + 1)});
            m.uvIndex.push_back({uv(i, j), uv(i + 1, j), uv(i + 1, j + 1)});
            m.positionIndex.push_back({pos(i, j), pos(i + 1, j + 1), pos(i, j + 1)});
            m.uvIndex.push_back({uv(i, j), uv(i + 1, j + 1), uv(i, j + 1)});
        }
    return m;
}

cg::Image uvTestTexture(int size) {
    cg::Image image(size, size);
    for (int y = 0; y < size; ++y)
        for (int x = 0; x < size; ++x) {
            const int ci = x * 8 / size, cj = 7 - y * 8 / size; // cell, counted up from v = 0
            // hue around the colour wheel with u, as three offset cosines
            const double h = 2 * std::numbers::pi * ci / 8.0;
            const glm::dvec3 hue(0.5 + 0.5 * std::cos(h), 0.5 + 0.5 * std::cos(h - 2.094),
                                 0.5 + 0.5 * std::cos(h + 2.094));
            const double bright = (0.15 + 0.85 * (cj + 1) / 8.0) * ((ci + cj) % 2 ? 0.7 : 1.0);
            // a dark mark in each cell's upper-left corner: which way is up, which way is u
            const double fx = double(x * 8 % size) / size, fy = double(y * 8 % size) / size;
            const bool mark = fx < 0.3 && fy < 0.3 && (fx < 0.12 || fy < 0.12);
            image.setRgb(x, y, mark ? glm::vec3(0.02f) : glm::vec3(hue * hue * bright));
        }
    return image;
}

double ridge(glm::dvec2 p) {
    return std::exp(-8.0 * (p.x - p.y) * (p.x - p.y));
}

double crossedRidges(glm::dvec2 p) {
    return std::max(ridge(p), 0.8 * std::exp(-20.0 * (p.x + p.y - 1) * (p.x + p.y - 1)));
}

} // namespace meshfn

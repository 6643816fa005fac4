// Lab 09-mesh-functions: the given surfaces (surfaces.h says what each is).
#include "surfaces.h"

#include <cg/mesh_io.h>
#include <cmath>
#include <glm/geometric.hpp>
#include <map>
#include <numbers>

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

// The file through the kit's reader (cg/mesh_io.h: every line checked, then tinyobjloader),
// which gives each triangle corner its own uv; equal uvs become one entry, as a file that
// wrote each once would have them.
CornerMesh readCornerObj(const std::string& path) {
    const cg::MeshFile file = cg::readMeshFile(path, {.textureCoordinates = true});
    if (!file.polylines.empty())
        throw cg::InputError(path + ": has lines ('l'), which this lab does not read");
    CornerMesh m;
    m.positions = file.mesh.positions;
    m.positionIndex = file.mesh.triangles;
    std::map<std::pair<double, double>, int> seen;
    for (std::size_t t = 0; t < file.mesh.triangles.size(); ++t) {
        glm::ivec3 uv;
        for (int k = 0; k < 3; ++k) {
            const glm::dvec2 c = file.cornerUVs[3 * t + std::size_t(k)];
            const auto [it, added] = seen.try_emplace({c.x, c.y}, int(m.uvs.size()));
            if (added) m.uvs.push_back(c);
            uv[k] = it->second;
        }
        m.uvIndex.push_back(uv);
    }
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

// Lab 25-mesh-processing (given): shapes.h says what each surface is.
#include "shapes.h"

#include <cmath>
#include <glm/geometric.hpp>
#include <map>
#include <numbers>
#include <set>
#include <utility>

namespace mp {

TriMesh bumpySphere(int levels, double height) {
    TriMesh m = icosphere(levels);
    for (glm::dvec3& p : m.positions) {
        const double around = std::atan2(p.y, p.x), up = std::acos(std::clamp(p.z, -1.0, 1.0));
        p *= 1.0 + height * std::sin(4 * around) * std::sin(3 * up);
    }
    return m;
}

TriMesh torus(int n, int m) {
    TriMesh t;
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < m; ++j) {
            const double u = 2 * std::numbers::pi * i / n, v = 2 * std::numbers::pi * j / m;
            const double r = 1.0 + 0.4 * std::cos(v);
            t.positions.push_back({r * std::cos(u), r * std::sin(u), 0.4 * std::sin(v)});
        }
    auto at = [&](int i, int j) { return (i % n) * m + (j % m); };
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < m; ++j) {
            t.triangles.push_back({at(i, j), at(i + 1, j), at(i + 1, j + 1)});
            t.triangles.push_back({at(i, j), at(i + 1, j + 1), at(i, j + 1)});
        }
    return t;
}

TriMesh plate(int w, int h, const std::vector<glm::ivec2>& holes) {
    const std::set<std::pair<int, int>> out = [&] {
        std::set<std::pair<int, int>> s;
        for (const glm::ivec2& c : holes) s.insert({c.x, c.y});
        return s;
    }();
    auto solid = [&](int x, int y, int z) {
        return z == 0 && x >= 0 && y >= 0 && x < w && y < h && !out.count({x, y});
    };
    TriMesh m;
    std::map<std::tuple<int, int, int>, int> index;
    auto vertex = [&](glm::ivec3 p) {
        const auto k = std::make_tuple(p.x, p.y, p.z);
        const auto it = index.find(k);
        if (it != index.end()) return it->second;
        m.positions.push_back(glm::dvec3(p));
        return index[k] = int(m.positions.size()) - 1;
    };
    for (int x = 0; x < w; ++x)
        for (int y = 0; y < h; ++y) {
            if (!solid(x, y, 0)) continue;
            for (int axis = 0; axis < 3; ++axis)
                for (int side = -1; side <= 1; side += 2) {
                    glm::ivec3 n(0);
                    n[axis] = side;
                    if (solid(x + n.x, y + n.y, n.z)) continue;
                    // The cube's face on that side, counter-clockwise seen from outside.
                    const int u = (axis + 1) % 3, v = (axis + 2) % 3;
                    glm::ivec3 base(x, y, 0);
                    if (side > 0) base[axis] += 1;
                    glm::ivec3 du(0), dv(0);
                    du[u] = 1;
                    dv[v] = 1;
                    glm::ivec3 c[4] = {base, base + du, base + du + dv, base + dv};
                    if (side < 0) std::swap(c[1], c[3]);
                    const int a = vertex(c[0]), b = vertex(c[1]), cc = vertex(c[2]), d = vertex(c[3]);
                    m.triangles.push_back({a, b, cc});
                    m.triangles.push_back({a, cc, d});
                }
        }
    return m;
}

TriMesh tube(int n, int m) {
    TriMesh t;
    for (int j = 0; j <= m; ++j)
        for (int i = 0; i < n; ++i) {
            const double a = 2 * std::numbers::pi * i / n;
            t.positions.push_back({std::cos(a), std::sin(a), 2.0 * j / m - 1.0});
        }
    auto at = [&](int i, int j) { return j * n + (i % n); };
    for (int j = 0; j < m; ++j)
        for (int i = 0; i < n; ++i) {
            t.triangles.push_back({at(i, j), at(i + 1, j), at(i + 1, j + 1)});
            t.triangles.push_back({at(i, j), at(i + 1, j + 1), at(i, j + 1)});
        }
    return t;
}

TriMesh grid(int nx, int ny, double jitter) {
    TriMesh m;
    for (int j = 0; j <= ny; ++j)
        for (int i = 0; i <= nx; ++i) {
            const bool inside = 0 < i && i < nx && 0 < j && j < ny;
            m.positions.push_back({i + (inside ? jitter * std::sin(3.1 * i + 1.7 * j) : 0.0),
                                   j + (inside ? jitter * std::cos(2.3 * i - 1.1 * j) : 0.0), 0.0});
        }
    auto at = [nx](int i, int j) { return j * (nx + 1) + i; };
    for (int j = 0; j < ny; ++j)
        for (int i = 0; i < nx; ++i) {
            m.triangles.push_back({at(i, j), at(i + 1, j), at(i + 1, j + 1)});
            m.triangles.push_back({at(i, j), at(i + 1, j + 1), at(i, j + 1)});
        }
    return m;
}

TriMesh withNoise(TriMesh mesh, double amplitude, std::uint32_t seed) {
    auto hash = [](std::uint32_t x) {
        x ^= x >> 16;
        x *= 0x7feb352dU;
        x ^= x >> 15;
        x *= 0x846ca68bU;
        x ^= x >> 16;
        return x;
    };
    for (std::size_t v = 0; v < mesh.positions.size(); ++v)
        for (int c = 0; c < 3; ++c) {
            const std::uint32_t h = hash(std::uint32_t(v) * 3u + std::uint32_t(c) + seed * 0x9e3779b9U);
            mesh.positions[v][c] += amplitude * (2.0 * (h / 4294967296.0) - 1.0);
        }
    return mesh;
}

} // namespace mp

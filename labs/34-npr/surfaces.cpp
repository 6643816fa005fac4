// Lab 34-npr: the lab's meshes (given). See surfaces.h.
#include "surfaces.h"

#include "cg/error.h"
#include "cg/mesh_io.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <glm/geometric.hpp>
#include <map>
#include <numbers>
#include <stdexcept>
#include <tuple>
#include <utility>

namespace npr {

namespace {

constexpr double kPi = std::numbers::pi;

// A quad a b c d (counter-clockwise from the front) as two triangles, cut along a-c.
void addQuad(cg::TriMesh& m, int a, int b, int c, int d) {
    m.triangles.push_back({a, b, c});
    m.triangles.push_back({a, c, d});
}

void checkCount(int n, int least, const char* what) {
    if (n < least)
        throw std::invalid_argument(std::string(what) + " must be at least " +
                                    std::to_string(least));
}

} // namespace

cg::TriMesh uvSphere(int slices, int stacks) {
    checkCount(slices, 3, "slices");
    checkCount(stacks, 2, "stacks");
    cg::TriMesh m;
    m.positions.push_back({0, 0, 1}); // 0: the north pole
    for (int i = 1; i < stacks; ++i) {
        const double theta = kPi * i / stacks;
        for (int j = 0; j < slices; ++j) {
            const double phi = 2 * kPi * j / slices;
            m.positions.push_back(
                {std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi), std::cos(theta)});
        }
    }
    const int south = int(m.positions.size());
    m.positions.push_back({0, 0, -1});
    auto ring = [&](int i, int j) { return 1 + (i - 1) * slices + (j % slices); };
    for (int j = 0; j < slices; ++j) {
        m.triangles.push_back({0, ring(1, j), ring(1, j + 1)});
        for (int i = 1; i + 1 < stacks; ++i)
            addQuad(m, ring(i, j), ring(i + 1, j), ring(i + 1, j + 1), ring(i, j + 1));
        m.triangles.push_back({south, ring(stacks - 1, j + 1), ring(stacks - 1, j)});
    }
    return m;
}

cg::TriMesh hemisphere(int slices, int stacks) {
    checkCount(stacks, 1, "stacks");
    const cg::TriMesh full = uvSphere(slices, 2 * stacks);
    // The north cap: the pole, rings 1..stacks (the last is the equator), and the triangles of
    // the first stacks bands (slices per band, each band's triangles in order per slice).
    cg::TriMesh m;
    const int keep = 1 + stacks * slices;
    m.positions.assign(full.positions.begin(), full.positions.begin() + keep);
    for (const glm::ivec3& t : full.triangles)
        if (t.x < keep && t.y < keep && t.z < keep) m.triangles.push_back(t);
    return m;
}

cg::TriMesh torus(double R, double r, int major, int minor) {
    checkCount(major, 3, "major");
    checkCount(minor, 3, "minor");
    cg::TriMesh m;
    for (int i = 0; i < major; ++i) {
        const double theta = 2 * kPi * i / major;
        for (int j = 0; j < minor; ++j) {
            const double phi = 2 * kPi * j / minor;
            const double rho = R + r * std::cos(phi);
            m.positions.push_back({rho * std::cos(theta), rho * std::sin(theta), r * std::sin(phi)});
        }
    }
    // Exact zeros where the formulas give them in exact arithmetic (sin 2 pi j / minor at
    // j = minor / 2), so that equators lie exactly in z = 0.
    for (glm::dvec3& p : m.positions)
        if (std::abs(p.z) < 1e-15 * r) p.z = 0;
    auto at = [&](int i, int j) { return (i % major) * minor + (j % minor); };
    for (int i = 0; i < major; ++i)
        for (int j = 0; j < minor; ++j)
            addQuad(m, at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j + 1));
    return m;
}

cg::TriMesh cube() {
    cg::TriMesh m;
    for (int k = 0; k < 8; ++k)
        m.positions.push_back({k & 1 ? 1.0 : -1.0, k & 2 ? 1.0 : -1.0, k & 4 ? 1.0 : -1.0});
    addQuad(m, 1, 3, 7, 5); // x = +1
    addQuad(m, 0, 4, 6, 2); // x = -1
    addQuad(m, 2, 6, 7, 3); // y = +1
    addQuad(m, 0, 1, 5, 4); // y = -1
    addQuad(m, 4, 5, 7, 6); // z = +1
    addQuad(m, 0, 2, 3, 1); // z = -1
    return m;
}

cg::TriMesh flatGrid(int n) {
    checkCount(n, 1, "n");
    cg::TriMesh m;
    for (int i = 0; i <= n; ++i)
        for (int j = 0; j <= n; ++j)
            m.positions.push_back({-1 + 2.0 * j / n, -1 + 2.0 * i / n, 0});
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) {
            const int a = i * (n + 1) + j;
            addQuad(m, a, a + 1, a + n + 2, a + n + 1);
        }
    return m;
}

cg::TriMesh foldedSheet(double foldDegrees) {
    const double a = foldDegrees * kPi / 180;
    cg::TriMesh m;
    m.positions = {{-1, 0, 0}, {0, 0, 0}, {std::cos(a), 0, std::sin(a)},
                   {-1, 1, 0}, {0, 1, 0}, {std::cos(a), 1, std::sin(a)}};
    addQuad(m, 0, 1, 4, 3);
    addQuad(m, 1, 2, 5, 4);
    return m;
}

cg::TriMesh lathe(const std::vector<glm::dvec2>& profile, int slices) {
    checkCount(slices, 3, "slices");
    checkCount(int(profile.size()), 2, "a profile's points");
    cg::TriMesh m;
    std::vector<int> first; // each profile point's first vertex
    for (const glm::dvec2& p : profile) {
        first.push_back(int(m.positions.size()));
        if (p.x == 0) {
            m.positions.push_back({0, p.y, 0});
            continue;
        }
        for (int j = 0; j < slices; ++j) {
            const double phi = 2 * kPi * j / slices;
            // Counter-clockwise seen from above (+y), so that the outside is the front.
            m.positions.push_back({p.x * std::cos(phi), p.y, -p.x * std::sin(phi)});
        }
    }
    auto at = [&](std::size_t k, int j) {
        return profile[k].x == 0 ? first[k] : first[k] + j % slices;
    };
    for (std::size_t k = 0; k + 1 < profile.size(); ++k)
        for (int j = 0; j < slices; ++j) {
            const int a = at(k, j), b = at(k, j + 1), c = at(k + 1, j + 1), d = at(k + 1, j);
            if (profile[k].x == 0)
                m.triangles.push_back({a, c, d});
            else if (profile[k + 1].x == 0)
                m.triangles.push_back({a, b, c});
            else
                addQuad(m, a, b, c, d);
        }
    return m;
}

std::vector<glm::dvec2> vaseProfile() {
    // From the bottom's centre up: a foot with a sharp rim, a waist (a valley where it meets the
    // foot), a round belly, a neck and a flared lip, open at the top.
    std::vector<glm::dvec2> p = {{0.0, -1.0}, {0.55, -1.0}, {0.62, -0.9}, {0.40, -0.82}};
    for (int k = 0; k <= 10; ++k) { // the belly: part of a circle
        const double a = -0.45 * kPi + 0.8 * kPi * k / 10;
        p.push_back({0.42 + 0.42 * std::cos(a), 0.0 + 0.5 * std::sin(a)});
    }
    p.insert(p.end(), {{0.30, 0.62}, {0.28, 0.78}, {0.45, 0.95}, {0.50, 1.0}});
    return p;
}

// The kit's reader (cg/mesh_io.h) checks the file line by line; corners at one position are
// then welded into one vertex, and each problem names the line of its face.
cg::TriMesh readMesh(const std::string& path) {
    const cg::MeshFile file = cg::readMeshFile(path, {.faces = true});
    auto lineOf = [&](std::size_t t) { return file.faceLine[std::size_t(file.faceOfTriangle[t])]; };
    cg::TriMesh m;
    std::map<std::tuple<double, double, double>, int> index;
    for (std::size_t f = 0; f < file.mesh.triangles.size(); ++f) {
        const glm::ivec3 corners = file.mesh.triangles[f];
        glm::ivec3 tri;
        glm::dvec3 p[3];
        for (int k = 0; k < 3; ++k) {
            p[k] = file.mesh.positions[std::size_t(corners[k])];
            const auto key = std::make_tuple(p[k].x, p[k].y, p[k].z);
            auto [it, added] = index.try_emplace(key, int(m.positions.size()));
            if (added) m.positions.push_back(p[k]);
            tri[k] = it->second;
        }
        if (tri.x == tri.y || tri.y == tri.z || tri.z == tri.x ||
            glm::length(glm::cross(p[1] - p[0], p[2] - p[0])) == 0)
            throw cg::InputError(path, lineOf(f),
                                 "the triangle is degenerate (its corners are on one line)");
        m.triangles.push_back(tri);
    }
    // An edge may have one triangle (the rim of an open mesh) or two; a third is a surface
    // this lab's lines are not defined on.
    std::map<std::pair<int, int>, int> facesOnEdge;
    std::size_t f = 0;
    for (const glm::ivec3& t : m.triangles) {
        for (const auto& side : {std::minmax(t.x, t.y), std::minmax(t.y, t.z), std::minmax(t.z, t.x)})
            if (++facesOnEdge[side] == 3)
                throw cg::InputError(path, lineOf(f),
                                     "a third triangle on one edge (the mesh is not a manifold)");
        ++f;
    }
    return m;
}

} // namespace npr

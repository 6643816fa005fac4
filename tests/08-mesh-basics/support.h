// Lab 08-mesh-basics: what the tests share. The reference is OpenMesh 9 (libopenmesh-dev): the
// same triangles added face by face to its half-edge TriMesh, which refuses a face that would
// make an edge non-manifold or run an edge the same way twice ("complex edge"), and then tells
// its boundary loops, which vertices are not manifold, each face's neighbours, V - E + F, and
// whether and how it collapses or flips an edge (is_collapse_ok, collapse, is_flip_ok, flip).
// OpenMesh's side lives in openmesh_reference_test.cpp, the one file that includes its headers.
#pragma once
#include "cg/mesh_io.h"
#include "cg/testing.h"
#include "mesh_basics.h"
#include "pictures.h"
#include "study.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <gtest/gtest.h>
#include <map>
#include <numbers>
#include <set>
#include <string>
#include <vector>

namespace mbtest {

using mb::TriMesh;

// ---------------------------------------------------------------- meshes

inline TriMesh dataMesh(const std::string& name) {
    return cg::loadMesh(std::string(CG_LAB_DATA_DIR) + "/" + name);
}

// An nx x ny grid of squares in the plane z = 0 (facing +z), each cut along (i, j)-(i+1, j+1),
// the x positions nudged so that no two edges are the same length.
inline TriMesh grid(int nx, int ny) {
    TriMesh m;
    for (int j = 0; j <= ny; ++j)
        for (int i = 0; i <= nx; ++i)
            m.positions.push_back({i + (0 < i && i < nx ? 0.13 * std::sin(3.1 * i + 1.7 * j) : 0.0),
                                   j, 0.0});
    auto at = [nx](int i, int j) { return j * (nx + 1) + i; };
    for (int j = 0; j < ny; ++j)
        for (int i = 0; i < nx; ++i) {
            m.triangles.push_back({at(i, j), at(i + 1, j), at(i + 1, j + 1)});
            m.triangles.push_back({at(i, j), at(i + 1, j + 1), at(i, j + 1)});
        }
    return m;
}

// The icosahedron split `levels` times (every triangle into four), on the unit sphere: closed,
// V - E + F = 2, every vertex of valence 5 or 6 (the framework's, cg/mesh.h).
using cg::icosphere;

// A tetrahedron, faces outward.
inline TriMesh tetrahedron() {
    return {{{1, 1, 1}, {1, -1, -1}, {-1, 1, -1}, {-1, -1, 1}},
            {{0, 1, 2}, {0, 3, 1}, {0, 2, 3}, {1, 3, 2}},
            {}};
}

// Two triangles that meet at vertex 0 only: a bow-tie.
inline TriMesh bowTie() {
    return {{{0, 0, 0}, {1, 0.5, 0}, {1, -0.5, 0}, {-1, -0.5, 0}, {-1, 0.5, 0}},
            {{0, 2, 1}, {0, 4, 3}},
            {}};
}

inline TriMesh flipped(TriMesh m, std::size_t t) {
    std::swap(m.triangles[t].y, m.triangles[t].z);
    return m;
}

// ---------------------------------------------------------------- comparing results

// A triangle by its corners' positions, rotated to start at the smallest (orientation kept).
using Shape = std::array<std::array<double, 3>, 3>;

inline std::vector<Shape> shapes(const std::vector<std::array<glm::dvec3, 3>>& tris) {
    std::vector<Shape> out;
    for (const auto& t : tris) {
        Shape s;
        for (int k = 0; k < 3; ++k) s[std::size_t(k)] = {t[std::size_t(k)].x, t[std::size_t(k)].y, t[std::size_t(k)].z};
        std::rotate(s.begin(), std::min_element(s.begin(), s.end()), s.end());
        out.push_back(s);
    }
    std::sort(out.begin(), out.end());
    return out;
}

inline std::vector<Shape> shapes(const TriMesh& m) {
    std::vector<std::array<glm::dvec3, 3>> tris;
    for (const glm::ivec3& t : m.triangles)
        tris.push_back({m.positions[std::size_t(t.x)], m.positions[std::size_t(t.y)],
                        m.positions[std::size_t(t.z)]});
    return shapes(tris);
}

inline std::string edgeList(const std::vector<glm::ivec2>& edges) {
    std::string s;
    for (const glm::ivec2& e : edges) s += (s.empty() ? "" : " ") + std::to_string(e.x) + "-" + std::to_string(e.y);
    return s.empty() ? "none" : s;
}

inline std::string intList(const std::vector<int>& v) {
    std::string s;
    for (int x : v) s += (s.empty() ? "" : " ") + std::to_string(x);
    return s.empty() ? "none" : s;
}

inline bool hasRepeatedCorner(const TriMesh& m) {
    for (const glm::ivec3& t : m.triangles)
        if (t.x == t.y || t.y == t.z || t.z == t.x) return true;
    return false;
}

// ---------------------------------------------------------------- OpenMesh's view

struct OmView {
    std::vector<int> refused;             // faces OpenMesh's add_face refused, in order
    int vertices = 0, edges = 0, faces = 0;
    int euler = 0;                        // V - E + F of what it holds
    std::vector<int> loopLengths;         // its boundary loops' lengths, sorted
    std::vector<glm::ivec2> boundary;     // each boundary edge as the face beside it runs, sorted
    std::vector<int> nonmanifoldVertices; // !is_manifold, sorted
    std::vector<glm::ivec3> neighbours;   // per face (all added): the face across corner k -> k + 1
};

OmView openMeshView(const TriMesh& mesh);

// Whether OpenMesh's is_collapse_ok allows the collapse of b into a (its halfedge b -> a), and,
// when it does, the triangles after collapse(b -> a) with a moved to `to`, as shapes.
struct OmEdit {
    bool ok = false;
    std::vector<Shape> after;
};
OmEdit openMeshCollapse(const TriMesh& mesh, int a, int b, glm::dvec3 to);
// The same for is_flip_ok and flip of the edge (a, b).
OmEdit openMeshFlip(const TriMesh& mesh, int a, int b);

// The hint every failing comparison with OpenMesh ends with.
inline std::string omHint(const std::string& section) {
    return " (OpenMesh's half-edge mesh of the same triangles disagrees; reread " + section + ")";
}

} // namespace mbtest

// Lab 25-mesh-processing: what the tests share. The references are the field's own libraries:
// OpenMesh 9 (libopenmesh-dev) gives the half-edge view of the same triangles (valences and
// one-rings, boundary loops, V, E, F), and meshoptimizer 0.18 (libmeshoptimizer-dev) gives the
// simplification (meshopt_simplify), the cache analysis (meshopt_analyzeVertexCache) and the
// cache order (meshopt_optimizeVertexCache) the student's are held to. Their sides live in
// references_test.cpp, the one file that includes their headers.
#pragma once
#include "cg/mesh_io.h"
#include "cg/testing.h"
#include "distance.h"
#include "mesh_processing.h"
#include "pictures.h"
#include "shapes.h"

#include <algorithm>
#include <cmath>
#include <gtest/gtest.h>
#include <string>
#include <vector>

namespace mptest {

using mp::TriMesh;

inline TriMesh dataMesh(const std::string& name) {
    return cg::loadMesh(std::string(CG_LAB_DATA_DIR) + "/" + name);
}

// Two triangles sharing vertex 0 only, both with boundary: a bow-tie.
inline TriMesh bowTie() {
    return {{{0, 0, 0}, {1, 0.5, 0}, {1, -0.5, 0}, {-1, -0.5, 0}, {-1, 0.5, 0}},
            {{0, 2, 1}, {0, 4, 3}},
            {}};
}

// Two closed cones of n triangles on one apex (vertex 0): a bow-tie whose fans are both closed,
// so no boundary edge shows it.
inline TriMesh doubleCone(int n) {
    TriMesh m;
    m.positions.push_back({0, 0, 0});
    for (int side = 0; side < 2; ++side) {
        const int base = int(m.positions.size());
        for (int i = 0; i < n; ++i) {
            const double a = 2 * 3.141592653589793 * i / n;
            m.positions.push_back({std::cos(a), std::sin(a), side ? -1.0 : 1.0});
        }
        m.positions.push_back({0, 0, side ? -1.0 : 1.0});
        const int cap = int(m.positions.size()) - 1;
        for (int i = 0; i < n; ++i) {
            const int a = base + i, b = base + (i + 1) % n;
            if (side) {
                m.triangles.push_back({0, a, b});
                m.triangles.push_back({cap, b, a});
            } else {
                m.triangles.push_back({0, b, a});
                m.triangles.push_back({cap, a, b});
            }
        }
    }
    return m;
}

// Two meshes as one (b's indices moved past a's positions).
inline TriMesh joined(TriMesh a, const TriMesh& b) {
    const int n = int(a.positions.size());
    a.positions.insert(a.positions.end(), b.positions.begin(), b.positions.end());
    for (const glm::ivec3& t : b.triangles) a.triangles.push_back(t + glm::ivec3(n));
    return a;
}

// The triangles in a scrambled but fixed order (a bad order for any cache).
inline std::vector<glm::ivec3> shuffled(std::vector<glm::ivec3> t) {
    for (std::size_t i = t.size(); i > 1; --i) {
        const std::size_t j = (i * 2654435761u + 12345u) % i;
        std::swap(t[i - 1], t[j]);
    }
    return t;
}

// ---------------------------------------------------------------- OpenMesh's view

struct OmView {
    std::vector<int> refused;       // faces OpenMesh's add_face refused, in order
    int vertices = 0;               // not isolated
    int edges = 0, faces = 0;
    std::vector<int> loopLengths;   // its boundary loops' lengths, sorted
    int components = 0;             // faces joined across edges
    std::vector<int> valence;       // per vertex
    std::vector<std::vector<int>> ring; // per vertex: vv_range from its halfedge_handle
    std::vector<char> boundary;     // per vertex: is_boundary
};
OmView openMeshView(const TriMesh& mesh);

inline std::string omHint(const std::string& section) {
    return " (OpenMesh's half-edge mesh of the same triangles disagrees; reread " + section + ")";
}

// ---------------------------------------------------------------- meshoptimizer's

// meshopt_simplify to at most `target` triangles with no error bound, the unused positions
// dropped.
TriMesh meshoptSimplify(const TriMesh& mesh, int target);
// meshopt_analyzeVertexCache(..., cacheSize, 0, 0).acmr: a FIFO cache with no warps.
double meshoptAcmr(const std::vector<glm::ivec3>& triangles, int vertexCount, int cacheSize);
// meshopt_optimizeVertexCache's order of the triangles.
std::vector<glm::ivec3> meshoptOrder(const std::vector<glm::ivec3>& triangles, int vertexCount);

// ---------------------------------------------------------------- checks

// Why the half-edge structure is inconsistent, or empty: twins, next and prev, faces, outgoing.
std::string halfEdgeProblem(const mp::HalfEdgeMesh& h, const TriMesh& mesh);

// The ring rotated to start at its smallest vertex (for an interior vertex, whose start is free).
inline std::vector<int> fromSmallest(std::vector<int> ring) {
    if (!ring.empty()) std::rotate(ring.begin(), std::min_element(ring.begin(), ring.end()), ring.end());
    return ring;
}

inline std::string intList(const std::vector<int>& v) {
    std::string s;
    for (int x : v) s += (s.empty() ? "" : " ") + std::to_string(x);
    return s.empty() ? "none" : s;
}

// The message of the NotManifold that f throws, or "" when it throws none.
template <typename F> std::string notManifoldMessage(F&& f) {
    try {
        f();
    } catch (const mp::NotManifold& e) {
        return e.what();
    }
    return "";
}

} // namespace mptest

// Lab 23-subdivision: what the tests share. The reference is OpenSubdiv 3.5 (Far): its
// TopologyRefiner refines the same control mesh uniformly, PrimvarRefiner interpolates the
// positions level by level and applies its limit masks, all in double. Catmull-Clark with
// boundary edges and corners sharp (VTX_BOUNDARY_EDGE_AND_CORNER) and creases of infinite
// sharpness: the rules subdivision.h states. The tests' own edge tables and face points (for
// the tasks that take them as input) are built here from the definitions, not by your code.
#pragma once
#include "cg/testing.h"
#include "mesh_file.h"
#include "pictures.h"
#include "subdivision.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <glm/geometric.hpp>
#include <gtest/gtest.h>
#include <map>
#include <memory>
#include <numbers>
#include <string>
#include <vector>

namespace sdtest {

using subdiv::ControlMesh;
using subdiv::Point;

// The published tolerance: 1e-5 of the mesh's bounding-box diagonal.
constexpr double kTolerance = 1e-5;

// ---------------------------------------------------------------- meshes

inline ControlMesh dataMesh(const std::string& name) {
    return subdiv::readControlMesh(std::string(CG_LAB_DATA_DIR) + "/" + name);
}

// An open disk of n quads around one interior vertex of valence n (vertex 0, lifted), with a
// ring of 2n vertices; the ring's odd vertices are each in one quad: boundary corners.
inline ControlMesh fan(int n, double lift = 0.4) {
    ControlMesh m;
    m.positions.push_back({0, lift, 0});
    for (int k = 0; k < 2 * n; ++k) {
        const double a = std::numbers::pi * k / n, r = k % 2 ? 1.3 : 1.0;
        m.positions.push_back({r * std::cos(a), 0.1 * std::sin(3 * a), -r * std::sin(a)});
    }
    for (int i = 0; i < n; ++i)
        m.faces.push_back({0, 1 + 2 * i, 1 + 2 * i + 1, 1 + (2 * i + 2) % (2 * n)});
    return m;
}

// The cube with `creases` of its edges (as vertex pairs of cube.obj) infinitely sharp.
inline ControlMesh cubeWith(std::vector<std::array<int, 2>> creases) {
    ControlMesh m = dataMesh("cube.obj");
    m.creases = std::move(creases);
    return m;
}

inline double diagonal(const std::vector<Point>& p) {
    Point lo(1e300), hi(-1e300);
    for (const Point& q : p) {
        lo = glm::min(lo, q);
        hi = glm::max(hi, q);
    }
    return std::max(glm::distance(lo, hi), 1e-300);
}

// ---------------------------------------------------------------- the tests' own topology

struct TestEdge {
    int a, b;               // a < b
    std::vector<int> faces; // in face order
};

// Every edge once, sorted by (a, b), with the faces that have it.
inline std::vector<TestEdge> testEdges(const ControlMesh& m) {
    std::map<std::pair<int, int>, std::vector<int>> faces;
    for (std::size_t f = 0; f < m.faces.size(); ++f)
        for (std::size_t i = 0; i < m.faces[f].size(); ++i) {
            const int a = m.faces[f][i], b = m.faces[f][(i + 1) % m.faces[f].size()];
            faces[{std::min(a, b), std::max(a, b)}].push_back(int(f));
        }
    std::vector<TestEdge> out;
    for (auto& [k, fs] : faces)
        out.push_back({k.first, k.second, fs});
    return out;
}

// The EdgeTable subdivision.h describes, built from testEdges: the input of Tasks 23.4 and
// 23.5 in their tests, so that those tests do not depend on your Task 23.2.
inline subdiv::EdgeTable testEdgeTable(const ControlMesh& m) {
    const std::vector<TestEdge> edges = testEdges(m);
    subdiv::EdgeTable t;
    std::map<std::pair<int, int>, int> edgeAt;
    for (const TestEdge& e : edges) {
        bool crease = false;
        for (const auto& c : m.creases)
            crease |= std::min(c[0], c[1]) == e.a && std::max(c[0], c[1]) == e.b;
        edgeAt[{e.a, e.b}] = int(t.edges.size());
        t.edges.push_back({{e.a, e.b},
                           {e.faces[0], e.faces.size() > 1 ? e.faces[1] : -1},
                           crease || e.faces.size() == 1});
    }
    for (const std::vector<int>& face : m.faces) {
        t.faceEdges.emplace_back();
        for (std::size_t k = 0; k < face.size(); ++k) {
            const int a = face[k], b = face[(k + 1) % face.size()];
            t.faceEdges.back().push_back(edgeAt.at({std::min(a, b), std::max(a, b)}));
        }
    }
    return t;
}

inline std::vector<Point> testFacePoints(const ControlMesh& m) {
    std::vector<Point> out;
    for (const std::vector<int>& face : m.faces) {
        Point s(0.0);
        for (int v : face)
            s += m.positions[std::size_t(v)];
        out.push_back(s / double(face.size()));
    }
    return out;
}

// ---------------------------------------------------------------- OpenSubdiv

// The mesh refined `levels` times by OpenSubdiv (osd_reference_test.cpp, the one file that
// includes its headers); child vertices ordered faces first, then edges, then vertices
// (UniformOptions::orderVerticesFromFacesFirst), so level L + 1's vertex f is face f's point,
// nF + e edge e's, nF + nE + v vertex v's.
class OsdRefinement {
public:
    OsdRefinement(const ControlMesh& mesh, int levels);
    ~OsdRefinement();
    OsdRefinement(const OsdRefinement&) = delete;
    OsdRefinement& operator=(const OsdRefinement&) = delete;

    std::vector<Point> positions(int level) const; // 0: the control mesh
    std::vector<Point> limitPoints() const;        // of the last level's vertices
    // Level k as a ControlMesh: positions, faces, and its infinitely sharp interior edges.
    ControlMesh mesh(int level) const;
    int faceCount(int level) const;
    int edgeCount(int level) const;
    int findEdge(int level, int a, int b) const; // OpenSubdiv's index of the edge a-b

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

// ---------------------------------------------------------------- comparisons

// Where your vertices are among OpenSubdiv's, level by level: your level L + 1 lists face
// points, edge points (your level L's edges sorted) and vertex points; OpenSubdiv's lists them
// in its own edge order. Faces are matched by their vertex sets, edges by their ends.
struct VertexMap {
    std::vector<int> toOsd; // your vertex index -> OpenSubdiv's at the same level
    std::string problem;    // empty, or why your mesh's topology is not OpenSubdiv's
};

inline std::string faceKey(std::vector<int> face) {
    std::sort(face.begin(), face.end());
    std::string k;
    for (int v : face)
        k += std::to_string(v) + ",";
    return k;
}

// Your level L + 1 mapped, given your level L (`coarse`) and its map.
inline VertexMap nextMap(const ControlMesh& coarse, const VertexMap& map, const ControlMesh& fine,
                         const OsdRefinement& osd, int level) {
    VertexMap next;
    const std::vector<TestEdge> edges = testEdges(coarse);
    const std::size_t nF = coarse.faces.size(), nE = edges.size(), nV = coarse.positions.size();
    if (fine.positions.size() != nF + nE + nV) {
        next.problem = "level " + std::to_string(level + 1) + " has " +
                       std::to_string(fine.positions.size()) + " vertices, not faces + edges + " +
                       "vertices = " + std::to_string(nF + nE + nV);
        return next;
    }
    std::map<std::string, int> osdFace;
    const ControlMesh osdMesh = osd.mesh(level);
    for (std::size_t f = 0; f < osdMesh.faces.size(); ++f)
        osdFace[faceKey(osdMesh.faces[f])] = int(f);
    next.toOsd.assign(fine.positions.size(), -1);
    for (std::size_t f = 0; f < nF; ++f) {
        std::vector<int> mapped;
        for (int v : coarse.faces[f])
            mapped.push_back(map.toOsd[std::size_t(v)]);
        auto it = osdFace.find(faceKey(mapped));
        if (it == osdFace.end()) {
            next.problem = "face " + std::to_string(f) + " of level " + std::to_string(level) +
                           " is not a face of OpenSubdiv's level " + std::to_string(level);
            return next;
        }
        next.toOsd[f] = it->second;
    }
    for (std::size_t e = 0; e < nE; ++e) {
        const int oe = osd.findEdge(level, map.toOsd[std::size_t(edges[e].a)],
                                    map.toOsd[std::size_t(edges[e].b)]);
        next.toOsd[nF + e] = osd.faceCount(level) + oe;
    }
    for (std::size_t v = 0; v < nV; ++v)
        next.toOsd[nF + nE + v] = osd.faceCount(level) + osd.edgeCount(level) + map.toOsd[v];
    return next;
}

inline VertexMap identityMap(const ControlMesh& m) {
    VertexMap map;
    for (std::size_t v = 0; v < m.positions.size(); ++v)
        map.toOsd.push_back(int(v));
    return map;
}

// The largest distance between `got` and `want` (mapped), relative to the box diagonal of
// want, and the index where it is.
struct Difference {
    double worst = 0;
    std::size_t where = 0;
};
inline Difference difference(const std::vector<Point>& got, const std::vector<Point>& want,
                             const std::vector<int>& toWant) {
    Difference d;
    const double size = diagonal(want);
    for (std::size_t i = 0; i < got.size(); ++i) {
        const Point& g = got[i];
        const double e = std::isfinite(g.x) && std::isfinite(g.y) && std::isfinite(g.z)
                             ? glm::distance(g, want[std::size_t(toWant[i])]) / size
                             : INFINITY;
        if (e > d.worst) {
            d.worst = e;
            d.where = i;
        }
    }
    return d;
}
inline std::vector<int> iota(std::size_t n, int from = 0) {
    std::vector<int> v(n);
    for (std::size_t i = 0; i < n; ++i)
        v[i] = from + int(i);
    return v;
}

inline std::string str(const Point& p) {
    char b[96];
    std::snprintf(b, sizeof b, "(%.6g, %.6g, %.6g)", p.x, p.y, p.z);
    return b;
}

// ---------------------------------------------------------------- the checks the tests share

inline const char* kRefineHint =
    "check Tasks 23.3-23.5 first (their own tests); then the order of the "
    "new points: face points, edge points (sorted edges), vertex points, "
    "and the quads (§23.3)";

// Your `levels` steps against OpenSubdiv's, level by level.
inline void expectRefinementMatches(const ControlMesh& control, int levels,
                                    const std::string& name) {
    const OsdRefinement osd(control, levels);
    ControlMesh mesh = control;
    VertexMap map = identityMap(control);
    for (int k = 1; k <= levels; ++k) {
        ControlMesh next = subdiv::refine(mesh);
        map = nextMap(mesh, map, next, osd, k - 1);
        ASSERT_TRUE(map.problem.empty()) << name << ": " << map.problem << ". " << kRefineHint;
        const std::vector<Point> want = osd.positions(k);
        const Difference d = difference(next.positions, want, map.toOsd);
        EXPECT_LT(d.worst, kTolerance)
            << name << ", level " << k << ": vertex " << d.where << " is at "
            << str(next.positions[d.where]) << ", OpenSubdiv's at "
            << str(want[std::size_t(map.toOsd[d.where])]) << " (" << d.worst
            << " of the box diagonal). " << kRefineHint;
        if (d.worst >= kTolerance) return;
        mesh = std::move(next);
    }
}

// What the rules of subdivision.h make of vertex v of m, from the tests' own edge table: its
// kind and the rule that moves it, for the failure message (the hint follows the evidence).
inline std::string vertexRule(const ControlMesh& m, int v, bool limit) {
    int edges = 0, sharp = 0, faces = 0;
    for (const subdiv::Edge& e : testEdgeTable(m).edges)
        if (e.v[0] == v || e.v[1] == v) {
            ++edges;
            sharp += e.sharp;
        }
    for (const std::vector<int>& f : m.faces)
        faces += int(std::count(f.begin(), f.end(), v));
    const std::string what = "valence " + std::to_string(edges) + ", " + std::to_string(sharp) +
                             " sharp edge" + (sharp == 1 ? "" : "s") + ", " +
                             std::to_string(faces) + " face" + (faces == 1 ? "" : "s");
    if (sharp >= 3 || faces == 1)
        return what + "): a corner (three or more sharp edges, or in one face only), which " +
               "stays where it is (§23.3)";
    if (sharp == 2)
        return what + (limit ? "): a crease vertex, whose limit is (A + 4V + B) / 6 along its "
                               "two sharp edges (§23.3)"
                             : "): a crease or boundary vertex, which moves to (A + 6V + B) / 8 "
                               "along its two sharp edges (§23.3)");
    const std::string dart = sharp == 1 ? " (one sharp edge, a dart, follows the smooth rule)" : "";
    return what + "): a smooth vertex" + dart +
           (limit ? ", whose limit weighs V by n^2, each neighbour by 4 and each opposite "
                    "vertex by 1, over n (n + 5) (§23.3)"
                  : ", which moves to (Q + 2R + (n - 3) V) / n, with n its own edge count: Q "
                    "the average of its face points, R of its edges' midpoints (§23.3)");
}

inline void expectEdgePoints(const ControlMesh& m, const std::string& name) {
    const OsdRefinement osd(m, 1);
    const subdiv::EdgeTable table = testEdgeTable(m);
    const std::vector<Point> got = subdiv::edgePoints(m, table, testFacePoints(m));
    ASSERT_EQ(got.size(), table.edges.size()) << name << ": one edge point per edge";
    std::vector<int> toOsd;
    for (const subdiv::Edge& e : table.edges)
        toOsd.push_back(int(m.faces.size()) + osd.findEdge(0, e.v[0], e.v[1]));
    const Difference d = difference(got, osd.positions(1), toOsd);
    const subdiv::Edge& e = table.edges[d.where];
    EXPECT_LT(d.worst, kTolerance)
        << name << ": the edge point of " << e.v[0] << "-" << e.v[1] << " is " << str(got[d.where])
        << ", OpenSubdiv's " << str(osd.positions(1)[std::size_t(toOsd[d.where])]) << ". "
        << (e.sharp ? "The edge is sharp (a boundary, or a crease): its point is the midpoint of "
                      "its ends; only smooth edges take in the face points (§23.3)"
                    : "The edge is smooth: its point averages four points, its two ends and the "
                      "face points of its two faces, not the ends alone (§23.3)");
}

inline void expectVertexPoints(const ControlMesh& m, const std::string& name) {
    const OsdRefinement osd(m, 1);
    const std::size_t base = m.faces.size() + std::size_t(osd.edgeCount(0));
    const std::vector<Point> got = subdiv::vertexPoints(m, testEdgeTable(m), testFacePoints(m));
    ASSERT_EQ(got.size(), m.positions.size()) << name << ": one vertex point per vertex";
    const Difference d = difference(got, osd.positions(1), iota(got.size(), int(base)));
    EXPECT_LT(d.worst, kTolerance)
        << name << ": vertex " << d.where << " moves to " << str(got[d.where])
        << ", OpenSubdiv's to " << str(osd.positions(1)[base + d.where]) << ". It is vertex "
        << d.where << " (" << vertexRule(m, int(d.where), false);
}

inline void expectLimit(const ControlMesh& control, int levels, const std::string& name) {
    const OsdRefinement osd(control, levels);
    const ControlMesh m = osd.mesh(levels);
    const std::vector<Point> got = subdiv::limitPositions(m);
    ASSERT_EQ(got.size(), m.positions.size()) << name;
    const Difference d = difference(got, osd.limitPoints(), iota(got.size()));
    EXPECT_LT(d.worst, kTolerance)
        << name << " after " << levels << " steps: vertex " << d.where << " has its limit at "
        << str(got[d.where]) << ", OpenSubdiv's at " << str(osd.limitPoints()[d.where])
        << ". It is vertex " << d.where << " (" << vertexRule(m, int(d.where), true);
}

} // namespace sdtest

// Lab 25-mesh-processing: the edges of the input domain. Each test says the failure it guards
// against.
#include "support.h"

#include <glm/geometric.hpp>

using namespace mp;
using namespace mptest;

// Guards against: an edge of three triangles (a fin) taken in, its third half-edge overwriting
// the twin of one of the others.
TEST(Extremes, Task1_EdgeOfThreeTriangles) {
    const TriMesh fin{{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}},
                      {{0, 1, 2}, {1, 0, 3}, {0, 1, 4}}, {}};
    const std::string why = notManifoldMessage([&] { buildHalfEdges(fin); });
    EXPECT_NE(why.find("edge 0-1 is used by 3 triangles"), std::string::npos)
        << "got \"" << why << "\": an edge of three triangles is refused naming the edge (§25.2.1)";
}

// Guards against: a face turned over taken in, two half-edges keyed by the same (from, to).
TEST(Extremes, Task1_TurnedOverFace) {
    TriMesh m = icosphere(1);
    std::swap(m.triangles[7].y, m.triangles[7].z);
    const std::string why = notManifoldMessage([&] { buildHalfEdges(m); });
    EXPECT_NE(why.find("the same direction"), std::string::npos)
        << "got \"" << why << "\": two triangles running an edge the same way are refused (§25.2.1)";
}

// Guards against: a bow-tie vertex (two fans with boundary), whose boundary loops cannot be
// told apart at it.
TEST(Extremes, Task1_BowTie) {
    const std::string why = notManifoldMessage([&] { buildHalfEdges(bowTie()); });
    EXPECT_NE(why.find("vertex 0 is a bow-tie"), std::string::npos)
        << "got \"" << why << "\" (§25.2.1)";
}

// Guards against: a bow-tie found only by its boundary edges: two closed cones on one apex have
// none there, and only the walk around the vertex shows that it misses half its triangles.
TEST(Extremes, Task1_ClosedBowTie) {
    const std::string why = notManifoldMessage([&] { buildHalfEdges(doubleCone(6)); });
    EXPECT_NE(why.find("vertex 0 is a bow-tie"), std::string::npos)
        << "got \"" << why << "\": the apex's triangles make two fans with no boundary between "
                              "them; walk around it and count (§25.2.1)";
}

// Guards against: a triangle with a repeated corner, which makes a half-edge from a vertex to
// itself.
TEST(Extremes, Task1_RepeatedCorner) {
    const TriMesh m{{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}, {{0, 1, 2}, {0, 2, 2}}, {}};
    const std::string why = notManifoldMessage([&] { buildHalfEdges(m); });
    EXPECT_NE(why.find("triangle 1 repeats a vertex"), std::string::npos) << "got \"" << why << "\"";
}

// Guards against: a vertex in no triangle given an outgoing half-edge, or counted in V.
TEST(Extremes, Task2_IsolatedVertex) {
    TriMesh m = icosphere(1);
    m.positions.push_back({5, 5, 5});
    const HalfEdgeMesh h = buildHalfEdges(m);
    EXPECT_EQ(h.outgoing.back(), -1) << "a vertex in no triangle has no outgoing half-edge";
    EXPECT_TRUE(vertexRing(h, h.vertexCount - 1).empty());
    const Topology t = topology(h);
    EXPECT_EQ(t.vertices, 42) << "V counts the vertices triangles use (§25.2.1)";
    EXPECT_EQ(t.genus, 0) << "(§25.2.3)";
}

// Guards against: g = (2 - chi - b) / 2 for a mesh of several pieces, where each piece has its
// own 2.
TEST(Extremes, Task2_TwoPieces) {
    const Topology t = topology(buildHalfEdges(joined(icosphere(1), torus(8, 6))));
    EXPECT_EQ(t.components, 2) << "(§25.2.3)";
    EXPECT_EQ(t.euler, 2) << "(§25.2.1)";
    EXPECT_EQ(t.genus, 1) << "a sphere and a torus: chi = 2 c - 2 g - b with c = 2 (§25.2.3)";
}

// Guards against: a collapse that leaves nothing: one triangle at any budget stays one triangle.
TEST(Extremes, Task4_OneTriangle) {
    const TriMesh one{{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}, {{0, 1, 2}}, {}};
    for (int budget : {0, 1}) {
        const Simplified s = simplifyQem(one, budget);
        EXPECT_EQ(s.mesh.triangles.size(), 1u)
            << "budget " << budget << ": a lone triangle's collapse would leave no surface (§25.4)";
        EXPECT_EQ(s.collapses, 0);
    }
}

// Guards against: a collapse that skips the link condition: a closed mesh pushed to 4 triangles
// must end as a tetrahedron, never fold into a double-sided pair of triangles or worse.
TEST(Extremes, Task4_BudgetOfFour) {
    const TriMesh sphere = icosphere(2);
    const Simplified s = simplifyQem(sphere, 4);
    ASSERT_EQ(s.mesh.triangles.size(), 4u)
        << "a closed surface of genus 0 collapses down to a tetrahedron, 4 triangles, and no "
           "further: the link condition stops it (§25.4.1)";
    HalfEdgeMesh h;
    const std::string why = notManifoldMessage([&] { h = buildHalfEdges(s.mesh); });
    ASSERT_EQ(why, "") << "the 4 triangles left are not a manifold: a collapse skipped the link "
                          "condition (§25.4.1)";
    const Topology t = topology(h);
    EXPECT_EQ(t.vertices, 4) << "(§25.4.1)";
    EXPECT_EQ(t.euler, 2) << "a tetrahedron: 4 - 6 + 4 (§25.4.1)";
}

// Guards against: two boundary vertices joined across the inside of a mesh collapsed, which
// pinches a strip into two pieces meeting at a vertex (the link condition with the boundary as
// a vertex of its own).
TEST(Extremes, Task4_StripIsNotPinched) {
    // A strip one square wide: every inner edge joins two boundary vertices; only the boundary
    // edges may collapse.
    const TriMesh strip = grid(12, 1);
    const Simplified s = simplifyQem(strip, 2);
    ASSERT_GT(s.collapses, 0) << "the strip's boundary edges may collapse: nothing was simplified";
    HalfEdgeMesh h;
    const std::string why = notManifoldMessage([&] { h = buildHalfEdges(s.mesh); });
    ASSERT_EQ(why, "") << "a collapse joined two boundary vertices across the strip: the link "
                          "condition (§25.4.1)";
    EXPECT_EQ(topology(h).boundaries, 1) << "(§25.4.1)";
}

// Guards against: a non-manifold mesh simplified blindly: it is refused as buildHalfEdges
// refuses it.
TEST(Extremes, Task4_NonManifoldRefused) {
    EXPECT_THROW(simplifyQem(doubleCone(6), 4), NotManifold)
        << "simplifyQem must refuse what buildHalfEdges refuses (§25.4)";
}

// Guards against: a vertex in no triangle given a row that divides by its zero weight sum.
TEST(Extremes, Task5_IsolatedVertexRow) {
    TriMesh m = grid(2, 2);
    m.positions.push_back({9, 9, 9});
    const HalfEdgeMesh h = buildHalfEdges(m);
    for (Weights w : {Weights::Uniform, Weights::Cotangent}) {
        int found = 0;
        for (const Entry& e : laplacianMatrix(h, m.positions, w))
            if (e.row == 9) {
                ++found;
                EXPECT_EQ(e.col, 9);
                EXPECT_EQ(e.value, 1.0) << "a vertex in no triangle: its own 1 only (§25.5.3)";
            }
        EXPECT_EQ(found, 1);
    }
}

// Guards against: a reconstruction with no anchor, whose system has no single solution (any
// translation fits it).
TEST(Extremes, Task6_NoAnchors) {
    const TriMesh m = grid(3, 3);
    const HalfEdgeMesh h = buildHalfEdges(m);
    EXPECT_THROW(reconstruct(h, m.positions, Weights::Uniform, m.positions, {}, 1.0), std::invalid_argument)
        << "without an anchor the surface can slide anywhere (§25.5.4)";
}

// Guards against: a division by zero triangles.
TEST(Extremes, Task7_NoTriangles) {
    EXPECT_EQ(acmr({}, 5, 16), 0.0);
}

// Guards against: an order that loses a lone triangle or a triangle whose vertices are all
// spent.
TEST(Extremes, Task8_SmallInputs) {
    EXPECT_TRUE(reorderForCache({}, 4, 16).empty());
    const std::vector<glm::ivec3> one = {{2, 0, 1}};
    EXPECT_EQ(reorderForCache(one, 3, 16), one) << "the corners stay as given (§25.6.2)";
    const std::vector<glm::ivec3> apart = {{0, 1, 2}, {3, 4, 5}, {6, 7, 8}};
    EXPECT_EQ(reorderForCache(apart, 9, 3).size(), 3u)
        << "three triangles that share nothing: all three, however the cache is spent (§25.6.2)";
}

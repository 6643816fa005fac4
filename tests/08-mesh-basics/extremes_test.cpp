// Lab 08-mesh-basics: the edges of the input domain. Each test says the failure it guards
// against.
#include "support.h"

using namespace mb;
using namespace mbtest;

// Guards against: V counted from the vertices the triangles use, so that a mesh file with spare
// vertices (the study's sheet keeps those inside its hole) gets another Euler characteristic
// than OpenMesh, which counts every vertex it was given.
TEST(Extremes, Task3_IsolatedVerticesCount) {
    TriMesh m = grid(2, 2);
    m.positions.insert(m.positions.end(), {{5, 5, 5}, {6, 6, 6}, {7, 7, 7}});
    EXPECT_EQ(eulerCharacteristic(m), 1 + 3)
        << "three vertices in no triangle each add 1 to V - E + F (§8.3.1)";
    EXPECT_EQ(eulerCharacteristic(m), openMeshView(m).euler) << omHint("§8.3.1");
    EXPECT_EQ(intList(checkMesh(m).isolatedVertices), "9 10 11");
    EXPECT_EQ(boundaryLoops(m).size(), 1u) << "a vertex in no triangle is on no boundary loop";
}

// Guards against: boundary edges found as "no triangle runs the other way", which calls an edge
// boundary when two triangles run it the same way (a face written twice, or one turned over).
TEST(Extremes, Task2_DuplicateFaceIsNotBoundary) {
    const TriMesh m{{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}, {{0, 1, 2}, {0, 1, 2}}, {}};
    EXPECT_EQ(edgeList(boundaryEdges(m)), "none")
        << "each edge of a face written twice is used by two triangles, so none is a boundary "
           "edge: count an edge's uses, not whether the opposite direction is missing (§8.3.1)";
    const TriMesh turned{{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}}, {{0, 1, 2}, {1, 3, 2}}, {}};
    const TriMesh over = flipped(turned, 1); // (1, 2, 3) runs 1 -> 2 as (0, 1, 2) does
    EXPECT_EQ(edgeList(boundaryEdges(over)), "0-1 2-0 2-3 3-1")
        << "the shared edge 1-2 is used twice (the same way): not a boundary edge; count an "
           "edge's uses, not whether the opposite direction is missing (§8.3.1)";
}

// Guards against: a flipped face compared against only one direction, so that an edge both
// triangles run b -> a (a > b) passes.
TEST(Extremes, Task4_DuplicateFaceMisoriented) {
    const TriMesh m{{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}, {{0, 1, 2}, {0, 1, 2}}, {}};
    const MeshReport r = checkMesh(m);
    EXPECT_EQ(edgeList(r.misorientedEdges), "0-1 0-2 1-2")
        << "a face written twice runs each of its edges twice the same way, forward (0-1, 1-2) "
           "or backward (2 -> 0): an orientation check must look at both counts (§8.3.1)";
    EXPECT_EQ(edgeList(r.nonmanifoldEdges), "none");
}

// Guards against: the orientation check ignoring a turned-over face whose edges the other
// triangles run backward.
TEST(Extremes, Task4_FlippedFaceFound) {
    const TriMesh sphere = icosphere(1);
    for (std::size_t t : {std::size_t(0), std::size_t(13), std::size_t(57)}) {
        const TriMesh m = flipped(sphere, t);
        glm::ivec3 f = m.triangles[t];
        std::vector<glm::ivec2> expected = {
            {std::min(f.x, f.y), std::max(f.x, f.y)},
            {std::min(f.y, f.z), std::max(f.y, f.z)},
            {std::min(f.z, f.x), std::max(f.z, f.x)}};
        std::sort(expected.begin(), expected.end(),
                  [](glm::ivec2 p, glm::ivec2 q) { return p.x != q.x ? p.x < q.x : p.y < q.y; });
        EXPECT_EQ(edgeList(checkMesh(m).misorientedEdges), edgeList(expected))
            << "triangle " << t << " turned over: all three of its edges are run the same way "
               "as by its neighbours, some forward twice and some backward twice; an "
               "orientation check that ignores a flipped face misses some (§8.3.1)";
        EXPECT_FALSE(openMeshView(m).refused.empty()) << "OpenMesh refuses the flipped face";
    }
}

// Guards against: a bow-tie taken for a manifold vertex because each of its edges is fine, and
// boundaryLoops walking on through it into the wrong loop.
TEST(Extremes, Task4_BowTieVertex) {
    const TriMesh m = bowTie();
    const MeshReport r = checkMesh(m);
    EXPECT_EQ(intList(r.nonmanifoldVertices), "0")
        << "vertex 0's triangles meet only at the vertex: two fans, not a manifold (§8.3.2)";
    EXPECT_EQ(intList(r.nonmanifoldVertices), intList(openMeshView(m).nonmanifoldVertices))
        << omHint("§8.3.2");
    EXPECT_EQ(edgeList(r.nonmanifoldEdges), "none");
    EXPECT_TRUE(r.oriented());
    try {
        boundaryLoops(m);
        ADD_FAILURE() << "boundaryLoops must refuse a vertex with two outgoing boundary edges "
                         "(std::invalid_argument): at a bow-tie the loops cannot be told apart "
                         "(§8.3.2)";
    } catch (const std::invalid_argument& e) {
        EXPECT_NE(std::string(e.what()).find("vertex 0"), std::string::npos)
            << "the message names the vertex: " << e.what();
    }
}

// Guards against: a vertex called non-manifold because its fan is open (on the boundary) or
// closes all the way round.
TEST(Extremes, Task4_FansThatAreManifold) {
    EXPECT_EQ(intList(checkMesh(grid(3, 3)).nonmanifoldVertices), "none")
        << "a vertex on the rim has one open fan: a manifold with boundary (§8.3.1)";
    EXPECT_EQ(intList(checkMesh(icosphere(1)).nonmanifoldVertices), "none")
        << "an inner vertex has one closed fan (§8.3.1)";
}

// Guards against: a non-manifold edge's triangles taken as neighbours of one another.
TEST(Extremes, Task5_NonmanifoldEdgeHasNoNeighbour) {
    const TriMesh m = dataMesh("broken.obj");
    const std::vector<glm::ivec3> n = triangleNeighbours(m);
    ASSERT_EQ(n.size(), m.triangles.size());
    // Edge 0-1: entry 0 of triangle 0 (0 -> 1), entry 0 of triangles 5 and 6 (1 -> 0).
    for (std::size_t t : {std::size_t(0), std::size_t(5), std::size_t(6)})
        EXPECT_EQ(n[t][0], -1) << "triangle " << t << ": edge 0-1 is in three triangles, so no "
                                  "one of them is the neighbour across it (§8.3.2)";
    EXPECT_EQ(n[2][1], 3) << "triangles 2 and 3 share edge 2-4 (the same way round, but shared)";
}

// Guards against: a collapse that turns a triangle over, accepted because its topology is fine.
TEST(Extremes, Task6_FoldRefused) {
    TriMesh m = grid(2, 2);
    const TriMesh before = m;
    // Merging 5 into 4 at a point far past vertex 3 turns the triangles left of 4 over.
    const EditResult r = collapseEdge(m, 4, 5, {-3.0, 1.0, 0.0});
    EXPECT_FALSE(r.done) << "a collapse that folds the mesh over must be refused (§8.3.5)";
    EXPECT_NE(r.reason.find("fold"), std::string::npos) << "the reason says 'fold': " << r.reason;
    EXPECT_EQ(shapes(m), shapes(before)) << "a refused collapse leaves the mesh as it was";
    EXPECT_EQ(m.positions.size(), before.positions.size());
}

// Guards against: the link condition checked at the vertices only, so that a tetrahedron's edge
// collapses into two triangles back to back.
TEST(Extremes, Task6_TetrahedronRefused) {
    TriMesh m = tetrahedron();
    const EditResult r = collapseEdge(m, 0, 1, {1, 0, 0});
    EXPECT_FALSE(r.done) << "the triangles (0, 2, 3) and (1, 3, 2) would become one pair back to "
                            "back: the link condition fails (§8.3.5)";
    EXPECT_NE(r.reason.find("link condition"), std::string::npos) << r.reason;
    EXPECT_EQ(m.triangles.size(), 4u) << "a refused collapse leaves the mesh as it was";
}

// Guards against: a collapse of two vertices that share no triangle.
TEST(Extremes, Task6_NotAnEdge) {
    TriMesh m = grid(2, 2);
    const EditResult r = collapseEdge(m, 0, 8, {1, 1, 0});
    EXPECT_FALSE(r.done);
    EXPECT_NE(r.reason.find("not an edge"), std::string::npos) << r.reason;
    EXPECT_FALSE(collapseEdge(m, 0, 0, {0, 0, 0}).done) << "a vertex with itself is not an edge";
    EXPECT_FALSE(collapseEdge(m, 0, 99, {0, 0, 0}).done) << "vertex 99 does not exist";
}

// Guards against: collapses that leave triangles with a corner twice, or break the surface,
// found only after many.
TEST(Extremes, Task6_ManyCollapsesKeepAManifold) {
    TriMesh m = dataMesh("sheet.ply");
    const int loops = int(boundaryLoops(m).size());
    const int chi = eulerCharacteristic(m);
    simplify(m, 0.3);
    EXPECT_FALSE(hasRepeatedCorner(m))
        << "a triangle with a corner twice is left: the edge's own triangles must be removed "
           "(§8.3.5)";
    const MeshReport r = checkMesh(m);
    EXPECT_TRUE(r.manifold() && r.oriented()) << "the link condition keeps a manifold (§8.3.5)";
    EXPECT_EQ(eulerCharacteristic(m), chi) << "a collapse keeps V - E + F: one vertex, three "
                                              "edges and two triangles go (inside; one vertex, "
                                              "two edges and one triangle at the rim) (§8.3.5)";
    EXPECT_EQ(int(boundaryLoops(m).size()), loops) << "no hole closes or opens";
}

// Guards against: swapping a boundary edge (it has one triangle) or a non-manifold one.
TEST(Extremes, Task7_BoundaryEdgeRefused) {
    TriMesh m = grid(2, 2);
    const EditResult r = swapEdge(m, 0, 1);
    EXPECT_FALSE(r.done);
    EXPECT_NE(r.reason.find("not an interior edge"), std::string::npos) << r.reason;
    TriMesh broken = dataMesh("broken.obj");
    EXPECT_FALSE(swapEdge(broken, 0, 1).done) << "edge 0-1 of broken.obj is in three triangles";
    EXPECT_FALSE(swapEdge(broken, 2, 4).done) << "edge 2-4 of broken.obj is run the same way twice";
}

// Guards against: a swap in a quadrilateral that is not convex, whose new triangles overlap.
TEST(Extremes, Task7_NonConvexRefused) {
    // (0, 1, 2) and (1, 0, 3) with 3 pulled in past the segment 0-2: the quad 0 3 1 2 has a
    // reflex corner at 0.
    TriMesh m{{{0, 0, 0}, {1, 0, 0}, {-0.5, 1, 0}, {-0.3, -0.2, 0}}, {{0, 1, 2}, {1, 0, 3}}, {}};
    const EditResult r = swapEdge(m, 0, 1);
    EXPECT_FALSE(r.done) << "the new edge 2-3 would run outside the quadrilateral (§8.3.6)";
    EXPECT_NE(r.reason.find("fold"), std::string::npos) << r.reason;
    EXPECT_EQ(m.triangles[0], glm::ivec3(0, 1, 2)) << "a refused swap leaves the mesh as it was";
}

// Guards against: a swap that makes an edge that is already there.
TEST(Extremes, Task7_ExistingEdgeRefused) {
    TriMesh m = tetrahedron();
    const EditResult r = swapEdge(m, 0, 1);
    EXPECT_FALSE(r.done) << "in a tetrahedron, the other two vertices are already joined (§8.3.6)";
    EXPECT_NE(r.reason.find("already an edge"), std::string::npos) << r.reason;
}

// Guards against: a swap whose new triangles are wound the other way: they face down, and the
// mesh is no longer oriented.
TEST(Extremes, Task7_OrientationKept) {
    TriMesh m = grid(6, 4);
    const int swapped = swapToShorter(m);
    ASSERT_GT(swapped, 0);
    for (std::size_t t = 0; t < m.triangles.size(); ++t) {
        const glm::ivec3 f = m.triangles[t];
        const glm::dvec3 n = glm::cross(m.positions[std::size_t(f.y)] - m.positions[std::size_t(f.x)],
                                        m.positions[std::size_t(f.z)] - m.positions[std::size_t(f.x)]);
        ASSERT_GT(n.z, 0.0) << "triangle " << t << " faces down after the swaps: a swap that "
                               "flips orientation; the new triangles are (c, a, d) and (d, b, c) "
                               "(§8.3.6)";
    }
    EXPECT_TRUE(checkMesh(m).oriented());
}

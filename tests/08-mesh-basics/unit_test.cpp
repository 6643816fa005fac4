// Lab 08-mesh-basics: unit and image tests. Expected values are worked by hand in the comments
// or are OpenMesh's (support.h) for the same triangles.
#include "support.h"

using namespace mb;
using namespace mbtest;

namespace {

const char* kPictureHint = "the picture differs from the reference: check the Unit tests of the "
                           "tasks it needs first (the image is in the test's artifacts)";

// The meshes every comparison with OpenMesh runs on: closed, with boundaries, with vertices in
// no triangle (the study's sheet keeps the ones inside its hole).
std::vector<std::pair<std::string, TriMesh>> cleanMeshes() {
    return {{"icosphere(2)", icosphere(2)},      {"torus.obj", dataMesh("torus.obj")},
            {"sheet.ply", dataMesh("sheet.ply")}, {"blob.ply", dataMesh("blob.ply")},
            {"grid(5, 3)", grid(5, 3)},          {"holedSheet(12)", holedSheet(12)}};
}

} // namespace

// ---------------------------------------------------------------- Task 08.1

TEST(Unit, Task1_OpenChainHasTwoEnds) {
    // 0 - 1 - 2 - 3: the ends are in one segment each, the middle vertices in two.
    const Polyline line{{{0, 0}, {1, 0}, {2, 1}, {3, 0}}, {{0, 1}, {1, 2}, {2, 3}}};
    EXPECT_EQ(polylineBoundary(line), (std::vector<int>{0, 3}))
        << "an open chain's boundary is its two ends (§8.2.1)";
}

TEST(Unit, Task1_ClosedLoopHasNone) {
    const Polyline line{{{0, 0}, {1, 0}, {1, 1}, {0, 1}}, {{0, 1}, {1, 2}, {2, 3}, {3, 0}}};
    EXPECT_TRUE(polylineBoundary(line).empty())
        << "a closed loop has no boundary: every vertex is in two segments (§8.2.1)";
}

TEST(Unit, Task1_ThreeChainsMeetOnTheBoundary) {
    // A Y: vertex 0 is in three segments, an odd number, so it is on the boundary (mod 2), as are
    // the three ends.
    const Polyline line{{{0, 0}, {-1, -1}, {1, -1}, {0, 1}, {5, 5}}, {{0, 1}, {0, 2}, {0, 3}}};
    EXPECT_EQ(polylineBoundary(line), (std::vector<int>{0, 1, 2, 3}))
        << "the vertex where three chains meet is in an odd number of segments, so it is on the "
           "boundary: count the segments at each vertex mod 2, not 'in exactly one' (§8.2.1); "
           "vertex 4 is in none";
}

TEST(Unit, Task1_DataPolyline) {
    // polyline.obj: an open chain 1-4 (ends 1 and 4), a closed loop 5-8, a Y at 9 with ends 10,
    // 11 and 12: 0-based, {0, 3, 8, 9, 10, 11}.
    const std::string path = std::string(CG_LAB_DATA_DIR) + "/polyline.obj";
    const Polyline line = polylineFromFile(cg::readMeshFile(path), path);
    EXPECT_EQ(polylineBoundary(line), (std::vector<int>{0, 3, 8, 9, 10, 11})) << "(§8.2.1)";
}

// ---------------------------------------------------------------- Task 08.2

TEST(Unit, Task2_EdgeUsesOfTwoTriangles) {
    // (0, 1, 2) and (0, 2, 3): the diagonal 0-2 is run 2 -> 0 by the first and 0 -> 2 by the
    // second; the four sides once each.
    const TriMesh m{{{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}}, {{0, 1, 2}, {0, 2, 3}}, {}};
    const std::vector<EdgeUse> e = edgeUses(m);
    ASSERT_EQ(e.size(), 5u) << "two triangles sharing an edge have 5 edges: each edge once, "
                               "(a, b) and (b, a) the same edge (§8.3)";
    const int expected[5][4] = {{0, 1, 1, 0}, {0, 2, 1, 1}, {0, 3, 0, 1}, {1, 2, 1, 0}, {2, 3, 1, 0}};
    for (int k = 0; k < 5; ++k) {
        EXPECT_EQ(e[std::size_t(k)].a, expected[k][0]) << "edges sorted by (a, b), a < b";
        EXPECT_EQ(e[std::size_t(k)].b, expected[k][1]) << "edges sorted by (a, b), a < b";
        EXPECT_EQ(e[std::size_t(k)].forward, expected[k][2])
            << "edge " << expected[k][0] << "-" << expected[k][1]
            << ": forward counts the triangles that run a -> b (§8.3)";
        EXPECT_EQ(e[std::size_t(k)].backward, expected[k][3])
            << "edge " << expected[k][0] << "-" << expected[k][1]
            << ": backward counts the triangles that run b -> a (§8.3)";
    }
}

TEST(Unit, Task2_BoundaryEdgesAreDirected) {
    const TriMesh m{{{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}}, {{0, 1, 2}, {0, 2, 3}}, {}};
    EXPECT_EQ(edgeList(boundaryEdges(m)), "0-1 1-2 2-3 3-0")
        << "the square's four sides, each directed as its triangle runs, sorted (§8.3.1)";
}

TEST(Unit, Task2_BoundaryMatchesOpenMesh) {
    for (const auto& [name, mesh] : cleanMeshes()) {
        const OmView om = openMeshView(mesh);
        EXPECT_EQ(edgeList(boundaryEdges(mesh)), edgeList(om.boundary))
            << name << ": the edges used by exactly one triangle, directed as it runs"
            << omHint("§8.3.1");
    }
}

// ---------------------------------------------------------------- Task 08.3

TEST(Unit, Task3_EulerOfKnownSurfaces) {
    // A sphere 2, a torus 0, a disk 1, a disk with two holes -1: V - E + F = 2 - 2g - b.
    EXPECT_EQ(eulerCharacteristic(icosphere(1)), 2) << "a sphere: 42 - 120 + 80 (§8.3.1)";
    EXPECT_EQ(eulerCharacteristic(dataMesh("torus.obj")), 0) << "a torus: 128 - 384 + 256 (§8.3.1)";
    EXPECT_EQ(eulerCharacteristic(grid(4, 3)), 1) << "a disk: 20 - 43 + 24 (§8.3.1)";
    EXPECT_EQ(eulerCharacteristic(dataMesh("sheet.ply")), -1)
        << "a disk with two holes (§8.3.1)";
}

TEST(Unit, Task3_EulerMatchesOpenMesh) {
    for (const auto& [name, mesh] : cleanMeshes()) {
        const OmView om = openMeshView(mesh);
        EXPECT_EQ(eulerCharacteristic(mesh), om.euler)
            << name << ": V - E + F with every edge counted once, however many triangles use it, "
                       "and every vertex, used or not"
            << omHint("§8.3.1");
    }
}

TEST(Unit, Task3_LoopsMatchOpenMesh) {
    for (const auto& [name, mesh] : cleanMeshes()) {
        const OmView om = openMeshView(mesh);
        std::vector<int> lengths;
        for (const std::vector<int>& loop : boundaryLoops(mesh)) lengths.push_back(int(loop.size()));
        std::sort(lengths.begin(), lengths.end());
        EXPECT_EQ(intList(lengths), intList(om.loopLengths))
            << name << ": the boundary loops' lengths" << omHint("§8.3.1");
    }
}

TEST(Unit, Task3_LoopsFollowTheBoundary) {
    const TriMesh m = dataMesh("sheet.ply");
    const std::vector<glm::ivec2> edges = boundaryEdges(m);
    std::set<std::pair<int, int>> boundary;
    for (const glm::ivec2& e : edges) boundary.insert({e.x, e.y});
    const std::vector<std::vector<int>> loops = boundaryLoops(m);
    ASSERT_EQ(loops.size(), 3u) << "sheet.ply has an outer rim and two holes (§8.3.1)";
    std::size_t total = 0;
    for (std::size_t k = 0; k < loops.size(); ++k) {
        const std::vector<int>& loop = loops[k];
        total += loop.size();
        EXPECT_EQ(loop[0], *std::min_element(loop.begin(), loop.end()))
            << "loop " << k << " must start at its smallest vertex";
        if (k > 0) {
            EXPECT_LT(loops[k - 1][0], loop[0]) << "the loops sorted by their first vertex";
        }
        for (std::size_t i = 0; i < loop.size(); ++i)
            EXPECT_TRUE(boundary.count({loop[i], loop[(i + 1) % loop.size()]}))
                << "loop " << k << " steps " << loop[i] << " -> " << loop[(i + 1) % loop.size()]
                << ", which is not a boundary edge in its triangle's direction (§8.3.1)";
    }
    EXPECT_EQ(total, edges.size()) << "every boundary edge is in exactly one loop";
}

// ---------------------------------------------------------------- Task 08.4

TEST(Unit, Task4_CleanMeshesPass) {
    for (const auto& [name, mesh] : cleanMeshes()) {
        const OmView om = openMeshView(mesh);
        ASSERT_TRUE(om.refused.empty()) << name << ": OpenMesh takes every face";
        const MeshReport r = checkMesh(mesh);
        EXPECT_EQ(edgeList(r.nonmanifoldEdges), "none") << name << omHint("§8.3.2");
        EXPECT_EQ(edgeList(r.misorientedEdges), "none")
            << name << ": every edge here is run once each way, or once" << omHint("§8.3.1");
        EXPECT_EQ(intList(r.nonmanifoldVertices), intList(om.nonmanifoldVertices))
            << name << omHint("§8.3.2");
    }
}

TEST(Unit, Task4_BrokenObj) {
    // broken.obj (0-based): triangle 3 (2, 4, 5) runs 2 -> 4 as triangle 2 (1, 2, 4) does; edge
    // 0-1 is in triangles 0, 5 and 6; triangle 4 meets the rest only at vertex 5; vertex 9 is in
    // none. Vertices 0 and 1 are on the fin, but their triangles join across their edges into
    // one fan each.
    const MeshReport r = checkMesh(dataMesh("broken.obj"));
    EXPECT_EQ(edgeList(r.misorientedEdges), "2-4")
        << "the edge two triangles run the same way (§8.3.1)";
    EXPECT_EQ(edgeList(r.nonmanifoldEdges), "0-1") << "the edge in three triangles (§8.3.2)";
    EXPECT_EQ(intList(r.nonmanifoldVertices), "5") << "the bow-tie vertex (§8.3.2)";
    EXPECT_EQ(intList(r.isolatedVertices), "9") << "the vertex in no triangle";
    EXPECT_FALSE(r.manifold());
    EXPECT_FALSE(r.oriented());
}

TEST(Unit, Task4_FlagsWhatOpenMeshRefuses) {
    // OpenMesh's add_face refuses a face that would put a third face on an edge or run an edge
    // the same way twice: whatever it refuses, checkMesh must find.
    std::vector<std::pair<std::string, TriMesh>> meshes = {
        {"broken.obj", dataMesh("broken.obj")},
        {"icosphere(1) with triangle 7 flipped", flipped(icosphere(1), 7)},
        {"grid(3, 2) with triangle 4 flipped", flipped(grid(3, 2), 4)},
        {"torus.obj with triangle 30 flipped", flipped(dataMesh("torus.obj"), 30)},
    };
    for (const auto& [name, mesh] : meshes) {
        const OmView om = openMeshView(mesh);
        ASSERT_FALSE(om.refused.empty()) << name;
        const MeshReport r = checkMesh(mesh);
        EXPECT_TRUE(!r.misorientedEdges.empty() || !r.nonmanifoldEdges.empty())
            << name << ": OpenMesh refuses triangle " << om.refused[0]
            << ", but checkMesh finds no misoriented or non-manifold edge: a triangle turned "
               "over runs its edges the same way as its neighbours (§8.3.1)";
    }
}

// ---------------------------------------------------------------- Task 08.5

TEST(Unit, Task5_NeighboursMatchOpenMesh) {
    for (const auto& [name, mesh] : cleanMeshes()) {
        const OmView om = openMeshView(mesh);
        const std::vector<glm::ivec3> n = triangleNeighbours(mesh);
        ASSERT_EQ(n.size(), mesh.triangles.size()) << name << ": one entry per triangle";
        int wrong = 0;
        std::string first;
        for (std::size_t t = 0; t < n.size(); ++t)
            for (int k = 0; k < 3; ++k)
                if (n[t][k] != om.neighbours[t][k] && wrong++ == 0)
                    first = "triangle " + std::to_string(t) + " entry " + std::to_string(k) +
                            " is " + std::to_string(n[t][k]) + ", OpenMesh's " +
                            std::to_string(om.neighbours[t][k]);
        EXPECT_EQ(wrong, 0) << name << ": " << wrong << " wrong entries, the first: " << first
                            << "; entry k is across the edge from corner k to corner k + 1"
                            << omHint("§8.3.3");
    }
}

TEST(Unit, Task5_TwoTriangles) {
    // (0, 1, 2) and (0, 2, 3): the first's edge 2 -> 0 (entry 2) and the second's 0 -> 2
    // (entry 0) are the shared diagonal.
    const TriMesh m{{{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}}, {{0, 1, 2}, {0, 2, 3}}, {}};
    const std::vector<glm::ivec3> n = triangleNeighbours(m);
    ASSERT_EQ(n.size(), 2u);
    EXPECT_EQ(n[0], glm::ivec3(-1, -1, 1)) << "entry k is across corner k -> k + 1 (§8.3.3)";
    EXPECT_EQ(n[1], glm::ivec3(0, -1, -1)) << "entry k is across corner k -> k + 1 (§8.3.3)";
}

// ---------------------------------------------------------------- Task 08.6

TEST(Unit, Task6_CollapseOnAFan) {
    // The grid(2, 2)'s centre 4 and its neighbour 5 (right): the edge's two triangles go, 5 is
    // renumbered away, 9 vertices become 8 and 8 triangles 6.
    TriMesh m = grid(2, 2);
    const glm::dvec3 to = 0.5 * (m.positions[4] + m.positions[5]);
    const EditResult r = collapseEdge(m, 4, 5, to);
    ASSERT_TRUE(r.done) << r.reason;
    EXPECT_TRUE(r.reason.empty());
    EXPECT_EQ(m.positions.size(), 8u) << "b's position is removed (§8.3.5)";
    EXPECT_EQ(m.triangles.size(), 6u) << "the two triangles that had both ends are removed (§8.3.5)";
    EXPECT_EQ(m.positions[4], to) << "a moves to `to`";
    EXPECT_FALSE(hasRepeatedCorner(m))
        << "a triangle has a corner twice: the triangles with both a and b must be removed, not "
           "left degenerate (§8.3.5)";
}

TEST(Unit, Task6_MatchesOpenMeshClosed) {
    for (const auto& [name, mesh] : std::vector<std::pair<std::string, TriMesh>>{
             {"icosphere(1)", icosphere(1)}, {"torus.obj", dataMesh("torus.obj")}}) {
        int compared = 0;
        for (const EdgeUse& e : edgeUses(mesh)) {
            if ((e.a + e.b) % 3) continue; // a third of the edges, either way round
            const int a = (e.a + e.b) % 2 ? e.a : e.b, b = a == e.a ? e.b : e.a;
            const glm::dvec3 to = 0.5 * (mesh.positions[std::size_t(a)] + mesh.positions[std::size_t(b)]);
            TriMesh mine = mesh;
            const EditResult r = collapseEdge(mine, a, b, to);
            const OmEdit om = openMeshCollapse(mesh, a, b, to);
            ASSERT_EQ(r.done, om.ok) << name << ", collapse " << b << " into " << a << ": "
                                     << (r.done ? "done" : r.reason) << omHint("§8.3.5");
            if (r.done) {
                EXPECT_EQ(shapes(mine), om.after) << name << ", collapse " << b << " into " << a << omHint("§8.3.5");
            }
            ++compared;
        }
        EXPECT_GT(compared, 10) << name;
    }
}

TEST(Unit, Task6_MatchesOpenMeshWithBoundary) {
    // Edges on the rim, edges between two rim vertices across the inside, the rest.
    int refused = 0;
    for (const auto& [name, mesh] : std::vector<std::pair<std::string, TriMesh>>{
             {"grid(4, 3)", grid(4, 3)}, {"sheet.ply", dataMesh("sheet.ply")}}) {
        int compared = 0;
        for (const EdgeUse& e : edgeUses(mesh)) {
            if (name == "sheet.ply" && (e.a + e.b) % 7) continue;
            const int a = e.a, b = e.b;
            const glm::dvec3 to = 0.5 * (mesh.positions[std::size_t(a)] + mesh.positions[std::size_t(b)]);
            TriMesh mine = mesh;
            const EditResult r = collapseEdge(mine, a, b, to);
            const OmEdit om = openMeshCollapse(mesh, a, b, to);
            ASSERT_EQ(r.done, om.ok)
                << name << ", collapse " << b << " into " << a << ": "
                << (r.done ? "done, but OpenMesh refuses it"
                           : "refused (" + r.reason + "), but OpenMesh collapses it")
                << "; on a mesh with a boundary, the boundary counts as one more vertex in the "
                   "link condition, joined to every boundary vertex"
                << omHint("§8.3.5");
            if (r.done) {
                EXPECT_EQ(shapes(mine), om.after) << name << ", collapse " << b << " into " << a << omHint("§8.3.5");
            }
            ++compared;
            refused += !r.done;
        }
        EXPECT_GT(compared, 10) << name;
    }
    EXPECT_GT(refused, 0) << "some collapses here must be refused";
}

// ---------------------------------------------------------------- Task 08.7

TEST(Unit, Task7_SwapTwoTriangles) {
    // (0, 1, 2) and (1, 0, 3) share 0-1; c = 2, d = 3: (2, 0, 3) and (3, 1, 2).
    TriMesh m{{{0, 0, 0}, {1, 0, 0}, {0.6, 1, 0}, {0.4, -1, 0}}, {{0, 1, 2}, {1, 0, 3}}, {}};
    const EditResult r = swapEdge(m, 0, 1);
    ASSERT_TRUE(r.done) << r.reason;
    EXPECT_EQ(m.triangles[0], glm::ivec3(2, 0, 3)) << "the first triangle becomes (c, a, d) (§8.3.6)";
    EXPECT_EQ(m.triangles[1], glm::ivec3(3, 1, 2)) << "the second becomes (d, b, c) (§8.3.6)";
}

TEST(Unit, Task7_MatchesOpenMesh) {
    for (const auto& [name, mesh] : std::vector<std::pair<std::string, TriMesh>>{
             {"icosphere(1)", icosphere(1)}, {"grid(4, 3)", grid(4, 3)}}) {
        int done = 0;
        for (const EdgeUse& e : edgeUses(mesh)) {
            TriMesh mine = mesh;
            const EditResult r = swapEdge(mine, e.a, e.b);
            const OmEdit om = openMeshFlip(mesh, e.a, e.b);
            if (!r.done && r.reason.find("fold") != std::string::npos) continue; // geometry
            ASSERT_EQ(r.done, om.ok) << name << ", swap " << e.a << "-" << e.b << ": "
                                     << (r.done ? "done" : r.reason) << omHint("§8.3.6");
            if (r.done) {
                EXPECT_EQ(shapes(mine), om.after)
                    << name << ", swap " << e.a << "-" << e.b
                    << ": the two new triangles must keep the orientation of the old ones"
                    << omHint("§8.3.6");
            }
            done += r.done;
        }
        EXPECT_GT(done, 5) << name;
    }
}

// ---------------------------------------------------------------- images

TEST(Images, Task2_Boundary) {
    // The program's boundary.png: sheet.ply's rim and its two holes' rims in red.
    const TriMesh m = dataMesh("sheet.ply");
    cg::testing::expectMatchesReference("boundary", meshPicture(m, meshCamera(m), boundaryEdges(m)),
                                        kPictureHint);
}

TEST(Images, Task4_Checks) {
    const TriMesh m = dataMesh("broken.obj");
    const MeshReport r = checkMesh(m);
    std::vector<glm::ivec2> faults = r.nonmanifoldEdges;
    faults.insert(faults.end(), r.misorientedEdges.begin(), r.misorientedEdges.end());
    cg::testing::expectMatchesReference("checks", meshPicture(m, meshCamera(m), faults), kPictureHint);
}

TEST(Images, Task6_Collapsed) {
    const TriMesh m = dataMesh("sheet.ply");
    TriMesh simple = m;
    simplify(simple, 0.5);
    cg::testing::expectMatchesReference("collapsed", meshPicture(simple, meshCamera(m)), kPictureHint);
}

TEST(Images, Task7_Swapped) {
    const TriMesh m = dataMesh("sheet.ply");
    TriMesh swapped = m;
    swapToShorter(swapped);
    cg::testing::expectMatchesReference("swapped", meshPicture(swapped, meshCamera(m)), kPictureHint);
}

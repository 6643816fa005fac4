// Lab 25-mesh-processing: unit and image tests. Expected values are worked by hand in the
// comments, or are OpenMesh's and meshoptimizer's (support.h) for the same triangles.
#include "support.h"

#include <cstdio>
#include <glm/geometric.hpp>
#include <map>
#include <set>
#include <tuple>

using namespace mp;
using namespace mptest;

namespace {

const char* kPictureHint = "the picture differs from the reference: check the Unit tests of the "
                           "tasks it needs first (the image is in the test's artifacts)";

// The manifolds every comparison with OpenMesh runs on: closed of genus 0, 1 and 2, and with one
// and two boundary loops.
std::vector<std::pair<std::string, TriMesh>> manifolds() {
    return {{"icosphere(1)", icosphere(1)}, {"torus(12, 8)", torus(12, 8)},
            {"plate.obj", dataMesh("plate.obj")}, {"grid(5, 3)", grid(5, 3)},
            {"tube(10, 3)", tube(10, 3)}};
}

// Measured on this kit's solution, 2026-12 (support.h's meshDistance, 20000 samples a side,
// bumpy.obj): the QEM's error over meshopt_simplify's at the same budget was at 10% (512
// triangles) Hausdorff 0.51, RMS 0.45; at 1% (50) Hausdorff 0.70, RMS 0.48 (the QEM moves the
// merged vertex to its optimum, meshoptimizer keeps one of the ends). A student's may be up to this factor of meshoptimizer's.
constexpr double kQemFactor = 1.5;

// Measured: the solution's Tipsify over meshopt_optimizeVertexCache's order, FIFO cache of 16,
// ACMR 0.92-1.04 on the meshes below (shuffled first). A student's reordering may be up to this factor.
constexpr double kCacheFactor = 1.25;

} // namespace

// ---------------------------------------------------------------- Task 25.1

TEST(Unit, Task1_OneTriangle) {
    // Triangle (0, 1, 2): half-edges 0: 0->1, 1: 1->2, 2: 2->0; boundary half-edges 3: 1->0,
    // 4: 2->1, 5: 0->2 (in the order of their twins), next around the hole 3 -> 5 -> 4 -> 3.
    const TriMesh m{{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}, {{0, 1, 2}}, {}};
    const HalfEdgeMesh h = buildHalfEdges(m);
    ASSERT_EQ(h.halfEdgeCount(), 6) << "three half-edges along the triangle and three boundary "
                                       "ones: every edge has two, on the boundary too (§25.2.2)";
    EXPECT_EQ(h.to, (std::vector<int>{1, 2, 0, 0, 1, 2})) << "(§25.2.2)";
    EXPECT_EQ(h.twin, (std::vector<int>{3, 4, 5, 0, 1, 2}))
        << "the twins on the boundary: each boundary half-edge is the twin of the triangle's side "
           "along it, numbered as those sides are (§25.2.2)";
    EXPECT_EQ(h.face, (std::vector<int>{0, 0, 0, -1, -1, -1})) << "(§25.2.2)";
    EXPECT_EQ(h.next, (std::vector<int>{1, 2, 0, 5, 3, 4}))
        << "a boundary half-edge arriving at a vertex is followed by the boundary half-edge "
           "leaving it (§25.2.2)";
    EXPECT_EQ(h.prev, (std::vector<int>{2, 0, 1, 4, 5, 3})) << "(§25.2.2)";
    EXPECT_EQ(h.outgoing, (std::vector<int>{5, 3, 4}))
        << "a boundary vertex's outgoing half-edge is the boundary half-edge leaving it (§25.2.2)";
}

TEST(Unit, Task1_ConsistentOnManifolds) {
    for (const auto& [name, mesh] : manifolds()) {
        const HalfEdgeMesh h = buildHalfEdges(mesh);
        EXPECT_EQ(halfEdgeProblem(h, mesh), "") << name << " (§25.2.2)";
        const OmView om = openMeshView(mesh);
        ASSERT_TRUE(om.refused.empty()) << name;
        EXPECT_EQ(h.halfEdgeCount(), 2 * om.edges)
            << name << ": two half-edges per edge, the boundary's too" << omHint("§25.2.2");
        for (int v = 0; v < h.vertexCount; ++v)
            if (om.boundary[std::size_t(v)]) {
                EXPECT_TRUE(h.isBoundary(h.outgoing[std::size_t(v)]))
                    << name << ": vertex " << v << " is on the boundary, so outgoing[" << v
                    << "] must be the boundary half-edge leaving it" << omHint("§25.2.2");
            }
    }
}

// ---------------------------------------------------------------- Task 25.2

TEST(Unit, Task2_RingsMatchOpenMesh) {
    for (const auto& [name, mesh] : manifolds()) {
        const HalfEdgeMesh h = buildHalfEdges(mesh);
        const OmView om = openMeshView(mesh);
        for (int v = 0; v < h.vertexCount; ++v) {
            const std::vector<int> ring = vertexRing(h, v);
            ASSERT_EQ(int(ring.size()), om.valence[std::size_t(v)])
                << name << ", vertex " << v << ": the valence" << omHint("§25.2.2");
            // OpenMesh's circulator starts where ours does on the boundary (the boundary
            // half-edge); inside, the ring is compared from its smallest vertex.
            if (om.boundary[std::size_t(v)])
                EXPECT_EQ(intList(ring), intList(om.ring[std::size_t(v)]))
                    << name << ", boundary vertex " << v
                    << ": the ring starts at the end of the boundary half-edge leaving v and "
                       "follows next(twin(h))"
                    << omHint("§25.2.2");
            else
                EXPECT_EQ(intList(fromSmallest(ring)), intList(fromSmallest(om.ring[std::size_t(v)])))
                    << name << ", vertex " << v << ": the order around it, next(twin(h))"
                    << omHint("§25.2.2");
        }
    }
}

TEST(Unit, Task2_LoopsOfAGrid) {
    // grid(3, 2): 12 vertices, rim 0 1 2 3 7 11 10 9 8 4 counter-clockwise seen from +z; the
    // boundary half-edges run the other way: 0 4 8 9 10 11 7 3 2 1.
    const HalfEdgeMesh h = buildHalfEdges(grid(3, 2));
    const std::vector<std::vector<int>> loops = boundaryLoops(h);
    ASSERT_EQ(loops.size(), 1u) << "a disk has one boundary loop (§25.2.1)";
    EXPECT_EQ(intList(loops[0]), "0 4 8 9 10 11 7 3 2 1")
        << "the boundary half-edges' ends in the order next walks them, from the smallest: they "
           "run against the triangles (§25.2.1)";
}

TEST(Unit, Task2_LoopsMatchOpenMesh) {
    for (const auto& [name, mesh] : manifolds()) {
        const OmView om = openMeshView(mesh);
        std::vector<int> lengths;
        for (const std::vector<int>& loop : boundaryLoops(buildHalfEdges(mesh)))
            lengths.push_back(int(loop.size()));
        std::sort(lengths.begin(), lengths.end());
        EXPECT_EQ(intList(lengths), intList(om.loopLengths)) << name << omHint("§25.2.1");
    }
}

TEST(Unit, Task2_TopologyOfKnownSurfaces) {
    // chi = 2 - 2 g - b for one piece: a sphere 2 (g 0), a torus 0 (g 1), the plate with two
    // holes -2 (g 2), a disk 1 (b 1), a tube 0 (g 0, b 2).
    const struct {
        std::string name;
        TriMesh mesh;
        int euler, boundaries, genus;
    } cases[] = {{"icosphere(1)", icosphere(1), 2, 0, 0},  {"torus(12, 8)", torus(12, 8), 0, 0, 1},
                 {"plate.obj", dataMesh("plate.obj"), -2, 0, 2}, {"grid(5, 3)", grid(5, 3), 1, 1, 0},
                 {"tube(10, 3)", tube(10, 3), 0, 2, 0}};
    for (const auto& c : cases) {
        const Topology t = topology(buildHalfEdges(c.mesh));
        const OmView om = openMeshView(c.mesh);
        EXPECT_EQ(t.vertices, om.vertices) << c.name << omHint("§25.2.1");
        EXPECT_EQ(t.edges, om.edges) << c.name << omHint("§25.2.1");
        EXPECT_EQ(t.faces, om.faces) << c.name << omHint("§25.2.1");
        EXPECT_EQ(t.components, om.components) << c.name << omHint("§25.2.3");
        EXPECT_EQ(t.euler, c.euler) << c.name << ": V - E + F (§25.2.1)";
        EXPECT_EQ(t.boundaries, c.boundaries) << c.name << " (§25.2.1)";
        EXPECT_EQ(t.genus, c.genus)
            << c.name << ": the genus is (2 c - chi - b) / 2, the boundary loops counted too "
                         "(§25.2.3)";
    }
}

// ---------------------------------------------------------------- Task 25.3

TEST(Unit, Task3_FaceQuadricIsAreaTimesSquaredDistance) {
    // Triangle in the plane z = 1 of area 2: the error at height z is 2 (z - 1)^2.
    const glm::dmat4 q = faceQuadric({0, 0, 1}, {2, 0, 1}, {0, 2, 1});
    for (double z : {1.0, 0.0, 3.5})
        EXPECT_NEAR(quadricError(q, {0.3, -7.0, z}), 2 * (z - 1) * (z - 1), 1e-12)
            << "the plane's quadric times the triangle's area: the error is area times the "
               "squared distance to the plane (§25.4)";
    // A tilted one: the plane x + y + z = 1 through (1, 0, 0), (0, 1, 0), (0, 0, 1), area
    // sqrt(3)/2; the origin is 1/sqrt(3) from it.
    const glm::dmat4 t = faceQuadric({1, 0, 0}, {0, 1, 0}, {0, 0, 1});
    EXPECT_NEAR(quadricError(t, {0, 0, 0}), std::sqrt(3.0) / 2 / 3, 1e-12) << "(§25.4)";
    EXPECT_NEAR(quadricError(faceQuadric({0, 0, 0}, {1, 1, 1}, {2, 2, 2}), {5, 0, 0}), 0.0, 0.0)
        << "a flat triangle gives the zero quadric (§25.4)";
}

TEST(Unit, Task3_VertexQuadricsSumTheirFaces) {
    const TriMesh m = icosphere(1);
    const std::vector<glm::dmat4> q = vertexQuadrics(m);
    ASSERT_EQ(q.size(), m.positions.size());
    for (std::size_t v : {std::size_t(0), std::size_t(17)}) {
        glm::dmat4 sum(0.0);
        for (const glm::ivec3& t : m.triangles)
            if (t.x == int(v) || t.y == int(v) || t.z == int(v))
                sum += faceQuadric(m.positions[std::size_t(t.x)], m.positions[std::size_t(t.y)],
                                   m.positions[std::size_t(t.z)]);
        for (int c = 0; c < 4; ++c)
            for (int r = 0; r < 4; ++r)
                EXPECT_NEAR(q[v][c][r], sum[c][r], 1e-12)
                    << "vertex " << v << ": the sum of the quadrics of the triangles at it (§25.4)";
        EXPECT_NEAR(quadricError(q[v], m.positions[v]), 0.0, 1e-12)
            << "a vertex lies on all its planes: error 0 where it is (§25.4)";
    }
}

TEST(Unit, Task3_CostSumsBothEnds) {
    // a's quadric holds the planes z = 0 and y = 0, b's the plane x = 1: together they meet at
    // (1, 0, 0), where the error is 0. Either one alone is singular.
    const glm::dmat4 qa = faceQuadric({0, 0, 0}, {1, 0, 0}, {0, 1, 0}) +
                          faceQuadric({0, 0, 0}, {0, 0, 1}, {1, 0, 0});
    const glm::dmat4 qb = faceQuadric({1, 0, 0}, {1, 1, 0}, {1, 0, 1});
    const Collapse c = collapseCost(qa, qb, {0.2, 0.1, 0.3}, {1.0, 0.4, 0.5});
    EXPECT_NEAR(c.cost, 0.0, 1e-12) << "(§25.4)";
    EXPECT_NEAR(glm::distance(c.position, glm::dvec3(1, 0, 0)), 0.0, 1e-9)
        << "the best point of qa + qb is where the three planes meet, (1, 0, 0): the quadric of "
           "an edge is summed over both endpoints (§25.4)";
}

TEST(Unit, Task3_SingularFallsBackToTheEnds) {
    // One plane, z = 0, at both ends: every point of the plane has error 0, the system is
    // singular; of a, b and the midpoint (all with z != 0) the one nearest the plane wins.
    const glm::dmat4 q = faceQuadric({0, 0, 0}, {1, 0, 0}, {0, 1, 0});
    const Collapse c = collapseCost(q, q, {0, 0, 0.5}, {1, 0, 0.1});
    EXPECT_EQ(c.position, glm::dvec3(1, 0, 0.1))
        << "a singular system falls back to the best of a, b and the midpoint (§25.4)";
    EXPECT_NEAR(c.cost, 2 * 0.5 * 0.01, 1e-12) << "(§25.4)";
}

// ---------------------------------------------------------------- Task 25.4

namespace {

// Why the simplified mesh is not a manifold of the original's topology, or has faces turned
// over against the original surface (the face normal against the nearest original triangle's).
std::string simplifiedProblem(const TriMesh& original, const TriMesh& simple) {
    HalfEdgeMesh h;
    const std::string why = notManifoldMessage([&] { h = buildHalfEdges(simple); });
    if (!why.empty()) return "the result is not a manifold (" + why + "): a collapse the link condition refuses was done";
    const Topology a = topology(buildHalfEdges(original)), b = topology(h);
    if (a.genus != b.genus || a.boundaries != b.boundaries || a.components != b.components)
        return "the topology changed: genus " + std::to_string(a.genus) + " -> " +
               std::to_string(b.genus) + ", boundary loops " + std::to_string(a.boundaries) +
               " -> " + std::to_string(b.boundaries);
    for (std::size_t f = 0; f < simple.triangles.size(); ++f) {
        const glm::ivec3 t = simple.triangles[f];
        const glm::dvec3 p0 = simple.positions[std::size_t(t.x)], p1 = simple.positions[std::size_t(t.y)],
                         p2 = simple.positions[std::size_t(t.z)];
        const glm::dvec3 n = glm::cross(p1 - p0, p2 - p0), c = (p0 + p1 + p2) / 3.0;
        if (!(glm::length(n) > 0)) return "triangle " + std::to_string(f) + " is flat";
        // The original triangle nearest the centre, by its centre.
        double best = 1e300;
        glm::dvec3 on(0.0);
        for (const glm::ivec3& o : original.triangles) {
            const glm::dvec3 q0 = original.positions[std::size_t(o.x)], q1 = original.positions[std::size_t(o.y)],
                             q2 = original.positions[std::size_t(o.z)];
            const double d = glm::distance((q0 + q1 + q2) / 3.0, c);
            if (d < best) {
                best = d;
                on = glm::cross(q1 - q0, q2 - q0);
            }
        }
        if (glm::dot(n, on) < 0) return "triangle " + std::to_string(f) + " is turned over";
    }
    return "";
}

} // namespace

TEST(Unit, Task4_AgainstMeshoptimizer) {
    // bumpy.obj (5120 triangles) to 10% and 1%: meshoptimizer first, then the student's QEM at
    // the budget meshoptimizer reached, both measured the same way.
    const TriMesh mesh = dataMesh("bumpy.obj");
    const double diagonal = boxDiagonal(mesh);
    for (const int target : {512, 51}) {
        const TriMesh theirs = meshoptSimplify(mesh, target);
        const int budget = int(theirs.triangles.size());
        const Simplified mine = simplifyQem(mesh, budget);
        ASSERT_LE(int(mine.mesh.triangles.size()), budget)
            << "simplifyQem(" << budget << ") must stop at or below the budget (§25.4)";
        ASSERT_GE(int(mine.mesh.triangles.size()), budget - 2) << "a collapse removes two triangles (§25.4)";
        const MeshDistance dm = meshDistance(mesh, mine.mesh), dt = meshDistance(mesh, theirs);
        std::printf("[ measured ] %d triangles: QEM Hausdorff %.4g RMS %.4g, meshoptimizer "
                    "Hausdorff %.4g RMS %.4g (share of the diagonal); ratios %.2f %.2f\n",
                    budget, dm.hausdorff / diagonal, dm.rms / diagonal, dt.hausdorff / diagonal,
                    dt.rms / diagonal, dm.hausdorff / dt.hausdorff, dm.rms / dt.rms);
        EXPECT_LE(dm.hausdorff, kQemFactor * dt.hausdorff)
            << budget << " triangles: the Hausdorff distance to the original is more than "
            << kQemFactor << " times meshoptimizer's: collapse the cheapest edge first, to the "
                             "point its summed quadric puts it (§25.4)";
        EXPECT_LE(dm.rms, kQemFactor * dt.rms)
            << budget << " triangles: the RMS distance to the original is more than " << kQemFactor
            << " times meshoptimizer's (§25.4)";
        const std::string problem = simplifiedProblem(mesh, mine.mesh);
        EXPECT_TRUE(problem.empty()) << budget << " triangles: " << problem << " (§25.4.1)";
    }
}

TEST(Unit, Task4_KeepsTopology) {
    // A torus keeps its hole and a tube its two rims, however far they are simplified.
    for (const auto& [name, mesh] : std::vector<std::pair<std::string, TriMesh>>{
             {"torus(24, 12)", torus(24, 12)}, {"tube(16, 6)", tube(16, 6)},
             {"grid(8, 8)", grid(8, 8, 0.2)}}) {
        const int n = int(mesh.triangles.size());
        for (const int target : {n / 4, n / 20}) {
            const Simplified s = simplifyQem(mesh, target);
            const std::string problem = simplifiedProblem(mesh, s.mesh);
            EXPECT_TRUE(problem.empty())
                << name << " to " << target << " triangles: " << problem
                << "; the link condition refuses a collapse "
                << "that would pinch the surface or join two boundary vertices across the inside "
                   "(§25.4.1)";
            EXPECT_GT(s.collapses, 0) << name;
        }
    }
}

TEST(Unit, Task4_NoFoldsOnAFlatGrid) {
    // Flat meshes, where every collapse costs 0 (one plane) and the position falls back to an
    // end. The fan: vertex 1 at the origin, its ring 0 (3, 0), 2 (1, 0.1), 3 (-0.5, 1),
    // 4 (-0.5, -1), 5 (1, -0.1); moving 1 onto 0 would turn (1, 2, 3) over (0 lies beyond the
    // line from 2 to 3). And a jittered grid, whose rings are not all convex.
    const TriMesh fan{{{3, 0, 0}, {0, 0, 0}, {1, 0.1, 0}, {-0.5, 1, 0}, {-0.5, -1, 0}, {1, -0.1, 0}},
                      {{1, 0, 2}, {1, 2, 3}, {1, 3, 4}, {1, 4, 5}, {1, 5, 0}}, {}};
    for (const auto& [name, mesh, target] : std::vector<std::tuple<std::string, TriMesh, int>>{
             {"the fan", fan, 3}, {"grid(12, 10, 0.3)", grid(12, 10, 0.3), 12}}) {
        const Simplified s = simplifyQem(mesh, target);
        ASSERT_GT(s.collapses, 0) << name << ": some collapse keeps every triangle facing up, but "
                                             "nothing was simplified";
        for (std::size_t f = 0; f < s.mesh.triangles.size(); ++f) {
            const glm::ivec3 t = s.mesh.triangles[f];
            const glm::dvec3 p0 = s.mesh.positions[std::size_t(t.x)];
            const double z = glm::cross(s.mesh.positions[std::size_t(t.y)] - p0,
                                        s.mesh.positions[std::size_t(t.z)] - p0).z;
            ASSERT_GT(z, 0.0) << name << ", triangle " << f << " of " << s.mesh.triangles.size()
                              << " is turned over or flat: check each remaining triangle's normal "
                                 "at the new position before a collapse (§25.4)";
        }
    }
}

// ---------------------------------------------------------------- Task 25.5

TEST(Unit, Task5_UniformRows) {
    // grid(1, 1): vertices 0 (0,0), 1 (1,0), 2 (0,1), 3 (1,1); triangles (0,1,3), (0,3,2).
    // Vertex 0's neighbours 1, 2, 3: row 0 is 1 at 0 and -1/3 at 1, 2, 3.
    const TriMesh m = grid(1, 1);
    const std::vector<Entry> l = laplacianMatrix(buildHalfEdges(m), m.positions, Weights::Uniform);
    std::vector<Entry> row0;
    for (const Entry& e : l)
        if (e.row == 0) row0.push_back(e);
    ASSERT_EQ(row0.size(), 4u) << "row 0: the diagonal and one entry per neighbour (§25.5.3)";
    for (int k = 0; k < 4; ++k) {
        EXPECT_EQ(row0[std::size_t(k)].col, k) << "entries sorted by column";
        EXPECT_NEAR(row0[std::size_t(k)].value, k == 0 ? 1.0 : -1.0 / 3, 1e-15)
            << "uniform: 1 on the diagonal, -1/valence beside it (§25.5.3)";
    }
}

TEST(Unit, Task5_CotangentWeightsOfASquare) {
    // grid(1, 1) again. Edge 0-3 (the diagonal) is opposite the right angles at 1 and 2: cot 90 =
    // 0, so w03 = 0; edges 0-1 and 0-2 are each opposite one 45 degree angle: w = 1. Row 0:
    // -1/2 at 1 and 2, 0 at 3.
    const TriMesh m = grid(1, 1);
    const std::vector<Entry> l = laplacianMatrix(buildHalfEdges(m), m.positions, Weights::Cotangent);
    std::map<int, double> row0;
    for (const Entry& e : l)
        if (e.row == 0) row0[e.col] = e.value;
    EXPECT_NEAR(row0[0], 1.0, 1e-12) << "(§25.5.3)";
    EXPECT_NEAR(row0[1], -0.5, 1e-12) << "cotangent: edge 0-1 is opposite one 45 degree angle (§25.5.3)";
    EXPECT_NEAR(row0[2], -0.5, 1e-12) << "(§25.5.3)";
    EXPECT_NEAR(row0[3], 0.0, 1e-12)
        << "cotangent: the diagonal is opposite two right angles, whose cotangents are 0 (§25.5.3)";
}

TEST(Unit, Task5_CotangentIsZeroOnAFlatIrregularGrid) {
    // The cotangent Laplacian of a planar mesh vanishes at every interior vertex, however
    // irregular (it reproduces linear functions); the uniform one does not.
    const TriMesh m = grid(6, 5, 0.25);
    const HalfEdgeMesh h = buildHalfEdges(m);
    const std::vector<glm::dvec3> cot =
        differentialCoordinates(laplacianMatrix(h, m.positions, Weights::Cotangent), m.positions);
    const std::vector<glm::dvec3> uni =
        differentialCoordinates(laplacianMatrix(h, m.positions, Weights::Uniform), m.positions);
    double worstCot = 0, worstUni = 0;
    for (int v = 0; v < h.vertexCount; ++v)
        if (!h.isBoundary(h.outgoing[std::size_t(v)])) {
            worstCot = std::max(worstCot, glm::length(cot[std::size_t(v)]));
            worstUni = std::max(worstUni, glm::length(uni[std::size_t(v)]));
        }
    EXPECT_LT(worstCot, 1e-9)
        << "the cotangent Laplacian of a flat mesh is 0 inside; this one is not: uniform weights "
           "where cotangent was asked? (§25.5.3)";
    EXPECT_GT(worstUni, 1e-3) << "the uniform Laplacian of an irregular grid is not 0 (§25.5.3)";
}

TEST(Unit, Task5_SmoothingOneStep) {
    const TriMesh m = withNoise(grid(5, 4), 0.1, 3);
    const HalfEdgeMesh h = buildHalfEdges(m);
    for (Weights w : {Weights::Uniform, Weights::Cotangent}) {
        const std::vector<glm::dvec3> d =
            differentialCoordinates(laplacianMatrix(h, m.positions, w), m.positions);
        const std::vector<glm::dvec3> s = smooth(h, m.positions, w, 0.3, 1);
        ASSERT_EQ(s.size(), m.positions.size());
        for (int v = 0; v < h.vertexCount; ++v) {
            const bool rim = h.isBoundary(h.outgoing[std::size_t(v)]);
            const glm::dvec3 expected = rim ? m.positions[std::size_t(v)]
                                            : m.positions[std::size_t(v)] - 0.3 * d[std::size_t(v)];
            EXPECT_NEAR(glm::distance(s[std::size_t(v)], expected), 0.0, 1e-12)
                << "vertex " << v << (rim ? ": a boundary vertex stays" : ": p - lambda delta")
                << " (§25.5.3)";
        }
    }
}

TEST(Unit, Task5_DifferentialCoordinatesOfAGrid) {
    // On a regular flat grid, uniform: vertex 7 of grid(4, 2) (i = 2, j = 1) has neighbours
    // 2, 3, 6, 8, 11, 12 whose average is (2, 1, 0) itself, so delta = 0; lifting it by 1 makes
    // delta (0, 0, 1).
    TriMesh m = grid(4, 2);
    m.positions[7].z = 1;
    const std::vector<glm::dvec3> d =
        differentialCoordinates(laplacianMatrix(buildHalfEdges(m), m.positions, Weights::Uniform), m.positions);
    EXPECT_NEAR(glm::distance(d[7], glm::dvec3(0, 0, 1)), 0.0, 1e-12) << "delta = L p (§25.5.3)";
}

// ---------------------------------------------------------------- Task 25.6

TEST(Unit, Task6_RebuildsTheRestShape) {
    const TriMesh m = bumpySphere(2);
    const HalfEdgeMesh h = buildHalfEdges(m);
    for (Weights w : {Weights::Uniform, Weights::Cotangent}) {
        const std::vector<glm::dvec3> delta =
            differentialCoordinates(laplacianMatrix(h, m.positions, w), m.positions);
        const std::vector<glm::dvec3> p = reconstruct(h, m.positions, w, delta, {{5, m.positions[5]}}, 1.0);
        ASSERT_EQ(p.size(), m.positions.size());
        double worst = 0;
        for (std::size_t v = 0; v < p.size(); ++v) worst = std::max(worst, glm::distance(p[v], m.positions[v]));
        EXPECT_LT(worst, 1e-8)
            << "the differential coordinates and one anchor where it is give the shape back: L x "
               "= delta for the Laplacian rows, w x_a = w p_a for the anchor's (§25.5.4)";
    }
}

TEST(Unit, Task6_FollowsMovedAnchors) {
    // Every anchor moved by the same t: the surface moves by t (L of a translation is 0).
    const TriMesh m = rippledSheet();
    const HalfEdgeMesh h = buildHalfEdges(m);
    const std::vector<glm::dvec3> delta =
        differentialCoordinates(laplacianMatrix(h, m.positions, Weights::Cotangent), m.positions);
    const glm::dvec3 t(0.5, -1, 2);
    std::vector<Anchor> anchors;
    for (int v : {0, 24, 200}) anchors.push_back({v, m.positions[std::size_t(v)] + t});
    const std::vector<glm::dvec3> p = reconstruct(h, m.positions, Weights::Cotangent, delta, anchors, 10.0);
    double worst = 0;
    for (std::size_t v = 0; v < p.size(); ++v) worst = std::max(worst, glm::distance(p[v], m.positions[v] + t));
    EXPECT_LT(worst, 1e-7) << "anchors moved together move the whole surface with them (§25.5.4)";
    // Conflicting anchors: the least-squares balance. Anchoring vertex 0 at its place and again
    // 1 higher, with equal weights, puts it halfway (its Laplacian row agrees with both alike
    // only when the whole sheet rises by 1/2).
    const std::vector<glm::dvec3> q = reconstruct(
        h, m.positions, Weights::Cotangent, delta,
        {{0, m.positions[0]}, {0, m.positions[0] + glm::dvec3(0, 0, 1)}}, 1.0);
    EXPECT_NEAR(q[0].z, m.positions[0].z + 0.5, 1e-7)
        << "each anchor is one more row w x_a = w p_a of the least-squares system (§25.5.4)";
}

// ---------------------------------------------------------------- Task 25.7

TEST(Unit, Task7_HandWorked) {
    // Cache of 3: (0 1 2) three misses; (1 2 3): 1 and 2 hit, 3 misses and pushes 0 out;
    // (0 2 3): 0 misses (pushing 1 out), 2 and 3 hit; (0 1 2): 0 hits, 1 misses (pushing 2 out),
    // 2 misses (pushing 3 out): 7 misses in 4 triangles.
    const std::vector<glm::ivec3> t = {{0, 1, 2}, {1, 2, 3}, {0, 2, 3}, {0, 1, 2}};
    EXPECT_DOUBLE_EQ(acmr(t, 4, 3), 7.0 / 4)
        << "a FIFO cache: a hit changes nothing, a miss puts the vertex in and the oldest out "
           "(§25.6.2)";
    EXPECT_DOUBLE_EQ(acmr(t, 4, 4), 4.0 / 4) << "a cache of 4 holds all four vertices (§25.6.2)";
}

TEST(Unit, Task7_MatchesMeshoptimizer) {
    const TriMesh bumpy = dataMesh("bumpy.obj"), t = torus(20, 10);
    for (const auto& [name, tris, n] : std::vector<std::tuple<std::string, std::vector<glm::ivec3>, int>>{
             {"bumpy.obj", bumpy.triangles, int(bumpy.positions.size())},
             {"bumpy.obj shuffled", shuffled(bumpy.triangles), int(bumpy.positions.size())},
             {"torus(20, 10)", t.triangles, int(t.positions.size())},
             {"torus(20, 10) by meshoptimizer", meshoptOrder(t.triangles, int(t.positions.size())),
              int(t.positions.size())}})
        for (int cache : {3, 8, 16, 32}) {
            const double mine = acmr(tris, n, cache), theirs = meshoptAcmr(tris, n, cache);
            EXPECT_NEAR(mine, theirs, 1e-6)
                << name << ", cache of " << cache
                << ": meshopt_analyzeVertexCache's FIFO cache disagrees"
                << (mine >= 2.999 ? ": it counts a hit as a miss" : "")
                << "; a vertex is in the cache while fewer than cacheSize others went in after it (§25.6.2)";
        }
}

// ---------------------------------------------------------------- Task 25.8

TEST(Unit, Task8_SameTriangles) {
    const TriMesh m = dataMesh("bumpy.obj");
    std::vector<glm::ivec3> order = reorderForCache(shuffled(m.triangles), int(m.positions.size()), 16);
    std::vector<glm::ivec3> a = m.triangles;
    auto less = [](const glm::ivec3& p, const glm::ivec3& q) {
        return std::tie(p.x, p.y, p.z) < std::tie(q.x, q.y, q.z);
    };
    std::sort(a.begin(), a.end(), less);
    std::sort(order.begin(), order.end(), less);
    EXPECT_TRUE(a == order) << "the reordering must give every triangle once, its corners as they "
                               "were (their order is the triangle's orientation) (§25.6.2)";
}

TEST(Unit, Task8_NearMeshoptimizer) {
    const TriMesh bumpy = dataMesh("bumpy.obj"), t = torus(30, 12), g = grid(30, 20);
    for (const auto& [name, mesh] : std::vector<std::pair<std::string, TriMesh>>{
             {"bumpy.obj", bumpy}, {"torus(30, 12)", t}, {"grid(30, 20)", g}}) {
        const int vertices = int(mesh.positions.size());
        const std::vector<glm::ivec3> input = shuffled(mesh.triangles);
        const double before = meshoptAcmr(input, vertices, 16);
        const double mine = meshoptAcmr(reorderForCache(input, vertices, 16), vertices, 16);
        const double theirs = meshoptAcmr(meshoptOrder(input, vertices), vertices, 16);
        std::printf("[ measured ] %s, FIFO cache of 16: ACMR %.3f shuffled, %.3f reordered, "
                    "meshopt_optimizeVertexCache %.3f (ratio %.3f)\n",
                    name.c_str(), before, mine, theirs, mine / theirs);
        EXPECT_LE(mine, kCacheFactor * theirs)
            << name << ": the ACMR of your order (by meshopt_analyzeVertexCache, cache of 16) is "
            << "more than " << kCacheFactor << " times meshopt_optimizeVertexCache's (§25.6.2)";
    }
}

// ---------------------------------------------------------------- images

// lod.png and cache.png are pictures to look at, not checks. The levels of detail follow the
// order of the collapses, and bumpy.obj's symmetries make thousands of costs equal in exact
// arithmetic: a correct simplifier that computes a cost in another order of operations breaks
// those ties otherwise and cuts a different 512 triangles. The cache picture colours triangles
// by their place in the order, which any ordering but the solution's own changes. Task 25.4's
// results are graded by their distance to the original (Unit.Task4_AgainstMeshoptimizer), and
// Task 25.8's by its ACMR (Unit.Task8_NearMeshoptimizer).

TEST(Images, Task5_Smooth) {
    cg::testing::expectMatchesReference("smooth", smoothPicture(), kPictureHint);
}

TEST(Images, Task6_Deform) {
    cg::testing::expectMatchesReference("deform", deformPicture(), kPictureHint);
}

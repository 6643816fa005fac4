// Lab 23-subdivision: unit and image tests. Test names carry the task ids of
// handouts/23-subdivision.md (Task1_ is Task 23.1). Expected values are worked out in the
// comments, computed here from the definitions (the Bézier patch, the edge table), or
// OpenSubdiv's (support.h): its Far refinement and limit masks on the same control mesh, held to
// 1e-5 of the mesh's box diagonal. Never the solution's output.
#include "support.h"

using namespace subdiv;
using namespace sdtest;

namespace {

// A patch with 16 different control points, bent in all three coordinates.
BezierPatch twistedPatch() {
    BezierPatch p;
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j)
            p.control[std::size_t(4 * i + j)] =
                Point(i + 0.3 * j * j, j - 0.2 * i * j, 0.5 * std::sin(i + 2.0 * j));
    return p;
}

// de Casteljau on a cubic's 4 points: the tests' own curve evaluation.
Point casteljau(std::array<Point, 4> p, double t) {
    for (int r = 3; r > 0; --r)
        for (int k = 0; k < r; ++k)
            p[std::size_t(k)] = (1 - t) * p[std::size_t(k)] + t * p[std::size_t(k) + 1];
    return p[0];
}

// The patch as a curve of curves: for each i the v-curve of row i at v, then the u-curve
// through those four points at u.
Point patchByCurves(const BezierPatch& b, double u, double v) {
    std::array<Point, 4> rows;
    for (int i = 0; i < 4; ++i)
        rows[std::size_t(i)] =
            casteljau({b.control[std::size_t(4 * i)], b.control[std::size_t(4 * i + 1)],
                       b.control[std::size_t(4 * i + 2)], b.control[std::size_t(4 * i + 3)]},
                      v);
    return casteljau(rows, u);
}

} // namespace

// ---------------------------------------------------------------- Task 23.1: Bézier patches

// B_0(0) = B_3(1) = 1 and the other weights vanish there: the corners are P_00, P_03, P_30, P_33.
TEST(Unit, Task1_CornersAreControlPoints) {
    const BezierPatch b = twistedPatch();
    EXPECT_EQ(bezierPatchPoint(b, 0, 0), b.control[0]) << "P(0, 0) must be P_00 (§23.2)";
    EXPECT_EQ(bezierPatchPoint(b, 0, 1), b.control[3]) << "P(0, 1) must be P_03 (§23.2)";
    EXPECT_EQ(bezierPatchPoint(b, 1, 0), b.control[12]) << "P(1, 0) must be P_30 (§23.2)";
    EXPECT_EQ(bezierPatchPoint(b, 1, 1), b.control[15]) << "P(1, 1) must be P_33 (§23.2)";
}

// Control points evenly spaced on a plane, P_ij = (i / 3, j / 3, 2 i / 3 - j / 3), make the
// patch that plane with its parameters: P(u, v) = (u, v, 2u - v) (linear precision).
TEST(Unit, Task1_EvenGridIsItsPlane) {
    BezierPatch b;
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j)
            b.control[std::size_t(4 * i + j)] = Point(i / 3.0, j / 3.0, 2 * i / 3.0 - j / 3.0);
    for (double u : {0.0, 0.25, 0.5, 0.8})
        for (double v : {0.1, 0.5, 0.75, 1.0}) {
            const Point p = bezierPatchPoint(b, u, v);
            EXPECT_NEAR(glm::distance(p, Point(u, v, 2 * u - v)), 0, 1e-14)
                << "at (" << u << ", " << v << "): " << str(p)
                << ". The weights of a row must be 1, 3, 3, 1 times t^i (1 - t)^(3 - i) and "
                   "sum to 1 (§23.2)";
        }
}

// The tensor product is a curve of curves: de Casteljau along v in each row, then along u.
TEST(Unit, Task1_MatchesCurveOfCurves) {
    const BezierPatch b = twistedPatch();
    for (double u : {0.1, 0.3, 0.5, 0.9})
        for (double v : {0.2, 0.45, 0.7}) {
            const Point want = patchByCurves(b, u, v), got = bezierPatchPoint(b, u, v);
            EXPECT_LT(glm::distance(got, want), 1e-12)
                << "at (u, v) = (" << u << ", " << v << "): " << str(got) << ", want " << str(want)
                << ". P_ij is control[4i + j], i with u and j with v: with u and v "
                << "swapped the patch comes out transposed (§23.2)";
        }
}

// ---------------------------------------------------------------- Task 23.2: the edge table

TEST(Unit, Task2_CubeEdges) {
    const ControlMesh cube = dataMesh("cube.obj");
    const EdgeTable t = buildEdges(cube);
    const std::vector<TestEdge> want = testEdges(cube);
    ASSERT_EQ(t.edges.size(), 12u) << "a cube has 12 edges, each listed once (§23.3)";
    for (std::size_t e = 0; e < 12; ++e) {
        EXPECT_EQ(t.edges[e].v, (std::array<int, 2>{want[e].a, want[e].b}))
            << "edge " << e << ": edges are sorted by (v[0], v[1]) with v[0] < v[1]";
        EXPECT_EQ(t.edges[e].faces, (std::array<int, 2>{want[e].faces[0], want[e].faces[1]}))
            << "edge " << e << ": faces[0] is the first face that has it, faces[1] the second";
        EXPECT_FALSE(t.edges[e].sharp) << "edge " << e << ": no edge of the cube is sharp";
    }
}

TEST(Unit, Task2_FaceEdgesRunCornerToCorner) {
    const ControlMesh tower = dataMesh("tower.obj");
    const EdgeTable t = buildEdges(tower);
    ASSERT_EQ(t.faceEdges.size(), tower.faces.size()) << "one list of edges per face";
    for (std::size_t f = 0; f < tower.faces.size(); ++f) {
        const std::vector<int>& face = tower.faces[f];
        ASSERT_EQ(t.faceEdges[f].size(), face.size()) << "face " << f << ": one edge per corner";
        for (std::size_t k = 0; k < face.size(); ++k) {
            const int a = face[k], b = face[(k + 1) % face.size()];
            const int e = t.faceEdges[f][k];
            ASSERT_TRUE(e >= 0 && std::size_t(e) < t.edges.size());
            EXPECT_EQ(t.edges[std::size_t(e)].v,
                      (std::array<int, 2>{std::min(a, b), std::max(a, b)}))
                << "face " << f << ", corner " << k
                << ": faceEdges[f][i] is the edge from corner i to corner i + 1";
        }
    }
}

// The sheet's 16 boundary edges are sharp; the cube's crease loop is sharp; nothing else.
TEST(Unit, Task2_BoundariesAndCreasesAreSharp) {
    for (const char* name : {"sheet.obj", "creased.obj"}) {
        const ControlMesh m = dataMesh(name);
        const subdiv::EdgeTable want = testEdgeTable(m);
        const EdgeTable t = buildEdges(m);
        ASSERT_EQ(t.edges.size(), want.edges.size()) << name;
        for (std::size_t e = 0; e < t.edges.size(); ++e) {
            EXPECT_EQ(t.edges[e].sharp, want.edges[e].sharp)
                << name << ", edge " << want.edges[e].v[0] << "-" << want.edges[e].v[1]
                << ": sharp means a boundary edge (one face, faces[1] = -1) or a crease";
            EXPECT_EQ(t.edges[e].faces, want.edges[e].faces) << name << ", edge " << e;
        }
    }
}

// ---------------------------------------------------------------- Task 23.3: face points

// The tower has a pentagon, five quads and five triangles: each face point is its centroid,
// OpenSubdiv's level-1 vertex of that face.
TEST(Unit, Task3_FacePointsMatchOpenSubdiv) {
    for (const char* name : {"tower.obj", "cube.obj"}) {
        const ControlMesh m = dataMesh(name);
        const OsdRefinement osd(m, 1);
        const std::vector<Point> got = facePoints(m);
        ASSERT_EQ(got.size(), m.faces.size()) << name << ": one face point per face";
        const Difference d = difference(got, osd.positions(1), iota(got.size()));
        EXPECT_LT(d.worst, kTolerance)
            << name << ": face point " << d.where << " is " << str(got[d.where])
            << ". A face point is the average of the face's vertices: the sum divided by their "
               "count, however many there are (§23.3)";
    }
}

// ---------------------------------------------------------------- Task 23.4: edge points

TEST(Unit, Task4_SmoothEdgePointsMatchOpenSubdiv) {
    expectEdgePoints(dataMesh("cube.obj"), "cube.obj");
    expectEdgePoints(dataMesh("tower.obj"), "tower.obj");
}

TEST(Unit, Task4_SharpEdgePointsAreMidpoints) {
    expectEdgePoints(dataMesh("sheet.obj"), "sheet.obj");
    expectEdgePoints(dataMesh("creased.obj"), "creased.obj");
}

// ---------------------------------------------------------------- Task 23.5: vertex points

// The tower's bottom ring has valence 3, its top ring 4 and its apex 5.
TEST(Unit, Task5_SmoothVerticesOfValence3To5) {
    expectVertexPoints(dataMesh("tower.obj"), "tower.obj");
}

TEST(Unit, Task5_CreaseAndBoundaryVertices) {
    expectVertexPoints(dataMesh("creased.obj"), "creased.obj");
    expectVertexPoints(dataMesh("sheet.obj"), "sheet.obj");
}

// One crease edge alone: its two ends are darts, which move by the smooth rule.
TEST(Unit, Task5_DartsMoveSmoothly) {
    expectVertexPoints(cubeWith({{3, 7}}), "the cube with one sharp edge");
}

// ---------------------------------------------------------------- Task 23.6: refinement

// The cube refined once: 6 face points, 12 edge points, 8 vertex points; 24 quads, face f's
// quads being faces 4f ... 4f + 3, corner i's quad starting at corner i's vertex point.
TEST(Unit, Task6_OneStepLayout) {
    const ControlMesh cube = dataMesh("cube.obj");
    const ControlMesh r = refine(cube);
    ASSERT_EQ(r.positions.size(), 26u) << "6 face points + 12 edge points + 8 vertex points";
    ASSERT_EQ(r.faces.size(), 24u) << "each quad of the cube becomes 4 quads (§23.3)";
    const std::vector<TestEdge> edges = testEdges(cube);
    auto edgeIndex = [&](int a, int b) {
        for (std::size_t e = 0; e < edges.size(); ++e)
            if (edges[e].a == std::min(a, b) && edges[e].b == std::max(a, b)) return int(e);
        return -1;
    };
    for (std::size_t f = 0; f < 6; ++f)
        for (std::size_t i = 0; i < 4; ++i) {
            const std::vector<int>& c = cube.faces[f];
            const std::vector<int> want = {18 + c[i], 6 + edgeIndex(c[i], c[(i + 1) % 4]), int(f),
                                           6 + edgeIndex(c[(i + 3) % 4], c[i])};
            EXPECT_EQ(r.faces[4 * f + i], want)
                << "face " << f << ", corner " << i << ": the quad is (vertex point of corner i, "
                << "edge point of edge i, the face point, edge point of edge i - 1), counter-"
                << "clockwise as the face was";
        }
}

TEST(Unit, Task6_OneStepMatchesOpenSubdiv) {
    for (const char* name : {"cube.obj", "tower.obj", "creased.obj", "sheet.obj"})
        expectRefinementMatches(dataMesh(name), 1, name);
}

TEST(Unit, Task6_TwoStepsMatchOpenSubdiv) {
    for (const char* name : {"cube.obj", "tower.obj", "creased.obj", "sheet.obj"})
        expectRefinementMatches(dataMesh(name), 2, name);
}

// A crease stays sharp at every level: two creases a step.
TEST(Unit, Task6_CreasesAreCarried) {
    const ControlMesh m = dataMesh("creased.obj");
    const ControlMesh r = refine(m);
    EXPECT_EQ(r.creases.size(), 2 * m.creases.size())
        << "each crease (a, b) becomes (vertex point of a, its edge point) and (its edge point, "
           "vertex point of b): without them the next step rounds the crease off (§23.3)";
    expectRefinementMatches(m, 3, "creased.obj, three steps");
}

// Faces: sum of corner counts after one step (the tower: 5 + 5 * 4 + 5 * 3 = 40), times 4 per
// further step; 0 levels are the mesh itself.
TEST(Unit, Task6_FaceCounts) {
    const ControlMesh tower = dataMesh("tower.obj");
    EXPECT_EQ(refineUniform(tower, 0).faces, tower.faces) << "0 levels return the mesh";
    EXPECT_EQ(refineUniform(tower, 1).faces.size(), 40u) << "a face with k corners makes k quads";
    EXPECT_EQ(refineUniform(tower, 3).faces.size(), 640u)
        << "each quad makes 4 at every later step: refineUniform repeats refine on its own result";
}

// ---------------------------------------------------------------- Task 23.7: limit positions

// The cube's corner (1, 1, 1), valence 3: (9 V + 4 (sum of neighbours) + sum of opposite
// corners) / 24; x: (9 + 4 (-1 + 1 + 1) + (-1 - 1 + 1)) / 24 = 1/2, and so y and z.
TEST(Unit, Task7_CubeCornerLimit) {
    const ControlMesh cube = dataMesh("cube.obj");
    const std::vector<Point> limit = limitPositions(cube);
    ASSERT_EQ(limit.size(), 8u);
    EXPECT_LT(glm::distance(limit[7], Point(0.5, 0.5, 0.5)), 1e-15)
        << str(limit[7]) << ": the smooth limit weighs V by n^2, each neighbour by 4 and each "
        << "opposite vertex by 1, over n (n + 5) = 24 (§23.3)";
}

TEST(Unit, Task7_SmoothLimitMatchesOpenSubdiv) {
    expectLimit(dataMesh("cube.obj"), 0, "cube.obj");
    expectLimit(dataMesh("tower.obj"), 1, "tower.obj");
    expectLimit(dataMesh("tower.obj"), 2, "tower.obj");
}

TEST(Unit, Task7_CreaseAndCornerLimitMatchOpenSubdiv) {
    expectLimit(dataMesh("creased.obj"), 1, "creased.obj");
    expectLimit(dataMesh("sheet.obj"), 1, "sheet.obj");
}

// ---------------------------------------------------------------- pictures

namespace {
const char* kPictureHint = "the picture differs where the surface does: check the task's unit "
                           "tests first, they name the vertex (§23.3)";
}

TEST(Images, Task1_Patches) {
    cg::testing::expectMatchesReference(
        "patches", meshPicture(tessellatePatches(examplePatches(), 8), 2 * kPictureSize),
        "the Bezier patches differ: check Unit.Task1_* (§23.2)");
}

TEST(Images, Task6_Tower) {
    cg::testing::expectMatchesReference(
        "refined", meshPicture(toTriMesh(refineUniform(dataMesh("tower.obj"), 2))), kPictureHint);
}

TEST(Images, Task6_CreasedCube) {
    cg::testing::expectMatchesReference(
        "creased", meshPicture(toTriMesh(refineUniform(dataMesh("creased.obj"), 3))), kPictureHint);
}

TEST(Images, Task6_Sheet) {
    cg::testing::expectMatchesReference(
        "sheet", meshPicture(toTriMesh(refineUniform(dataMesh("sheet.obj"), 2))), kPictureHint);
}

TEST(Images, Task7_TowerLimit) {
    cg::testing::expectMatchesReference(
        "limit", meshPicture(toTriMesh(limitMesh(dataMesh("tower.obj"), 2))), kPictureHint);
}

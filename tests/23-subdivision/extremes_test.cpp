// Lab 23-subdivision: the edges of the input domain (suites Extremes and BadInput). Each test
// says the failure it guards against. References as in unit_test.cpp: OpenSubdiv on the same
// mesh (support.h), or values worked out in the comments.
#include "support.h"

using namespace subdiv;
using namespace sdtest;
using cg::testing::expectRefused;

// ---------------------------------------------------------------- valence

// Guards against weights written for valence 4 only: every cube vertex has valence 3, where
// (n - 3) V vanishes and V is carried by R alone.
TEST(Extremes, Task5_ValenceThree) {
    expectVertexPoints(dataMesh("cube.obj"), "cube.obj");
}

// Guards against a valence table that stops short, or weights that go negative: valence 12.
TEST(Extremes, Task5_ValenceTwelve) {
    expectVertexPoints(fan(12), "a fan of 12 quads");
}

TEST(Extremes, Task6_ValenceTwelveTwoSteps) {
    expectRefinementMatches(fan(12), 2, "a fan of 12 quads");
}

TEST(Extremes, Task7_ValenceTwelveLimit) {
    expectLimit(fan(12), 1, "a fan of 12 quads");
}

// Guards against the 5-valent and 3-valent vertices that one step makes inside a pentagon and a
// triangle (the tower's two levels).
TEST(Extremes, Task6_ExtraordinaryFromNgonsThreeSteps) {
    expectRefinementMatches(dataMesh("tower.obj"), 3, "tower.obj");
}

// ---------------------------------------------------------------- boundaries and corners

// Guards against a boundary corner (a vertex in one face) moved by the crease rule: it stays,
// exactly.
TEST(Extremes, Task5_BoundaryCornersStayPut) {
    for (const ControlMesh& m : {dataMesh("sheet.obj"), fan(5)}) {
        const std::vector<Point> got = vertexPoints(m, testEdgeTable(m), testFacePoints(m));
        ASSERT_EQ(got.size(), m.positions.size());
        std::vector<int> faces(m.positions.size(), 0);
        for (const auto& f : m.faces)
            for (int v : f)
                ++faces[std::size_t(v)];
        for (std::size_t v = 0; v < got.size(); ++v) {
            if (faces[v] != 1) continue;
            EXPECT_EQ(got[v], m.positions[v])
                << "vertex " << v << " is in one face only: a corner, which stays where it is "
                << "(§23.3)";
        }
    }
}

// Guards against a single face: four boundary edges, four corners; one step is four quads
// that tile the face.
TEST(Extremes, Task6_OneQuadAlone) {
    const ControlMesh quad = {{{0, 0, 0}, {2, 0, 0}, {2, 2, 1}, {0, 2, 0}}, {{0, 1, 2, 3}}, {}};
    expectRefinementMatches(quad, 2, "one quad");
}

// Guards against creases that meet: every edge of the cube sharp makes every vertex a corner
// (three sharp edges), so the cube keeps its corners and its flat faces.
TEST(Extremes, Task5_ThreeCreasesMakeACorner) {
    std::vector<std::array<int, 2>> all;
    for (const TestEdge& e : testEdges(dataMesh("cube.obj")))
        all.push_back({e.a, e.b});
    const ControlMesh m = cubeWith(all);
    expectVertexPoints(m, "the cube with every edge sharp");
    expectRefinementMatches(m, 2, "the cube with every edge sharp");
}

// ---------------------------------------------------------------- the face budget

// Guards against a level that would exhaust memory: the tower at level 9 would have
// 40 * 4^8 = 2621440 faces, more than kMaxFaces = 1048576, and is refused before any work.
TEST(Extremes, Task6_FaceBudgetRefused) {
    const ControlMesh tower = dataMesh("tower.obj");
    expectRefused([&] { refineUniform(tower, 9); }, "budget",
                  "the tower at level 9 (2621440 faces, more than kMaxFaces)");
    expectRefused([&] { refineUniform(tower, 3, 100); }, "640",
                  "the tower at level 3 under a budget of 100 faces (it has 640)");
    EXPECT_EQ(refineUniform(tower, 3, 640).faces.size(), 640u)
        << "a level with exactly faceBudget faces is allowed";
}

// Guards against a count that wraps around: 40 * 4^39 faces is past 2^64 (refinedFaceCount
// saturates), and must be refused, not refined.
TEST(Extremes, Task6_HugeLevelRefused) {
    expectRefused([&] { refineUniform(dataMesh("tower.obj"), 40); }, "budget", "level 40");
}

// ---------------------------------------------------------------- bad input to the functions

// Guards against extrapolating off the patch.
TEST(BadInput, Task1_OutsideTheSquare) {
    const BezierPatch b{};
    expectRefused([&] { bezierPatchPoint(b, 1.5, 0.5); }, "u = 1.5");
    expectRefused([&] { bezierPatchPoint(b, 0.5, -0.25); }, "v = -0.25");
    expectRefused([&] { bezierPatchPoint(b, std::nan(""), 0.5); }, "u = NaN");
}

// Guards against silently averaging across a non-manifold edge or a flipped face.
TEST(BadInput, Task2_NotASurface) {
    ControlMesh three = {{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}},
                         {{0, 1, 2}, {1, 0, 3}, {0, 1, 4}},
                         {}};
    expectRefused([&] { buildEdges(three); }, "0-1", "the edge 0-1 in three faces");
    ControlMesh flipped = {
        {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, -1, 0}}, {{0, 1, 2}, {0, 1, 3}}, {}};
    expectRefused([&] { buildEdges(flipped); }, "0-1", "two faces running 0 -> 1 both");
    ControlMesh crease = dataMesh("cube.obj");
    crease.creases = {{0, 7}}; // a diagonal of the cube, not an edge
    expectRefused([&] { buildEdges(crease); }, "crease", "a crease 0-7 that is not an edge");
    ControlMesh missing = {{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}, {{0, 1, 5}}, {}};
    expectRefused([&] { buildEdges(missing); }, "5", "a face naming vertex 5 of 3");
    ControlMesh two = {{{0, 0, 0}, {1, 0, 0}}, {{0, 1}}, {}};
    expectRefused([&] { buildEdges(two); }, "face 0", "a face of 2 vertices");
}

TEST(BadInput, Task6_NegativeLevels) {
    expectRefused([&] { refineUniform(dataMesh("cube.obj"), -1); }, "-1", "levels = -1");
}

TEST(BadInput, Task7_NotQuads) {
    expectRefused([&] { limitPositions(dataMesh("tower.obj")); }, "quad",
                  "the tower has a pentagon and triangles: its limit needs one step first");
}

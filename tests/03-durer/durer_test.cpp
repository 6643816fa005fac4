// Tests of lab 03-durer. Suites: Unit (each task against values worked out by hand), Images
// (wireframes against references made by the solution), Extremes (numerical edge cases, each
// naming the failure it guards against) and BadInput (malformed model files and the driver).
// Test names carry the task id (Task1_ = Task 03.1) so a failure points at its paragraph.
#include "cg/testing.h"
#include "durer.h"
#include "models.h"
#include <cmath>
#include <gtest/gtest.h>
#include <sstream>

using durer::Model;
using durer::ViewSquare;

namespace {

// Only Task 03.4's tests read files; the others use the models built in models.h.
Model loadData(const std::string& name) {
    return durer::readModelFile(std::string(CG_LAB_DATA_DIR) + "/" + name);
}

// Parsed and built models agree: same tables, coordinates within the file's rounding.
void expectSameModel(const Model& parsed, const Model& built, float tolerance) {
    ASSERT_EQ(parsed.vertices.size(), built.vertices.size());
    for (size_t i = 0; i < built.vertices.size(); ++i)
        EXPECT_NEAR(glm::distance(parsed.vertices[i], built.vertices[i]), 0.0f, tolerance)
            << "vertex " << i;
    EXPECT_EQ(parsed.edges, built.edges);
}

Model parse(const std::string& text, const std::string& name = "test.txt") {
    std::istringstream in(text);
    return durer::parseModel(in, name);
}

// The picture as the driver draws it, without graph paper: 100 mm paper at 2 pixels per mm.
cg::Image wireframe(const Model& m, const ViewSquare& view = {}) {
    cg::Canvas canvas(100, 100);
    durer::drawEdgeTable(m, view, canvas);
    return canvas.render(2.0f);
}

constexpr const char* kDrawHint =
    "Compare output.png with reference.png: mirrored left-right means x was not flipped "
    "(§3.3's program; Eq. 3.3 only normalizes); squashed or shifted means the view square was normalized with the wrong "
    "range; a missing edge means the edge loop skips one (§3.3).";

} // namespace

// ---------------------------------------------------------------- Task 03.1: projection

// Similar triangles (§3.3): the eye, the point and its foot on z = 1. (2, 4, 2) is seen at
// (1, 2); a point already on z = 1 stays where it is; (-3, 1.5, 3) is seen at (-1, 0.5).
TEST(Unit, Task1_ProjectsBySimilarTriangles) {
    const char* why = "project by (x/z, y/z): divide both x and y by z, the depth along the "
                      "viewing direction (§3.3)";
    EXPECT_EQ(durer::projectToPicturePlane({2, 4, 2}), glm::vec2(1, 2)) << why;
    EXPECT_EQ(durer::projectToPicturePlane({0.25f, -0.75f, 1}), glm::vec2(0.25f, -0.75f)) << why;
    EXPECT_EQ(durer::projectToPicturePlane({-3, 1.5f, 3}), glm::vec2(-1, 0.5f)) << why;
}

// Every point on one ray from the eye is seen at one place: that is what a picture is (§3.1).
TEST(Unit, Task1_PointsOnOneRayLandTogether) {
    const glm::vec3 p(0.3f, -0.2f, 1.5f);
    for (float k : {0.5f, 2.0f, 8.0f}) {
        const glm::vec2 a = durer::projectToPicturePlane(p), b = durer::projectToPicturePlane(k * p);
        EXPECT_NEAR(a.x, b.x, 1e-6f);
        EXPECT_NEAR(a.y, b.y, 1e-6f);
    }
}

// ---------------------------------------------------------------- Task 03.2: view square

// The viewer looks along +z, so +x is on their left: the view square's right edge (max.x)
// must land at the picture's left edge (u = 0).
TEST(Unit, Task2_FlipsX) {
    const ViewSquare view; // [-1, 1]^2
    const glm::vec2 right = durer::viewSquareToUnit({1, 0}, view);
    const glm::vec2 left = durer::viewSquareToUnit({-1, 0}, view);
    EXPECT_FLOAT_EQ(right.x, 0.0f) << "x not flipped: view.max.x must map to u = 0 because the "
                                      "viewer looks along +z (the flip is in §3.3's program, "
                                      "not in Eq. 3.3)";
    EXPECT_FLOAT_EQ(left.x, 1.0f) << "x not flipped: view.min.x must map to u = 1 (§3.3)";
    EXPECT_FLOAT_EQ(right.y, 0.5f);
}

// The centre, the corners, and a view square that is neither centred nor of side 2.
TEST(Unit, Task2_NormalizesViewSquare) {
    const char* why = "normalized with the wrong range: subtract the view square's min and "
                      "divide by its size (max - min), not by 2 (§3.3, Eq. 3.3); if "
                      "Task2_FlipsX fails too, fix the flip first";
    EXPECT_EQ(durer::viewSquareToUnit({0, 0}, ViewSquare{}), glm::vec2(0.5f, 0.5f)) << why;
    EXPECT_EQ(durer::viewSquareToUnit({-1, -1}, ViewSquare{}), glm::vec2(1, 0)) << why;
    EXPECT_EQ(durer::viewSquareToUnit({1, 1}, ViewSquare{}), glm::vec2(0, 1)) << why;
    const ViewSquare off{{0, 1}, {2, 5}}; // 2 wide, 4 tall, not centred on the axis
    // u = (max.x - x) / 2 = (2 - 0.5) / 2 = 0.75;  v = (y - min.y) / 4 = (2 - 1) / 4 = 0.25
    EXPECT_EQ(durer::viewSquareToUnit({0.5f, 2}, off), glm::vec2(0.75f, 0.25f)) << why;
}

// ---------------------------------------------------------------- Task 03.3: clip and draw

TEST(Unit, Task3_ClipKeepsSegmentsInFront) {
    glm::vec3 a(0, 0, 1), b(1, 2, 3);
    ASSERT_TRUE(durer::clipToNearPlane(a, b, 0.5f));
    EXPECT_EQ(a, glm::vec3(0, 0, 1));
    EXPECT_EQ(b, glm::vec3(1, 2, 3));
}

TEST(Unit, Task3_ClipDropsSegmentsBehind) {
    glm::vec3 a(0, 0, -1), b(1, 2, 0.25f);
    EXPECT_FALSE(durer::clipToNearPlane(a, b, 0.5f));
}

// a = (0, 0, -1), b = (2, 0, 3), near z = 1: the crossing is halfway, at (1, 0, 1); either end
// may be the one behind.
TEST(Unit, Task3_ClipMovesTheNearEndToTheNearPlane) {
    glm::vec3 a(0, 0, -1), b(2, 0, 3);
    ASSERT_TRUE(durer::clipToNearPlane(a, b, 1.0f));
    EXPECT_EQ(a, glm::vec3(1, 0, 1));
    EXPECT_EQ(b, glm::vec3(2, 0, 3));
    glm::vec3 c(2, 0, 3), d(0, 0, -1);
    ASSERT_TRUE(durer::clipToNearPlane(c, d, 1.0f));
    EXPECT_EQ(c, glm::vec3(2, 0, 3));
    EXPECT_EQ(d, glm::vec3(1, 0, 1));
}

// The cube has 12 edges, all in front of the eye: 12 segments, one per row of the edge table.
TEST(Unit, Task3_DrawsEveryEdgeOnce) {
    const Model cube = models::cube();
    cg::Canvas canvas(100, 100);
    durer::drawEdgeTable(cube, ViewSquare{}, canvas);
    EXPECT_EQ(canvas.segments().size(), cube.edges.size())
        << "expected one segment per edge of the edge table: check the loop bounds for an "
           "off-by-one (§3.3)";
}

// One edge worked through by hand on 100 x 50 mm paper with the default view square:
// (0, 0, 2) -> (0, 0) -> u,v (0.5, 0.5) -> (50, 25) mm;  (1, 1, 2) -> (0.5, 0.5) -> (0.25, 0.75)
// -> (25, 37.5) mm.
TEST(Unit, Task3_PictureVerticesAreInMillimetres) {
    Model m{{{0, 0, 2}, {1, 1, 2}}, {{0, 1}}};
    cg::Canvas canvas(100, 50);
    durer::drawEdgeTable(m, ViewSquare{}, canvas);
    ASSERT_EQ(canvas.segments().size(), 1u);
    const cg::Segment2& s = canvas.segments()[0];
    EXPECT_EQ(s.a, glm::vec2(50, 25)) << "picture vertex = (u * paper width, v * paper height)";
    EXPECT_EQ(s.b, glm::vec2(25, 37.5f)) << "picture vertex = (u * paper width, v * paper height)";
}

// ---------------------------------------------------------------- Task 03.4: the model file

TEST(Unit, Task4_ReadsTheCube) {
    const Model cube = loadData("cube.txt");
    ASSERT_EQ(cube.vertices.size(), 8u);
    ASSERT_EQ(cube.edges.size(), 12u);
    EXPECT_EQ(cube.vertices[0], glm::vec3(-0.3f, -0.7f, 1.25f));
    EXPECT_EQ(cube.vertices[6], glm::vec3(0.7f, 0.3f, 2.25f));
    EXPECT_EQ(cube.edges[0], glm::ivec2(0, 1));
    EXPECT_EQ(cube.edges[11], glm::ivec2(3, 7));
}

TEST(Unit, Task4_SkipsCommentsAndBlankLines) {
    const Model m = parse("# a comment\n\nnVerts: 2   # two\nvertTable:\n 1 2 3\n\n4 5 6 # b\n"
                          "nEdges: 1\n# between\nedgeTable:\n0 1\n\n# the end\n");
    ASSERT_EQ(m.vertices.size(), 2u);
    EXPECT_EQ(m.vertices[1], glm::vec3(4, 5, 6));
    ASSERT_EQ(m.edges.size(), 1u);
    EXPECT_EQ(m.edges[0], glm::ivec2(0, 1));
}

TEST(Unit, Task4_ReadsEveryShippedModel) {
    expectSameModel(loadData("cube.txt"), models::cube(), 0);
    expectSameModel(loadData("rod.txt"), models::rod(), 0);
    expectSameModel(loadData("tetrahedron.txt"), models::tetrahedron(), 0);
    const Model sphere = loadData("sphere.txt");
    EXPECT_EQ(sphere.vertices.size(), 86u); // 2 poles + 7 rings of 12
    EXPECT_EQ(sphere.edges.size(), 180u);   // 24 to the poles + 84 around + 72 along
    expectSameModel(sphere, models::sphere(), 1e-6f); // the file has 6 decimals
}

// ---------------------------------------------------------------- Task 03.5: the turntable

// The book prints its tables with a row number in front of each row (§3.5); the same model
// numbered and bare must read the same. The first row of each table decides its layout.
TEST(Unit, Task4_ReadsNumberedRowsAsTheBookPrintsThem) {
    const Model bare = parse("nVerts: 3\nvertTable:\n0 0 1\n1 0 1\n1 1 1\n"
                             "nEdges: 2\nedgeTable:\n0 1\n1 2\n");
    const Model numbered = parse("nVerts: 3\nvertTable:\n0  0 0 1\n1  1 0 1   # one\n2  1 1 1\n"
                                 "nEdges: 2\nedgeTable:\n0  0 1\n1  1 2\n");
    expectSameModel(numbered, bare, 0);
    // Only one table numbered is fine too; each table chooses for itself.
    const Model mixedTables = parse("nVerts: 3\nvertTable:\n0 0 0 1\n1 1 0 1\n2 1 1 1\n"
                                    "nEdges: 2\nedgeTable:\n0 1\n1 2\n");
    expectSameModel(mixedTables, bare, 0); // a numbered vertTable, then a bare edgeTable
    // A row of four numbers whose first is 0 is the book's row 0, not a row one value too long.
    const Model one = parse("nVerts: 1\nvertTable:\n0 1 2 3\nnEdges: 0\nedgeTable:\n");
    ASSERT_EQ(one.vertices.size(), 1u);
    EXPECT_EQ(one.vertices[0], glm::vec3(1, 2, 3))
        << "'0 1 2 3' as the first row of vertTable is row 0 at (1, 2, 3): the book's layout "
           "(§3.5, Task 03.4)";
}

TEST(Unit, Task5_FrameZeroIsTheModel) {
    const Model cube = models::cube();
    const Model f0 = durer::turntableFrame(cube, 0, 24);
    ASSERT_EQ(f0.vertices.size(), cube.vertices.size());
    for (size_t i = 0; i < cube.vertices.size(); ++i) EXPECT_EQ(f0.vertices[i], cube.vertices[i]);
    EXPECT_EQ(f0.edges, cube.edges);
}

// A quarter turn about the vertical axis through the box centre takes +x to -z (R_y(pi/2)).
// Model: (1, 0, 0) and (-1, 0, 0) around the centre (0, 0, 5), and (0, 1, 5) on the axis.
TEST(Unit, Task5_QuarterTurnTakesXToMinusZ) {
    Model m{{{1, 0, 5}, {-1, 0, 5}, {0, 1, 5}}, {{0, 1}, {1, 2}}};
    const Model q = durer::turntableFrame(m, 1, 4);
    const char* why = "turn about the vertical line through the bounding-box centre, "
                      "right-handed about +y (§3.5)";
    EXPECT_NEAR(glm::distance(q.vertices[0], glm::vec3(0, 0, 4)), 0.0f, 1e-6f) << why;
    EXPECT_NEAR(glm::distance(q.vertices[1], glm::vec3(0, 0, 6)), 0.0f, 1e-6f) << why;
    EXPECT_NEAR(glm::distance(q.vertices[2], glm::vec3(0, 1, 5)), 0.0f, 1e-6f) << why;
}

// A rotation keeps every edge's length.
TEST(Unit, Task5_KeepsEdgeLengths) {
    const Model cube = models::cube();
    for (int f = 1; f < 24; f += 5) {
        const Model t = durer::turntableFrame(cube, f, 24);
        for (const auto& e : cube.edges)
            EXPECT_NEAR(glm::distance(t.vertices[e.x], t.vertices[e.y]), 1.0f, 1e-5f) << f;
    }
}

// ---------------------------------------------------------------- Images

TEST(Images, Task3_CubeWireframe) {
    cg::testing::expectMatchesReference("cube", wireframe(models::cube()), kDrawHint);
}

TEST(Images, Task3_TetrahedronWireframe) {
    cg::testing::expectMatchesReference("tetrahedron", wireframe(models::tetrahedron()),
                                        kDrawHint);
}

TEST(Images, Task3_SphereWireframe) {
    cg::testing::expectMatchesReference("sphere", wireframe(models::sphere()), kDrawHint);
}

// The cube through a smaller, off-centre view square that just frames it: a zoomed picture.
TEST(Images, Task2_CubeThroughAnotherViewSquare) {
    cg::testing::expectMatchesReference(
        "cube_view_zoomed", wireframe(models::cube(), ViewSquare{{-0.3f, -0.62f}, {0.62f, 0.3f}}),
        kDrawHint);
}

// The line-to-line counterexample as a picture: the rod must run from its far end off the
// bottom right of the page, never across the cube (§3.3.1, Inline Exercise 3.4).
TEST(Images, Task3_RodPassingBesideTheEye) {
    cg::testing::expectMatchesReference(
        "rod", wireframe(models::rod()),
        "A line crossing the picture to the upper left means the rod's end behind the eye was "
        "projected and joined: clip at z = nearZ first (§3.3.1, Inline Exercise 3.4).");
}

TEST(Images, Task5_TurntableFrame) {
    cg::testing::expectMatchesReference(
        "cube_turntable_03", wireframe(durer::turntableFrame(models::cube(), 3, 24)),
        std::string(kDrawHint) +
            std::string(" The cube should be turned 45 degrees about its vertical axis."));
}

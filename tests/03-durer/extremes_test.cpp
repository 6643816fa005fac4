// Lab 03-durer at the edges of its domain (handouts/README.md: z near 0 or behind the eye, huge and tiny z,
// malformed model files). Each test names the failure it guards against.
#include "cg/testing.h"
#include "durer.h"
#include <sys/wait.h>
#include <unistd.h>
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <sstream>

using durer::Model;
using durer::ViewSquare;
namespace fs = std::filesystem;

namespace {

cg::Canvas draw(const Model& m) {
    cg::Canvas canvas(100, 100);
    durer::drawEdgeTable(m, ViewSquare{}, canvas);
    return canvas;
}

bool finite(glm::vec2 p) { return std::isfinite(p.x) && std::isfinite(p.y); }

} // namespace

// ---------------------------------------------------------------- near and far

// Guards against: the line-to-line counterexample (§3.3.1, Inline Exercise 3.4). An edge from
// (0.5, 0, 2), in front of the eye, to (0.5, 0, -2), behind it, projects its ends to x = 0.25
// and x = -0.25: joining them would draw a segment across the middle of the picture, although
// every visible point of the edge is seen at x >= 0.25 (u <= 0.375, 37.5 mm on 100 mm paper).
TEST(Extremes, Task3_EdgeThroughTheEyePlaneIsClippedNotJoined) {
    const cg::Canvas c = draw(Model{{{0.5f, 0, 2}, {0.5f, 0, -2}}, {{0, 1}}});
    ASSERT_EQ(c.segments().size(), 1u)
        << "the part of the edge in front of the eye should still be drawn (§3.3.1)";
    for (glm::vec2 p : {c.segments()[0].a, c.segments()[0].b})
        EXPECT_LE(p.x, 37.5f + 1e-3f)
            << "an endpoint behind the eye was projected and joined: clip the edge at z = nearZ "
               "before projecting (§3.3.1, Inline Exercise 3.4)";
}

// Guards against: drawing edges that are wholly behind the eye (they project "upside down").
TEST(Extremes, Task3_EdgeWhollyBehindTheEyeIsNotDrawn) {
    EXPECT_TRUE(draw(Model{{{0.5f, 0.5f, -1}, {-0.5f, 0.2f, -3}}, {{0, 1}}}).segments().empty())
        << "an edge with z < 0 at both ends is behind the eye: nothing of it is seen (§3.3.1)";
}

// Guards against: dividing by z = 0 (an eye-plane vertex gives inf or NaN coordinates).
TEST(Extremes, Task3_VertexAtZZeroNeverReachesTheCanvasAsNaN) {
    const cg::Canvas c = draw(Model{{{0, 0, 0}, {0.3f, 0.3f, 2}, {0.2f, -0.1f, 0}}, {{0, 1}, {0, 2}}});
    for (const auto& s : c.segments())
        EXPECT_TRUE(finite(s.a) && finite(s.b)) << "clip before you project: x/0 is not a point";
    EXPECT_EQ(c.segments().size(), 1u) << "the edge from z = 0 to z = 2 is visible in part; the "
                                          "edge lying in the plane z = 0 is not visible at all";
}

// Guards against: the clipped end landing a rounding error short of the near plane, where a
// later comparison z >= nearZ would call it behind the eye.
TEST(Extremes, Task3_ClippedEndLiesExactlyOnTheNearPlane) {
    for (float za : {-1e-7f, -0.3f, -7.0f, -1e6f}) {
        glm::vec3 a(0.1f, 0.7f, za), b(0.3f, -0.2f, 3.7f);
        ASSERT_TRUE(durer::clipToNearPlane(a, b, durer::kNearZ));
        EXPECT_EQ(a.z, durer::kNearZ) << "z_a = " << za;
    }
}

// Guards against: losing the point when z is tiny. (1e-6, -2e-6, 1e-6) is seen at (1, -2);
// (1, 1, 1e-6) at (1e6, 1e6), far off the paper but finite.
TEST(Extremes, Task1_TinyZIsStillExact) {
    const glm::vec2 a = durer::projectToPicturePlane({1e-6f, -2e-6f, 1e-6f});
    EXPECT_FLOAT_EQ(a.x, 1.0f);
    EXPECT_FLOAT_EQ(a.y, -2.0f);
    const glm::vec2 b = durer::projectToPicturePlane({1, 1, 1e-6f});
    EXPECT_TRUE(finite(b));
    EXPECT_NEAR(b.x / 1e6f, 1.0f, 1e-6f);
}

// Guards against: underflow or absolute tolerances at huge depth. (1e3, -2e3, 1e9) is seen at
// (1e-6, -2e-6) to float precision.
TEST(Extremes, Task1_HugeZKeepsRelativePrecision) {
    const glm::vec2 p = durer::projectToPicturePlane({1e3f, -2e3f, 1e9f});
    EXPECT_NEAR(p.x / 1e-6f, 1.0f, 1e-6f);
    EXPECT_NEAR(p.y / -2e-6f, 1.0f, 1e-6f);
}

// Guards against: non-finite values reaching the canvas from any mix of depths, from 1e-6
// (clipped away) through 1e9 (a point at the centre of the picture).
TEST(Extremes, Task3_HugeAndTinyDepthsDrawOnlyFiniteSegments) {
    Model m{{{1, 1, 1e-6f}, {-1, 2, 1e9f}, {0.5f, 0.5f, 1e-9f}, {3, -3, 1}, {0, 0, -1e9f}},
            {{0, 1}, {1, 2}, {2, 3}, {3, 4}, {4, 0}}};
    const cg::Canvas c = draw(m);
    EXPECT_EQ(c.segments().size(), 4u) << "only the edge from z = -1e9 to z = 1e-6 is invisible";
    for (const auto& s : c.segments()) EXPECT_TRUE(finite(s.a) && finite(s.b));
}

// Guards against: the turntable's angle losing precision after many frames (2*pi*frame in
// float) or frame n drifting from frame 0.
TEST(Extremes, Task5_TurntableIsPeriodicAfterManyFrames) {
    Model m{{{0.3f, 0.1f, 2}, {-0.4f, -0.2f, 3}}, {{0, 1}}};
    const Model f1 = durer::turntableFrame(m, 1, 360);
    const Model f1Later = durer::turntableFrame(m, 1 + 360 * 100000, 360);
    const Model fN = durer::turntableFrame(m, 360, 360);
    for (size_t i = 0; i < m.vertices.size(); ++i) {
        EXPECT_NEAR(glm::distance(f1.vertices[i], f1Later.vertices[i]), 0.0f, 1e-6f);
        EXPECT_NEAR(glm::distance(fN.vertices[i], m.vertices[i]), 0.0f, 1e-6f);
    }
}

// ---------------------------------------------------------------- malformed model files

namespace {
// Parses `text` as bad.txt; expects cg::InputError naming bad.txt and `line`, mentioning `what`.
void expectBad(const std::string& text, int line, const std::string& what) {
    std::istringstream in(text);
    try {
        durer::parseModel(in, "bad.txt");
        ADD_FAILURE() << "accepted a malformed model; expected an error at bad.txt:" << line
                      << " about '" << what << "' (Task 03.4, §3.5)";
    } catch (const cg::InputError& e) {
        const std::string m = e.what();
        EXPECT_EQ(m.rfind("bad.txt:" + std::to_string(line) + ": ", 0), 0u)
            << "the error should start with file:line (Task 03.4); got: " << m;
        EXPECT_NE(m.find(what), std::string::npos) << "got: " << m;
        EXPECT_EQ(m.find('\n'), std::string::npos) << "one line, please: " << m;
    }
}
const std::string kHeader = "nVerts: 2\nvertTable:\n0 0 1\n1 0 1\n";
} // namespace

TEST(BadInput, Task4_EmptyFile) { expectBad("", 1, "nVerts:"); }
TEST(BadInput, Task4_OnlyComments) { expectBad("# nothing\n\n# here\n", 3, "nVerts:"); }
TEST(BadInput, Task4_TruncatedVertTable) {
    expectBad("nVerts: 8\nvertTable:\n0 0 1\n1 0 1\n1 1 1\n", 5, "3 of 8");
}
TEST(BadInput, Task4_TruncatedEdgeTable) {
    expectBad(kHeader + "nEdges: 3\nedgeTable:\n0 1\n", 7, "1 of 3");
}
// nVerts says 2 but there are 3 rows: the third row is where nEdges: should be.
TEST(BadInput, Task4_MoreVerticesThanCounted) {
    expectBad(kHeader + "1 1 1\nnEdges: 0\nedgeTable:\n", 5, "nEdges:");
}
TEST(BadInput, Task4_MoreEdgesThanCounted) {
    expectBad(kHeader + "nEdges: 1\nedgeTable:\n0 1\n1 0\n", 8, "after the edge table");
}
TEST(BadInput, Task4_EdgeIndexOutOfRange) {
    expectBad(kHeader + "nEdges: 1\nedgeTable:\n0 2\n", 7, "out of range");
}
TEST(BadInput, Task4_NegativeEdgeIndex) {
    expectBad(kHeader + "nEdges: 1\nedgeTable:\n-1 0\n", 7, "out of range");
}
TEST(BadInput, Task4_NonNumericToken) {
    expectBad("nVerts: 2\nvertTable:\n0 0 1\n1 zero 1\n", 4, "'zero'");
}
TEST(BadInput, Task4_NumberWithTrailingJunk) {
    expectBad("nVerts: 1\nvertTable:\n0 0 1.5x\n", 3, "'1.5x'");
}
TEST(BadInput, Task4_NonFiniteCoordinate) {
    expectBad("nVerts: 1\nvertTable:\n0 1e99 1\n", 3, "'1e99'");
}
TEST(BadInput, Task4_TooFewCoordinates) { expectBad("nVerts: 1\nvertTable:\n0 1\n", 3, "3 numbers"); }
// "0 1 2 3" is now the book's numbered row 0 (Unit.Task4_ReadsNumberedRowsAsTheBookPrintsThem):
// a row is too long when its first value cannot be a row number, or when it has two too many.
TEST(BadInput, Task4_TooManyCoordinates) {
    expectBad("nVerts: 1\nvertTable:\n0.5 1 2 3\n", 3, "too many");
    expectBad("nVerts: 1\nvertTable:\n0 1 2 3 4\n", 3, "too many");
    expectBad(kHeader + "nEdges: 1\nedgeTable:\n0 0 1 1\n", 7, "too many");
}
// The book's layout: each row's number is its place in the table, counted from 0.
TEST(BadInput, Task4_RowNumberOutOfOrder) {
    expectBad("nVerts: 3\nvertTable:\n0 0 0 1\n1 1 0 1\n3 1 1 1\n", 5, "row number 3");
    expectBad("nVerts: 1\nvertTable:\n1 0 0 1\n", 3, "row number 1");
    expectBad(kHeader + "nEdges: 2\nedgeTable:\n0 0 1\n0 1 0\n", 8, "row number 0");
}
// A table is numbered throughout or not at all: its first row decides.
TEST(BadInput, Task4_NumberedAndBareRowsMixed) {
    expectBad("nVerts: 2\nvertTable:\n0 0 0 1\n1 0 1\n", 4, "every row or none");
    expectBad("nVerts: 2\nvertTable:\n0 0 1\n1 1 0 1\n", 4, "every row or none");
    expectBad(kHeader + "nEdges: 2\nedgeTable:\n0 0 1\n1 0\n", 8, "every row or none");
}
// data/book-cube.txt is the book's cube in its own layout. Its last edge row joins vertex 7 to
// vertex 8 of an 8-vertex table (0..7): the parser must say so, at that row (line 26).
TEST(BadInput, Task4_TheBooksCubeStopsAtItsLastEdge) {
    try {
        durer::readModelFile(std::string(CG_LAB_DATA_DIR) + "/book-cube.txt");
        ADD_FAILURE() << "book-cube.txt's last edge row, '11  7  8', names vertex 8 of 8 "
                         "vertices (0..7): parseModel must throw cg::InputError (Task 03.4)";
    } catch (const cg::InputError& e) {
        const std::string m = e.what();
        EXPECT_NE(m.find("book-cube.txt:26: "), std::string::npos)
            << "the error must name the file and the line of the bad row, 26 (Task 03.4); "
               "got: " << m;
        EXPECT_NE(m.find("out of range"), std::string::npos) << "got: " << m;
    }
}
TEST(BadInput, Task4_MissingTag) { expectBad("nVerts: 1\n0 0 1\n", 2, "vertTable:"); }
TEST(BadInput, Task4_CountThatIsNotANumber) { expectBad("nVerts: eight\n", 1, "whole number"); }
TEST(BadInput, Task4_NegativeCount) { expectBad("nVerts: -1\n", 1, "negative"); }

// ---------------------------------------------------------------- the driver on bad input


// Guards against: a malformed file producing a picture, a crash, or half-written output.
TEST(BadInput, Task4_DriverRejectsABadFileWithOneLineAndNoOutput) {
    const fs::path dir = fs::temp_directory_path() / ("durer-bad-" + std::to_string(getpid()));
    fs::create_directories(dir / "out");
    std::ofstream(dir / "bad.txt") << "nVerts: 2\nvertTable:\n0 0 1\n1 x 1\n";
    std::string err;
    const int rc = cg::testing::runLabDriver("--model " + (dir / "bad.txt").string() + " --out " +
                                 (dir / "out").string(), err);
    EXPECT_EQ(rc, 1) << "exit code 1 on bad input; stderr was: " << err;
    EXPECT_NE(err.find("bad.txt:4: "), std::string::npos) << err;
    EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << "one line: " << err;
    EXPECT_TRUE(fs::is_empty(dir / "out")) << "no output may be written on bad input";
    fs::remove_all(dir);
}

// The book's cube as printed: the driver stops at its last edge row with one line that names
// the file and the line (what a student running it sees; the handout says what the book meant).
TEST(BadInput, Task4_DriverNamesTheBooksCubesBadEdgeRow) {
    const fs::path dir = fs::temp_directory_path() / ("durer-book-" + std::to_string(getpid()));
    fs::create_directories(dir / "out");
    std::string err;
    const int rc = cg::testing::runLabDriver(
        "--model " + std::string(CG_LAB_DATA_DIR) + "/book-cube.txt --out " + (dir / "out").string(),
        err);
    EXPECT_EQ(rc, 1) << "exit code 1 on the book's cube as printed; stderr was: " << err;
    EXPECT_NE(err.find("book-cube.txt:26: "), std::string::npos)
        << "the one line must name book-cube.txt and line 26, the row '11  7  8': " << err;
    EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << "one line: " << err;
    EXPECT_TRUE(fs::is_empty(dir / "out")) << "no output may be written on bad input";
    fs::remove_all(dir);
}

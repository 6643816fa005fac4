// Lab 13-camera at the edges of its domain (handouts/README.md: near 1e-4 with far 1e4, fields of
// view near 0 and near 180 degrees, an up vector along the view direction) and on bad input (values
// no camera has, malformed scene files, a wrong flag). Each test names the failure it guards
// against.
#include "support.h"
#include <algorithm>
#include <limits>

using namespace camera;
using camtest::expectRefused;
namespace fs = std::filesystem;

namespace {
using LD = long double;
const double kNaN = std::numeric_limits<double>::quiet_NaN();
const double kInf = std::numeric_limits<double>::infinity();
const LD kPiL = 3.141592653589793238462643383279502884L;

// The reference for perspective z, in long double and in the textbook form (f + n)/(f - n) -
// 2 f n / ((f - n) d): long double has 11 more bits than double, enough for these checks.
LD ndcDepthL(LD d, LD n, LD f) {
    return (f + n) / (f - n) - 2 * f * n / ((f - n) * d);
}
LD distanceL(LD z, LD n, LD f) {
    return 2 * f * n / ((f + n) - z * (f - n));
}
LD cotDegL(LD degrees) {
    const LD half = degrees * kPiL / 360;
    return std::cos(half) / std::sin(half);
}
} // namespace

// ---------------------------------------------------------------- near 1e-4, far 1e4

// Guards against: losing the digits of z when near/far is 1e-8: the matrix's z row must match a
// long-double computation of -(f + n)/(f - n) and -2 f n/(f - n) to double precision.
TEST(Extremes, Task2_TinyNearHugeFarMatrixKeepsItsDigits) {
    const LD n = 1e-4L, f = 1e4L;
    const Mat4 m = perspective(60, 1.5, 1e-4, 1e4);
    EXPECT_NEAR(double(m[2][2] / (-(f + n) / (f - n))), 1.0, 4e-16);
    EXPECT_NEAR(double(m[3][2] / (-2 * f * n / (f - n))), 1.0, 4e-16);
    for (double d : {1e-4, 1e-3, 1.0, 5e3, 1e4}) {
        const Vec3 c = camtest::toNdc(m, {0, 0, -d});
        EXPECT_NEAR(c.z, double(ndcDepthL(d, n, f)), 4e-15) << "distance " << d;
    }
}

// Guards against: a depth formula that rounds badly at near 1e-4, far 1e4, from the near plane
// (z = -1) to the far plane (z = 1), compared with a long-double reference.
TEST(Extremes, Task5_DepthWithTinyNearHugeFarMatchesLongDouble) {
    for (double d : {1e-4, 1.5e-4, 1e-3, 0.1, 1.0, 77.0, 1e3, 9999.0, 1e4})
        EXPECT_NEAR(ndcDepth(d, 1e-4, 1e4), double(ndcDepthL(d, 1e-4L, 1e4L)), 6e-16)
            << "distance " << d;
}

// Guards against: catastrophic cancellation in the inverse. Near the far plane z is within
// 1e-8 of 1 and (f + n) - z (f - n) is the difference of two numbers near 1e4 that differ by
// 2e-4: computed as written it keeps only 8 digits. Written as f (1 - z) + n (1 + z) it keeps
// all of them (1 - z is exact for z near 1).
TEST(Extremes, Task5_InverseDepthNearTheFarPlaneDoesNotCancel) {
    const double n = 1e-4, f = 1e4;
    for (double z : {1.0, 1 - 0x1p-52, 1 - 1e-12, 1 - 1e-9, 1 - 1e-8, 0.5, -1.0}) {
        const LD want = distanceL(z, n, f);
        EXPECT_NEAR(double(distanceFromNdcDepth(z, n, f) / want), 1.0, 1e-10)
            << "z = 1 - " << 1 - z << ": expected distance " << double(want)
            << "; the denominator (f + n) - z (f - n) cancels near the far plane: write it as "
               "f (1 - z) + n (1 + z) (§13.6)";
    }
}

// ---------------------------------------------------------------- fields of view near 0 and 180

// Guards against: division blow-up for a field of view of 1e-6 degrees (a telephoto lens, or a
// fov slider at its end): the matrix must be finite and its cot(fov/2) right.
TEST(Extremes, Task2_FovNearZeroGivesAFiniteMatrix) {
    const Mat4 m = perspective(1e-6, 1.25, 0.1, 100);
    ASSERT_TRUE(camtest::finite(m)) << "fov 1e-6 degrees must give a finite matrix";
    EXPECT_NEAR(m[1][1] / double(cotDegL(1e-6L)), 1.0, 1e-12);
    EXPECT_NEAR(m[0][0] / double(cotDegL(1e-6L) / 1.25L), 1.0, 1e-12);
}

// Guards against: a matrix that collapses or goes infinite at 179.999 degrees (tan(fov/2) is
// 1.1e5 there, its cotangent 8.7e-6).
TEST(Extremes, Task2_FovNear180GivesAFiniteMatrix) {
    const Mat4 m = perspective(179.999, 1, 0.1, 100);
    ASSERT_TRUE(camtest::finite(m)) << "fov 179.999 degrees must give a finite matrix";
    EXPECT_GT(m[1][1], 0.0);
    EXPECT_NEAR(m[1][1] / double(cotDegL(179.999L)), 1.0, 1e-9);
}

// Guards against: fov conversions that reach or pass 180 (or 0) near the ends of the range.
TEST(Extremes, Task4_FovConversionsStayInsideTheRange) {
    const double a = horizontalFov(179.999, 2), b = verticalFov(179.999, 0.5);
    EXPECT_TRUE(a > 179.999 && a < 180) << a;
    EXPECT_TRUE(b > 179.999 && b < 180) << b;
    EXPECT_NEAR(horizontalFov(1e-6, 2) / 2e-6, 1.0, 1e-9) << "tiny angles scale with the aspect";
    EXPECT_NEAR(verticalFov(1e-6, 4) / 0.25e-6, 1.0, 1e-9);
    const glm::dvec2 s = viewWindowSize(1e-6, 1, 1);
    EXPECT_NEAR(s.y / double(2 * std::tan(1e-6L * kPiL / 360)), 1.0, 1e-12);
}

// ---------------------------------------------------------------- up nearly along the view

// Guards against: giving up too early: up 1e-6 radians off the view direction still makes a
// camera, and its axes are orthonormal.
TEST(Extremes, Task1_UpAlmostAlongTheViewStillMakesACamera) {
    const Vec3 eye(0, 5, 0), target(0, 0, 0), up(std::sin(1e-6), std::cos(1e-6), 0);
    const Mat4 m = worldToCamera(eye, target, up);
    ASSERT_TRUE(camtest::finite(m));
    const glm::dmat3 r(m);
    const glm::dmat3 e = glm::transpose(r) * r - glm::dmat3(1.0);
    for (int c = 0; c < 3; ++c)
        for (int k = 0; k < 3; ++k)
            EXPECT_NEAR(e[c][k], 0.0, 1e-9) << "axes not orthonormal";
    EXPECT_NEAR(glm::length(camtest::toNdc(m, eye)), 0.0, 1e-12);
    // up leans towards +x, so +x is up in the picture: camera y of (1, 0, 0) is ~1
    EXPECT_NEAR(camtest::toNdc(m, {1, 5, 0}).y, 1.0, 1e-9);
}

// ---------------------------------------------------------------- values no camera has

// Guards against: a NaN camera from up parallel to the view direction: it must be a clear error.
TEST(BadInput, Task1_UpAlongTheViewIsAnErrorNotNaN) {
    const char* why = "up parallel to the view direction leaves the camera's roll undetermined: "
                      "refuse it with cg::InputError saying so, do not return NaN (§13.4)";
    expectRefused([] { worldToCamera({0, 5, 0}, {0, 0, 0}, {0, 1, 0}); }, "parallel", why);
    expectRefused([] { worldToCamera({0, 5, 0}, {0, 0, 0}, {0, -3, 0}); }, "parallel", why);
    expectRefused([] { worldToCamera({1, 1, 1}, {0, 0, 0}, {2, 2, 2 + 1e-12}); }, "parallel", why);
}

TEST(BadInput, Task1_NoViewDirectionOrNoUpIsAnError) {
    expectRefused(
        [] {
            worldToCamera({1, 2, 3}, {1, 2, 3}, {0, 1, 0});
        },
        "same point", "eye == target: there is no view direction");
    expectRefused(
        [] {
            worldToCamera({0, 0, 5}, {0, 0, 0}, {0, 0, 0});
        },
        "zero", "up = 0 says nothing about up");
    expectRefused([] { worldToCamera({0, 0, kNaN}, {0, 0, 0}, {0, 1, 0}); }, "finite", "a NaN eye");
}

// Guards against: accepting a field of view of exactly 0 or 180 degrees (cot 0 is infinite,
// the view window infinitely wide), or outside (0, 180), or NaN.
TEST(BadInput, Task2_FovOf0Or180IsAnError) {
    for (double fov : {0.0, 180.0, -10.0, 200.0, kNaN, kInf})
        expectRefused([fov] { perspective(fov, 1, 0.1, 10); }, "field of view",
                      "fov " + std::to_string(fov) +
                          ": a perspective field of view is strictly "
                          "between 0 and 180 degrees");
}

TEST(BadInput, Task2_NearAndFarMustBeOrdered) {
    for (auto [n, f] : {std::pair{0.0, 10.0}, std::pair{-1.0, 10.0}, std::pair{5.0, 5.0},
                        std::pair{5.0, 1.0}, std::pair{0.1, kInf}, std::pair{kNaN, 1.0}})
        expectRefused([n, f] { perspective(60, 1, n, f); }, "near",
                      "near " + std::to_string(n) + ", far " + std::to_string(f) +
                          ": a perspective camera needs 0 < near < far, finite");
}

TEST(BadInput, Task2_AspectMustBePositive) {
    for (double a : {0.0, -1.5, kNaN, kInf})
        expectRefused([a] { perspective(60, a, 0.1, 10); }, "aspect",
                      "aspect " + std::to_string(a) + " is no picture's width / height");
}

TEST(BadInput, Task3_EmptyBoxIsAnError) {
    expectRefused([] { orthographic(1, 1, 0, 1, 0, 1); }, "left < right", "left == right");
    expectRefused([] { orthographic(0, 1, 2, -2, 0, 1); }, "bottom < top", "bottom > top");
    expectRefused([] { orthographic(0, 1, 0, 1, 3, 3); }, "near < far", "near == far");
    expectRefused([] { orthographic(0, kInf, 0, 1, 0, 1); }, "finite", "an infinite box");
}

TEST(BadInput, Task4_FovOutOfRangeIsAnError) {
    expectRefused([] { horizontalFov(180, 1); }, "field of view", "fov 180");
    expectRefused([] { verticalFov(0, 1); }, "field of view", "fov 0");
    expectRefused([] { horizontalFov(60, 0); }, "aspect", "aspect 0");
    expectRefused([] { viewWindowSize(60, 1, 0); }, "distance", "distance 0");
}

// ---------------------------------------------------------------- bad scene files

namespace {
const std::string kModel = "vertex 0 0 0\nvertex 1 0 0\nedge 0 1\n";
std::string view(const std::string& name, const std::string& fov, const std::string& up) {
    return "view " + name + "\n  projection perspective\n  eye 0 5 0\n  target 0 0 0\n  up " + up +
           "\n  fovy " + fov + "\n  near 0.1\n  far 10\nend\n";
}
// Parses `text` as bad.txt; expects cg::InputError starting "bad.txt:<line>: ", with `what`.
void expectBadScene(const std::string& text, int line, const std::string& what) {
    std::istringstream in(text);
    try {
        parseScene(in, "bad.txt");
        ADD_FAILURE() << "accepted a bad scene; expected an error at bad.txt:" << line;
    } catch (const cg::NotImplemented&) {
        throw;
    } catch (const cg::InputError& e) {
        const std::string m = e.what();
        EXPECT_EQ(m.rfind("bad.txt:" + std::to_string(line) + ": ", 0), 0u) << m;
        EXPECT_NE(m.find(what), std::string::npos) << "should mention '" << what << "': " << m;
        EXPECT_EQ(m.find('\n'), std::string::npos) << "one line: " << m;
    }
}
} // namespace

// Guards against: a scene whose view has fov 180 being drawn at all. The parser checks each view
// with your worldToClip and reports your message at the view's line.
TEST(BadInput, Task6_SceneWithFov180NamesItsLine) {
    expectBadScene(kModel + view("ok", "60", "0 0 -1") + view("wide", "180", "0 0 -1"), 13,
                   "field of view");
}

TEST(BadInput, Task6_SceneWithUpAlongTheViewNamesItsLine) {
    expectBadScene(kModel + "\n# down\n" + view("down", "60", "0 1 0"), 6, "parallel");
}

// ---------------------------------------------------------------- the driver on bad input

namespace {
struct BadRun {
    int rc;
    std::string err;
    bool wroteNothing;
};
BadRun runOnScene(const std::string& text) {
    const fs::path dir = fs::temp_directory_path() / ("camera-bad-" + std::to_string(getpid()));
    fs::remove_all(dir);
    fs::create_directories(dir / "out");
    std::ofstream(dir / "bad.txt") << text;
    BadRun r;
    r.rc = camtest::runLabDriver(
        "--scene " + (dir / "bad.txt").string() + " --out " + (dir / "out").string(), r.err);
    r.wroteNothing = fs::is_empty(dir / "out");
    fs::remove_all(dir);
    return r;
}
void expectOneLineError(const BadRun& r, const std::string& words) {
    EXPECT_EQ(r.rc, 1) << "exit code 1 on bad input; stderr was: " << r.err;
    EXPECT_NE(r.err.find(words), std::string::npos) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << "one line: " << r.err;
    EXPECT_TRUE(r.wroteNothing) << "no output may be written on bad input";
}
} // namespace

// Guards against: a view your Task 13.6 refuses (a 180 degree field of view) producing pictures, a
// crash, or half-written output. (The driver's own checks of the file, a malformed number or an
// unknown --view, are given code: tests/13-camera/bad/ holds them, in no rubric.)
TEST(BadInput, Task6_DriverRejectsFov180WithOneLineAndNoOutput) {
    expectOneLineError(runOnScene(kModel + view("v", "180", "0 0 -1")), "bad.txt:4: view 'v'");
}

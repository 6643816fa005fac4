// Lab 29-light-transport at the edges (handouts/README.md: albedo near 1). Each test names the
// failure it guards against. Expected values are the closed forms of support.h.
#include "light_transport.h"
#include "support.h"
#include <chrono>
#include <cmath>
#include <gtest/gtest.h>
#include <string>

using namespace lt;
using namespace lttest;

// ---------------------------------------------------------------- Task 29.1

// Guards against: multiplying two raw cosines, which are both negative when each point is
// behind the other's surface, so their product is positive and light leaks through walls.
TEST(Extremes, Task1_PointsBehindContributeNothing) {
    const char* hint = "a point behind either surface contributes 0: clamp each cosine at 0 "
                       "before multiplying (§29.4)";
    // Back to back: y behind x's surface and x behind y's.
    EXPECT_EQ(transportKernel({0, 0, 0}, {0, 0, -1}, {0, 0, 2}, {0, 0, 1}, 0.5), 0.0) << hint;
    // One facing, one turned away.
    EXPECT_EQ(transportKernel({0, 0, 0}, {0, 0, 1}, {0, 0, 2}, {0, 0, 1}, 0.5), 0.0) << hint;
    EXPECT_EQ(transportKernel({0, 0, 0}, {0, 0, -1}, {0, 0, 2}, {0, 0, -1}, 0.5), 0.0) << hint;
    // Grazing: y in x's tangent plane.
    EXPECT_NEAR(transportKernel({0, 0, 0}, {0, 0, 1}, {1, 0, 0}, {-1, 0, 0}, 0.5), 0.0, 1e-17)
        << hint;
}

// ---------------------------------------------------------------- Task 29.2

// Guards against: the ends of the parameters. A cap at the north pole alone (capZ = 1) emits
// nothing; the whole wall (capZ = -1) is the furnace, L = Le / (1 - rho); rho = 0 leaves the
// emission alone; K = 0 is the emission; and at rho = 0.999 the partial sum after 6904
// bounces is still 0.1% short.
TEST(Extremes, Task2_EndsOfTheParameters) {
    const glm::dvec3 side(1, 0, 0), south(0, 0, -1);
    EXPECT_EQ(exactRadiance(scene(1, 0.5), side), 0.0) << "a cap of area 0 emits nothing";
    EXPECT_NEAR(exactRadiance(scene(-1, 0.75, 0, 1, 2), south), 8.0, 1e-12)
        << "the furnace: Le / (1 - rho) = 2 / 0.25";
    EXPECT_NEAR(exactRadiance(scene(0.5, 0.0), south), 0.0, 1e-15) << "rho = 0: emission only";
    EXPECT_NEAR(exactRadiance(scene(0.5, 0.0), glm::dvec3(0, 0, 1)), 1.0, 1e-15)
        << "rho = 0: emission only";
    EXPECT_NEAR(exactPartialSum(scene(0.5, 0.9), glm::dvec3(0, 0, 1), 0), 1.0, 1e-15)
        << "S_0 is the emission alone";
    const SphereScene hot = scene(-1, 0.999);
    const double K = 6904;
    EXPECT_NEAR(exactPartialSum(hot, south, int(K)) / wantRadiance(hot, south),
                1 - std::pow(0.999, K + 1), 1e-9)
        << "the furnace's S_K is Le (1 - rho^(K+1)) / (1 - rho) (§29.7)";
}

// ---------------------------------------------------------------- Task 29.3

// Guards against: trusting a fixed number of bounces. The furnace's partial sums are
// S_K = Le (1 - rho^(K+1)) / (1 - rho), so the relative error after K bounces is rho^(K+1):
// below 1e-3 first at K + 1 = ceil(ln 1e-3 / ln rho). At rho = 0.5 that is K = 9; at 0.999,
// K = 6904 (predicted: ln(1e-3) / ln(0.999) = 6904.3). A series stopped at 100 bounces is still
// 90% short there; one summed in float stalls long before.
TEST(Extremes, Task3_AlbedoNearOneNeedsThousandsOfBounces) {
    for (const double rho : {0.5, 0.9, 0.999}) {
        const SphereScene s = scene(-1, rho);
        const int n = 4;
        const std::vector<std::vector<double>> sums =
            neumannSeries(transportMatrix(s, n), zoneEmission(s, n), 8000);
        ASSERT_EQ(sums.size(), 8001u) << "S_0 .. S_8000";
        const double exact = 1 / (1 - rho);
        int measured = -1;
        for (size_t k = 0; k < sums.size() && measured < 0; ++k)
            if (std::abs(sums[k][0] - exact) < 1e-3 * exact) measured = int(k);
        const int predicted = int(std::ceil(std::log(1e-3) / std::log(rho))) - 1;
        EXPECT_EQ(measured, predicted)
            << "rho = " << rho << ": the relative error of S_K is rho^(K+1), so the first K "
            << "within 1e-3 is ceil(ln 1e-3 / ln rho) - 1 = " << predicted << "; after 100 "
            << "bounces the series gave " << sums[100][0] << " of " << exact << " (§29.7)";
        EXPECT_NEAR(sums.back()[0] / exact, 1 - std::pow(rho, 8001), 1e-10)
            << "rho = " << rho << ": S_8000 should be 1 - rho^8001 of the limit, to rounding";
    }
}

// Guards against: a cap edge that falls inside a zone (a zone half in the cap) or exactly on a
// zone boundary, and one zone for the whole sphere.
TEST(Extremes, Task3_CapEdgesAndOneZone) {
    const std::vector<double> one = zoneEmission(scene(0.5, 0.5), 1);
    ASSERT_EQ(one.size(), 1u);
    EXPECT_NEAR(one[0], 0.25, 1e-15) << "one zone: the mean emission over the whole wall";
    const std::vector<double> edge = zoneEmission(scene(0.0, 0.5), 4);
    ASSERT_EQ(edge.size(), 4u);
    for (int i = 0; i < 4; ++i)
        EXPECT_NEAR(edge[size_t(i)], i < 2 ? 0.0 : 1.0, 1e-15)
            << "a cap edge on a zone boundary (z = 0 with 4 zones): zone " << i;
    const std::vector<double> none = zoneEmission(scene(1, 0.5), 3);
    for (const double e : none)
        EXPECT_EQ(e, 0.0) << "capZ = 1: no zone emits";
    const std::vector<std::vector<double>> s1 = neumannSeries({0.5}, {1.0}, 3);
    ASSERT_EQ(s1.size(), 4u);
    EXPECT_NEAR(s1[3][0], 1.875, 1e-15) << "1 + 0.5 + 0.25 + 0.125";
    const std::vector<std::vector<double>> s0 = neumannSeries({0.5}, {1.0}, 0);
    ASSERT_EQ(s0.size(), 1u) << "bounces = 0: S_0 alone";
    EXPECT_EQ(s0[0][0], 1.0);
}

// ---------------------------------------------------------------- Task 29.4

// Guards against: a bounce limit hidden in the tracer (64 or 256 bounces are harmless at
// albedo 0.5 and lose most of the light at 0.999) and roulette that is not reweighted. The
// furnace at rho = 0.999: L = 1000; a path's radiance is its number of vertices, geometric with
// mean 1000 and standard deviation sqrt(rho) / (1 - rho) = 999.5, so 2000 paths give a
// standard error of 22.3; a tracer cut at 256 bounces gives 226, 35 standard errors short.
TEST(Extremes, Task4_AlbedoNearOneStaysUnbiased) {
    const SphereScene s = scene(-1, 0.999);
    const int n = 2000;
    const cg::RunningStats st = estimateAt(s, {0.3, -0.4, 0.5}, {}, n, 23);
    const double sigma = std::sqrt(0.999) / 0.001 / std::sqrt(double(n));
    ASSERT_TRUE(std::isfinite(st.mean()));
    EXPECT_LT(std::abs(st.mean() - 1000.0), kZBound * sigma)
        << "the furnace at rho = 0.999 should give 1000: " << st.mean() << " from " << n
        << " paths, standard error " << sigma << " (z = " << (st.mean() - 1000) / sigma
        << "). With roulette no path needs a bounce limit; is one hidden in the tracer? (§29.7)";
}

// Guards against: 0 / 0 when rho = 0 (the mirror's share rho_s / rho without roulette), and
// paths that go on after everything is absorbed.
TEST(Extremes, Task4_AlbedoZeroEndsAtTheFirstHit) {
    const SphereScene s = scene(0.5, 0.0);
    for (const bool roulette : {true, false}) {
        cg::Rng rng(seeded(3), 2);
        Path path;
        TraceOptions o;
        o.roulette = roulette;
        o.maxBounces = roulette ? -1 : 10;
        tracePath(s, {0, 0, 0}, {0, 0, 1}, rng, o, path);
        ASSERT_EQ(path.vertices.size(), 1u)
            << (roulette ? "with" : "without")
            << " roulette, rho = 0 absorbs everything at the first hit: one vertex";
        EXPECT_EQ(path.vertices[0].event, 'A');
        EXPECT_EQ(pathRadiance(path), 1.0) << "the cap seen directly: Le = 1, not NaN";
    }
}

// Guards against: drifting off the wall over thousands of bounces, and throughput lost to
// rounding. Without roulette at rho = 0.999, 5000 bounces: every vertex on the wall and the
// throughput rho^k to within rounding.
TEST(Extremes, Task4_ThousandsOfBouncesStayOnTheWall) {
    const SphereScene s = scene(-1, 0.6, 0.399, 3.0);
    cg::Rng rng(seeded(9), 2);
    Path path;
    TraceOptions o;
    o.maxBounces = 5000;
    o.roulette = false;
    tracePath(s, {0.1, 0.2, 0.3}, glm::normalize(glm::dvec3(1, 1, 1)), rng, o, path);
    ASSERT_EQ(path.vertices.size(), 5001u);
    for (size_t k = 0; k < path.vertices.size(); k += 250) {
        EXPECT_NEAR(glm::length(path.vertices[k].point) / 3.0, 1.0, 1e-12) << "vertex " << k;
        EXPECT_NEAR(path.vertices[k].throughput / std::pow(0.999, double(k)), 1.0, 1e-10)
            << "vertex " << k << ": without roulette each bounce weighs rho";
    }
    EXPECT_NEAR(pathRadiance(path) * 0.001 / (1 - std::pow(0.999, 5001.0)), 1.0, 1e-10)
        << "the furnace's S_5000";
}

// ---------------------------------------------------------------- Task 29.5

// Guards against: a star over something that can match the empty string ("(D*)*",
// "(|S)*") looping forever, and recursion as deep as the string (a million letters).
TEST(Extremes, Task5_EmptyLoopsAndLongPathsEnd) {
    const std::string many = "L" + std::string(1000000, 'D') + "E";
    EXPECT_TRUE(compileHeckbert("LD*E")(many)) << "a path of a million diffuse bounces";
    EXPECT_TRUE(compileHeckbert("L(D*)*E")(many)) << "a star over a star";
    EXPECT_FALSE(compileHeckbert("L(D*)*S")(many)) << "a star over a star, no match";
    EXPECT_TRUE(compileHeckbert("L(|D)*E")(many)) << "a star over an empty alternative";
    EXPECT_TRUE(compileHeckbert("(S?)*")("")) << "the empty string, a star over '?'";
}

// Guards against: the empty pattern and empty sides of '|' (they match the empty string, and
// only it), and a pattern that matches a prefix or a substring instead of the whole string.
TEST(Extremes, Task5_EmptyPatternsAndWholeStrings) {
    EXPECT_TRUE(compileHeckbert("")("")) << "the empty pattern matches the empty string";
    EXPECT_FALSE(compileHeckbert("")("LE")) << "and nothing else";
    EXPECT_TRUE(compileHeckbert("L|")("")) << "an empty side of '|'";
    EXPECT_TRUE(compileHeckbert("|L")("L"));
    EXPECT_FALSE(compileHeckbert("LD")("LDE")) << "the whole string must match, not a prefix";
    EXPECT_FALSE(compileHeckbert("DE")("LDE")) << "the whole string must match, not a suffix";
    EXPECT_TRUE(compileHeckbert("()")("")) << "an empty group";
}

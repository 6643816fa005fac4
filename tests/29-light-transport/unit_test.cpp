// Lab 29-light-transport: Unit tests (each task against closed forms derived in the comments,
// hand-made paths, std::regex and chi-square) and Images (the pictures rendered through the
// student's tracer against converged references made by the solution). Extremes are in
// extremes_test.cpp. Test names carry the task id (Task2_ = Task 29.2).
#include "cg/testing.h"
#include "light_transport.h"
#include "pictures.h"
#include "support.h"
#include <cmath>
#include <gtest/gtest.h>
#include <regex>
#include <string>
#include <vector>

using namespace lt;
using namespace lttest;

// ---------------------------------------------------------------- Task 29.1

// Two points facing each other 2 m apart: cos = cos = 1, r^2 = 4: rho / (4 pi). x at the
// origin facing +z, y = (1, 0, 1) facing (-1, 0, -1) / sqrt 2: the direction x -> y is
// (1, 0, 1) / sqrt 2, so cos(theta_x) = 1 / sqrt 2 and cos(theta_y) = 1, r^2 = 2: the kernel
// is rho / pi * (1 / sqrt 2) / 2. Tilt x's normal to (1, 0, 0): cos(theta_x) = 1 / sqrt 2
// still, and y's normal to (0, 0, -1): cos(theta_y) = 1 / sqrt 2.
TEST(Unit, Task1_KernelValues) {
    const char* hint = "the kernel is (rho / pi) cos(theta_x) cos(theta_y) / |x - y|^2, both "
                       "cosines measured against the line between the points: is a cosine "
                       "missing, or the distance not squared? (§29.2.1, §29.4)";
    const double r2 = 1 / std::sqrt(2.0);
    EXPECT_NEAR(transportKernel({0, 0, 0}, {0, 0, 1}, {0, 0, 2}, {0, 0, -1}, 0.6),
                0.6 / (4 * kPi), 1e-15)
        << hint;
    EXPECT_NEAR(transportKernel({0, 0, 0}, {0, 0, 1}, {1, 0, 1}, {-r2, 0, -r2}, 0.5),
                0.5 / kPi * r2 / 2, 1e-15)
        << hint;
    EXPECT_NEAR(transportKernel({0, 0, 0}, {1, 0, 0}, {1, 0, 1}, {0, 0, -1}, 0.5),
                0.5 / kPi * 0.5 / 2, 1e-15)
        << hint;
    EXPECT_NEAR(transportKernel({0, 0, 0}, {0, 0, 1}, {3, 0, 4}, {0, 0, -1}, 1.0),
                1.0 / kPi * 0.8 * 0.8 / 25, 1e-15)
        << hint;
}

// Two points of a sphere of radius R with inward normals: the chord of length r makes the same
// angle with both normals, cos = r / (2R), so the kernel is (rho / pi) (r / 2R)^2 / r^2 =
// rho / (4 pi R^2) whatever the pair. Times the wall's area 4 pi R^2: rho, the share of the
// light a bounce keeps.
TEST(Unit, Task1_KernelOnTheSphere) {
    for (const double R : {1.0, 0.25, 30.0})
        for (int i = 0; i < 12; ++i) {
            const glm::dvec3 x = R * dir(0.2 + 0.23 * i, 0.7 * i);
            const glm::dvec3 y = R * dir(2.9 - 0.21 * i, 2.0 + 1.3 * i);
            const double k = transportKernel(x, -x / R, y, -y / R, 0.8);
            const double want = 0.8 / (4 * kPi * R * R);
            EXPECT_NEAR(k / want, 1.0, 1e-12)
                << "R = " << R << ": the kernel between two points of a sphere is rho / (4 pi "
                << "R^2) for any two; yours is " << k / want << " times that."
                << (std::abs(k / want - kPi) < 1e-6
                        ? " A factor pi: the Lambertian BRDF is rho / pi (missing 1/pi)."
                        : "")
                << " (§29.2.1, §29.6)";
        }
}

// ---------------------------------------------------------------- Task 29.2

// The closed form at points on and off the cap, for several caps, albedos and radii; and the
// whole glowing wall (capZ = -1) with a mirror: L = Le / (1 - rho_d - rho_s).
TEST(Unit, Task2_ExactRadiance) {
    const char* hint = "average L(y) = Le(y) + rho A over the wall: A = mean(Le) + rho A, so "
                       "A = mean(Le) / (1 - rho), and the mean emission is Le times the cap's "
                       "share of the area, (1 - capZ) / 2 (§29.6)";
    const SphereScene cases[] = {scene(0.5, 0.5), scene(0.6, 0.7, 0, 2.0, 3.0),
                                 scene(-0.2, 0.9, 0, 0.1), scene(0.95, 0.3),
                                 scene(-1, 0.5, 0.3), scene(-1, 0.2, 0.0, 5.0, 2.0)};
    for (const SphereScene& s : cases)
        for (const glm::dvec3& d : {dir(0.05, 0), dir(1.0, 2), dir(2.0, 4), dir(3.1, 1)}) {
            const glm::dvec3 y = s.radiusM * d;
            EXPECT_NEAR(exactRadiance(s, y), wantRadiance(s, y), 1e-12 * wantRadiance(s, y))
                << "capZ " << s.capZ << ", rho_d " << s.diffuseAlbedo << ", rho_s "
                << s.specularAlbedo << ", at z = " << y.z / s.radiusM << " R. " << hint;
        }
}

// S_K = Le(y) + m (rho + ... + rho^K): for rho = 1/2 and m = 1/4 (capZ = 0.5, Le = 1) off the
// cap, S_0 = 0, S_1 = 1/8, S_2 = 3/16, S_3 = 7/32, tending to m rho / (1 - rho) = 1/4.
TEST(Unit, Task2_ExactPartialSums) {
    const SphereScene s = scene(0.5, 0.5);
    const glm::dvec3 south(0, 0, -1), north(0, 0, 1);
    const double want[] = {0.0, 1.0 / 8, 3.0 / 16, 7.0 / 32};
    for (int K = 0; K < 4; ++K)
        EXPECT_NEAR(exactPartialSum(s, south, K), want[K], 1e-15)
            << "K = " << K << ": the first K bounces add m rho^k each, k = 1 .. K; S_0 is the "
               "emission alone (§29.6, §29.7)";
    for (const SphereScene& t : {scene(0.6, 0.7, 0, 2.0, 3.0), scene(-1, 0.5, 0.3)})
        for (int K : {0, 1, 2, 5, 17, 60})
            for (const glm::dvec3& y : {t.radiusM * north, t.radiusM * south})
                EXPECT_NEAR(exactPartialSum(t, y, K), wantPartialSum(t, y, K),
                            1e-12 * wantRadiance(t, y))
                    << "K = " << K << ", z = " << y.z / t.radiusM
                    << " R: S_K = Le(y) + m (rho + ... + rho^K) (§29.7)";
}

// ---------------------------------------------------------------- Task 29.3

// Five zones: boundaries at z = -1, -0.6, -0.2, 0.2, 0.6, 1 (R = 1). A cap above 0.5 covers a
// quarter of zone 3 ([0.2, 0.6]: 0.1 of its 0.4) and all of zone 4.
TEST(Unit, Task3_ZoneEmission) {
    const std::vector<double> Le = zoneEmission(scene(0.5, 0.5, 0, 1.0, 2.0), 5);
    ASSERT_EQ(Le.size(), 5u) << "one mean emission per zone";
    const double want[] = {0, 0, 0, 0.5, 2.0};
    for (int i = 0; i < 5; ++i)
        EXPECT_NEAR(Le[size_t(i)], want[i], 1e-14)
            << "zone " << i << ": Le times the fraction of the zone's z range inside the cap";
    // The same on a sphere of radius 3 (the cap is z >= capZ R): nothing changes.
    const std::vector<double> big = zoneEmission(scene(0.5, 0.5, 0, 3.0, 2.0), 5);
    for (int i = 0; i < 5; ++i)
        EXPECT_NEAR(big[size_t(i)], want[i], 1e-13) << "R = 3, zone " << i;
}

// T_ij = kernel * area_j = rho_d / (4 pi R^2) * (4 pi R^2 / n) = rho_d / n for every entry.
TEST(Unit, Task3_TransportMatrixIsAlbedoOverZones) {
    for (const double R : {1.0, 2.5})
        for (const int n : {1, 3, 8}) {
            const std::vector<double> T = transportMatrix(scene(0.5, 0.6, 0, R), n);
            ASSERT_EQ(T.size(), size_t(n * n)) << "n x n, row-major";
            for (size_t e = 0; e < T.size(); ++e)
                EXPECT_NEAR(T[e], 0.6 / n, 1e-13)
                    << "R = " << R << ", " << n << " zones, entry " << e
                    << ": kernel rho_d / (4 pi R^2) times the zone's area 4 pi R^2 / n (§29.4)";
        }
}

// Each zone's mean of the exact partial sum: its mean emission plus m (rho + ... + rho^K).
// On these zones the discretized operator is exact, so the series must agree to rounding.
TEST(Unit, Task3_NeumannMatchesClosedForm) {
    const SphereScene s = scene(0.35, 0.65);
    const int n = 10, K = 30;
    const std::vector<double> Le = zoneEmission(s, n);
    const std::vector<std::vector<double>> sums = neumannSeries(transportMatrix(s, n), Le, K);
    ASSERT_EQ(sums.size(), size_t(K + 1))
        << "neumannSeries(T, Le, K) returns the K + 1 partial sums S_0 .. S_K"
        << (sums.size() == size_t(K) ? ": one bounce short" : "") << " (§29.7)";
    double series = 0, power = 1;
    for (int k = 0; k <= K; ++k) {
        if (k > 0) series += (power *= 0.65);
        ASSERT_EQ(sums[size_t(k)].size(), size_t(n));
        for (int i = 0; i < n; ++i)
            EXPECT_NEAR(sums[size_t(k)][size_t(i)], Le[size_t(i)] + meanEmission(s) * series,
                        1e-12)
                << "S_" << k << ", zone " << i << ": S_0 = Le and S_k = Le + T S_(k-1)"
                << (k > 0 && std::abs(sums[size_t(k)][size_t(i)] -
                                      (Le[size_t(i)] + meanEmission(s) * (series - power))) <
                                 1e-12
                        ? ": this is S_(k-1), one bounce short"
                        : "")
                << " (§29.7)";
    }
}

// ---------------------------------------------------------------- Task 29.4

namespace {
const char* kWeightHint = "a diffuse bounce weighs f cos(theta) / (pdf * P(D)) = (rho_d / pi) "
                          "cos / ((cos / pi) P(D)): 1 with roulette (P(D) = rho_d), rho without "
                          "(P(D) = rho_d / rho). Is the cosine missing, or the 1 / pi, or the "
                          "event's probability? (§29.5, §29.7)";
} // namespace

// With roulette every surviving bounce weighs exactly 1 (the event's probability is its albedo);
// without, every bounce weighs rho = rho_d + rho_s.
TEST(Unit, Task4_ScatterWeights) {
    const SphereScene s = scene(0.5, 0.5, 0.3);
    const glm::dvec3 y = dir(2.0, 0.4), in = glm::normalize(glm::dvec3(0.3, -0.2, -0.9));
    for (const double u1 : {0.01, 0.3, 0.77, 0.999})
        for (const double u2 : {0.02, 0.5, 0.9}) {
            const Bounce d = scatter(s, y, in, {0.2, u1, u2}, true);
            ASSERT_EQ(d.event, 'D') << "with roulette, u.x = 0.2 < rho_d = 0.5 is diffuse";
            EXPECT_NEAR(d.weight, 1.0, 1e-12) << kWeightHint;
            EXPECT_NEAR(glm::length(d.direction), 1.0, 1e-12);
            EXPECT_GT(glm::dot(d.direction, inwardNormal(y)), 0.0) << "into the sphere";
            const Bounce n = scatter(s, y, in, {0.6, u1, u2}, false);
            ASSERT_EQ(n.event, 'D') << "without roulette, u.x = 0.6 >= rho_s / rho = 0.375 is "
                                       "diffuse";
            EXPECT_NEAR(n.weight, 0.8, 1e-12) << kWeightHint;
        }
    const Bounce m = scatter(s, y, in, {0.6, 0.5, 0.5}, true);
    ASSERT_EQ(m.event, 'S') << "with roulette, 0.5 <= u.x = 0.6 < 0.8 is the mirror";
    EXPECT_NEAR(m.weight, 1.0, 1e-12) << "the mirror's weight rho_s / P(S) is 1 with roulette";
    const Bounce ms = scatter(s, y, in, {0.1, 0.5, 0.5}, false);
    ASSERT_EQ(ms.event, 'S') << "without roulette, u.x = 0.1 < rho_s / rho = 0.375 is the mirror";
    EXPECT_NEAR(ms.weight, 0.8, 1e-12) << "the mirror's weight rho_s / P(S) is rho without roulette";
    const Bounce a = scatter(s, y, in, {0.9, 0.5, 0.5}, true);
    EXPECT_EQ(a.event, 'A') << "with roulette, u.x = 0.9 >= rho = 0.8: absorbed";
    EXPECT_EQ(a.weight, 0.0);
}

// At the south pole the inward normal is +z: (0.6, 0, -0.8) leaves as (0.6, 0, 0.8). At
// (1, 0, 0)·R the normal is -x: (0.8, 0.6, 0) leaves as (-0.8, 0.6, 0).
TEST(Unit, Task4_MirrorDirection) {
    const SphereScene s = scene(0.5, 0.0, 0.9, 2.0);
    const Bounce a = scatter(s, {0, 0, -2}, {0.6, 0, -0.8}, {0.3, 0.5, 0.5}, true);
    ASSERT_EQ(a.event, 'S');
    EXPECT_NEAR(glm::length(a.direction - glm::dvec3(0.6, 0, 0.8)), 0.0, 1e-14)
        << "the mirror direction is d - 2 (d . n) n, n the inward normal (§29.5)";
    const Bounce b = scatter(s, {2, 0, 0}, {0.8, 0.6, 0}, {0.3, 0.5, 0.5}, false);
    ASSERT_EQ(b.event, 'S');
    EXPECT_NEAR(glm::length(b.direction - glm::dvec3(-0.8, 0.6, 0)), 0.0, 1e-14)
        << "the mirror direction is d - 2 (d . n) n, n the inward normal (§29.5)";
}

// The event of a roulette bounce is D with probability rho_d, S with rho_s and A with 1 - rho,
// and a diffuse bounce lands uniformly over the wall's area (support.h says why). 40000
// bounces from the south pole into 66 cells: 'A', 'S', and 'D' in 8 slices of z by 8 sectors.
TEST(Unit, Task4_ScatterChoosesEventsByAlbedo) {
    expectScatterFits(scene(0.5, 0.55, 0.25), 40000, 8, 8, 41,
                      "With roulette u.x picks D below rho_d, S below rho_d + rho_s, else A; the "
                      "diffuse direction is cosineDirection about the inward normal (§29.5, "
                      "§29.7)");
}

// A hand-made path: throughputs 1, 0.5, 0.25 and emissions 2, 0, 4: 2 + 0 + 1 = 3.
TEST(Unit, Task4_PathRadianceSumsItsVertices) {
    EXPECT_NEAR(pathRadiance(handPath("DDA", {2, 0, 4}, {1, 0.5, 0.25})), 3.0, 1e-15)
        << "the sum of throughput * emitted over the vertices, each vertex's emission once: "
           "emission counted twice? (§29.7)";
    EXPECT_NEAR(pathRadiance(handPath("SA", {0, 3}, {1, 0.8})), 2.4, 1e-15)
        << "the sum of throughput * emitted over the vertices (§29.7)";
    EXPECT_EQ(pathRadiance(Path{}), 0.0) << "a path without vertices brings nothing";
}

// Without roulette and with rho_s = 0, every bounce is diffuse with weight rho_d: three bounces
// give four vertices with throughputs 1, rho_d, rho_d^2, rho_d^3, events D, D, D, A; the first
// vertex is where the eye ray meets the wall, and every vertex is on the wall.
TEST(Unit, Task4_TracePathRecordsVertices) {
    const SphereScene s = scene(0.2, 0.5, 0.0, 2.0);
    cg::Rng rng(seeded(5), 1);
    Path path;
    path.vertices.resize(7); // left over from an earlier path: tracePath clears it
    const glm::dvec3 eye(0.3, -0.2, 0.1), d = glm::normalize(glm::dvec3(1, 2, -0.5));
    TraceOptions o;
    o.maxBounces = 3;
    o.roulette = false;
    tracePath(s, eye, d, rng, o, path);
    ASSERT_EQ(path.vertices.size(), 4u)
        << "3 bounces: 4 vertices (the first hit and one after each bounce): an off-by-one in "
           "the bounce count? (§29.7)";
    EXPECT_NEAR(glm::length(path.vertices[0].point - wallHit(s, eye, d)), 0.0, 1e-12)
        << "vertex 0 is where the eye ray meets the wall";
    const std::string events = {path.vertices[0].event, path.vertices[1].event,
                                path.vertices[2].event, path.vertices[3].event};
    EXPECT_EQ(events, "DDDA") << "how the path left each vertex; the last is 'A'";
    for (size_t i = 0; i < 4; ++i) {
        EXPECT_NEAR(path.vertices[i].throughput, std::pow(0.5, double(i)), 1e-14)
            << "vertex " << i << ": the product of the weights of the bounces before it";
        EXPECT_NEAR(glm::length(path.vertices[i].point), 2.0, 1e-12) << "on the wall";
        EXPECT_EQ(path.vertices[i].emitted, emitted(s, path.vertices[i].point));
    }
}

// Paths cut after K bounces, without roulette, estimate the partial sum S_K (§29.7): on and
// off the cap, K = 0, 1, 2, 5.
TEST(Unit, Task4_BounceLimitedPathsGiveThePartialSums) {
    const SphereScene s = scene(0.3, 0.6);
    for (const int K : {0, 1, 2, 5})
        for (const glm::dvec3& d : {glm::dvec3(0, 0, 1), glm::dvec3(0.3, 0.2, -1)}) {
            TraceOptions o;
            o.maxBounces = K;
            o.roulette = false;
            const glm::dvec3 y = wallHit(s, {0, 0, 0}, glm::normalize(d));
            const double want = wantPartialSum(s, y, K);
            const cg::RunningStats st = estimateAt(s, d, o, 20000, 100 + uint64_t(K));
            std::string hint = "K = " + std::to_string(K) + ", z = " + std::to_string(y.z) +
                               ": at most K scattering events give S_K";
            if (K > 0 && std::abs(st.mean() - wantPartialSum(s, y, K - 1)) < 5 * st.standardError())
                hint += "; this looks like S_(K-1): the series truncated one bounce early";
            if (std::abs(st.mean() - wantPartialSum(s, y, K + 1)) < 5 * st.standardError())
                hint += "; this looks like S_(K+1): one bounce too many";
            expectUnbiased(st, want, hint + " (§29.7)");
        }
}

// The furnace with a mirror (the whole wall glows, rho = 0.5 + 0.3): L = 1 / (1 - 0.8) = 5.
// With roulette every weight is 1, so a path's radiance is Le times its number of vertices N,
// which is geometric: P(N = n) = rho^(n-1) (1 - rho), variance rho / (1 - rho)^2 = 20. The
// sample variance of 20000 paths has the standard error 20 sqrt((kurtosis - 1) / n) = 0.40
// (the geometric's kurtosis is 9 + (1 - rho)^2 / rho = 9.05); allowed 5 of them.
TEST(Unit, Task4_RouletteIsUnbiased) {
    const SphereScene s = scene(-1, 0.5, 0.3);
    const cg::RunningStats st = estimateAt(s, {0.2, 0.9, -0.3}, {}, 20000, 7);
    expectUnbiased(st, 5.0,
                   "with roulette a path survives a bounce with probability rho and its weight "
                   "is divided by that probability: f cos / (pdf P(event)) (§29.7)");
    EXPECT_NEAR(st.variance(), 20.0, 2.0)
        << "the variance of one path's radiance should be rho / (1 - rho)^2 = 20: with roulette "
           "each surviving bounce weighs 1, so a path brings Le per vertex (§29.7)";
}

// A Lambertian sphere with a cap (rho_d = 0.7, cap above 0.6 R, mean emission 0.2): off the cap
// L = 0.2 * 0.7 / 0.3 = 0.4667, on it 1.4667. With roulette.
TEST(Unit, Task4_CapEmitterWithRoulette) {
    const SphereScene s = scene(0.6, 0.7);
    for (const glm::dvec3& d : {glm::dvec3(0.1, 0, 1), glm::dvec3(0, 1, 0), glm::dvec3(0, 0, -1)}) {
        const glm::dvec3 y = wallHit(s, {0, 0, 0}, glm::normalize(d));
        expectUnbiased(estimateAt(s, d, {}, 20000, 11), wantRadiance(s, y),
                       "z = " + std::to_string(y.z) +
                           ": Le(y) + rho mean(Le) / (1 - rho) with a cap (§29.6, §29.7)");
    }
}

// ---------------------------------------------------------------- Task 29.5

// Events nearest the eye first: S, D, S, then the end. The light leaving vertex k scattered at
// vertices k - 1, ..., 0 in that order, so read from the light: L, events k - 1 .. 0, E.
TEST(Unit, Task5_HeckbertStrings) {
    const Path p = handPath("SDSA", {1, 1, 1, 1}, {1, 1, 1, 1});
    const std::string want[] = {"LE", "LSE", "LDSE", "LSDSE"};
    for (size_t k = 0; k < 4; ++k) {
        const std::string got = heckbertString(p, k);
        std::string reversed = got.size() > 2 ? got.substr(1, got.size() - 2) : "";
        reversed = "L" + std::string(reversed.rbegin(), reversed.rend()) + "E";
        // S and D confused: the same string but for S where D belongs or D where S does.
        bool confused = got.size() == want[k].size() && got != want[k];
        for (size_t i = 0; confused && i < got.size(); ++i)
            confused = got[i] == want[k][i] || (got[i] == 'S' && want[k][i] == 'D') ||
                       (got[i] == 'D' && want[k][i] == 'S');
        const bool backwards = reversed == want[k] && got != want[k];
        EXPECT_EQ(got, want[k])
            << "the light leaving vertex " << k << " of the path eye -> S -> D -> S -> end"
            << (backwards ? ": the events in the wrong order; read from the light to the eye"
                          : confused ? ": S and D confused"
                                     : "")
            << " (§29.8)";
    }
    const Path d = handPath("DDDA", {1, 1, 1, 1}, {1, 1, 1, 1});
    EXPECT_EQ(heckbertString(d, 3), "LDDDE") << "S and D confused? (§29.8)";
}

namespace {

// Every string over L, D, S, E of length 0 to maxLength.
std::vector<std::string> allStrings(int maxLength) {
    std::vector<std::string> all = {""}, last = {""};
    for (int n = 1; n <= maxLength; ++n) {
        std::vector<std::string> next;
        for (const std::string& s : last)
            for (const char c : {'L', 'D', 'S', 'E'})
                next.push_back(s + c);
        all.insert(all.end(), next.begin(), next.end());
        last.swap(next);
    }
    return all;
}

// Heckbert's patterns and more; each is also ECMAScript regular-expression syntax with the same
// meaning, so std::regex (the reference no one here wrote) says what they match.
const char* kPatterns[] = {"L(D|S)*E",   "LDS*E",        "LS+DE",       "LD?S*E",
                           "L(S|D)+E",   "(L|E)*",       "LD*(S|DD)E",  "L((D|S)(D|S))*E",
                           "L(SD)*S?E",  "E",            "L|E",         "LD*|S+E",
                           "((LD)|S)*E", "L(D(S|E)?)+E", "(D*)*S",      "L(|D)(S|)E",
                           "LE*"};

} // namespace

TEST(Unit, Task5_MatcherAgreesWithStdRegex) {
    const std::vector<std::string> strings = allStrings(6);
    for (const char* pattern : kPatterns) {
        const std::regex reference(pattern, std::regex::ECMAScript);
        const HeckbertMatcher matches = compileHeckbert(pattern);
        int wrong = 0;
        for (const std::string& s : strings) {
            const bool want = std::regex_match(s, reference);
            if (matches(s) == want) continue;
            if (++wrong > 3) break; // three examples say enough
            ADD_FAILURE() << "pattern '" << pattern << "', string '" << s << "': std::regex says "
                          << (want ? "it matches" : "no match") << ", yours the opposite. '*' is "
                          << "zero or more, '+' one or more, '?' zero or one, each of the atom or "
                          << "group just before it; concatenation binds tighter than '|', and "
                          << "the whole string must match (§29.8)";
        }
    }
}

// Patterns that are not one: each refused with a one-line cg::InputError naming the character.
TEST(Unit, Task5_BadPatternsAreRefused) {
    using cg::testing::expectRefused;
    expectRefused([] { compileHeckbert("L(DE"); }, "'('", "an unclosed '(' (L(DE)");
    expectRefused([] { compileHeckbert("LD)E"); }, "')'", "a ')' that closes nothing (LD)E)");
    expectRefused([] { compileHeckbert("LXE"); }, "'X'", "a letter that is not L, D, S, E (LXE)");
    expectRefused([] { compileHeckbert("*LE"); }, "'*'", "an operator with nothing before it");
    expectRefused([] { compileHeckbert("L(+D)E"); }, "'+'", "an operator with nothing before it");
    expectRefused([] { compileHeckbert("L d E"); }, "' '", "a blank (L d E)");
}

namespace {

// The exact radiance the paths of one class bring in the furnace (Le = 1 everywhere) with
// roulette: a path whose light left vertex k after events w_1 .. w_k (read from the light)
// contributes rho(w_1) ... rho(w_k), rho(D) = rho_d and rho(S) = rho_s, whatever the geometry.
// Summed over every word up to length 14 that std::regex accepts in "L" w "E"; the words left
// out carry at most rho^15 / (1 - rho) in all, returned in `remainder`.
double classRadiance(const std::string& pattern, double rhoD, double rhoS, double& remainder) {
    const std::regex reference(pattern, std::regex::ECMAScript);
    double total = 0;
    const int longest = 14;
    for (int k = 0; k <= longest; ++k)
        for (int bits = 0; bits < (1 << k); ++bits) {
            std::string w = "L";
            double weight = 1;
            for (int i = 0; i < k; ++i) {
                const bool mirror = (bits >> i) & 1;
                w += mirror ? 'S' : 'D';
                weight *= mirror ? rhoS : rhoD;
            }
            if (std::regex_match(w + "E", reference)) total += weight;
        }
    const double rho = rhoD + rhoS;
    remainder = std::pow(rho, longest + 1) / (1 - rho);
    return total;
}

} // namespace

// Traced paths in the furnace (rho_d = 0.4, rho_s = 0.2) sorted by class: each class's mean
// radiance against the sum over its words, within 5 standard errors plus the words past
// length 14 (at most 0.6^15 / 0.4 = 1.2e-3). And per path, LE and L(D|S)+E split the whole.
TEST(Unit, Task5_ClassesOfTracedPaths) {
    const SphereScene s = scene(-1, 0.4, 0.2);
    const char* patterns[] = {"LE", "LD+E", "LS+DE", "LDS*E", "L(D|S)*S(D|S)*E", "L(SD|DS)*E"};
    std::vector<HeckbertMatcher> matchers;
    for (const char* p : patterns)
        matchers.push_back(compileHeckbert(p));
    const HeckbertMatcher direct = compileHeckbert("LE"), rest = compileHeckbert("L(D|S)+E");
    std::vector<cg::RunningStats> stats(matchers.size());
    cg::Rng rng(seeded(17), 29);
    Path path;
    for (int i = 0; i < 20000; ++i) {
        tracePath(s, {0, 0, 0}, dir(1.0 + 0.0001 * i, 0.3 * i), rng, {}, path);
        for (size_t m = 0; m < matchers.size(); ++m)
            stats[m].add(radianceOfClass(path, matchers[m]));
        const double whole = pathRadiance(path);
        ASSERT_NEAR(radianceOfClass(path, direct) + radianceOfClass(path, rest), whole,
                    1e-12 * whole)
            << "LE and L(D|S)+E split every path's light into two: is every vertex's light "
               "counted once, in the class of its own string? (§29.8)";
    }
    for (size_t m = 0; m < matchers.size(); ++m) {
        double remainder = 0;
        const double want = classRadiance(patterns[m], 0.4, 0.2, remainder);
        const double z = (stats[m].mean() - want) / (stats[m].standardError() + 1e-300);
        EXPECT_LT(std::abs(stats[m].mean() - want), kZBound * stats[m].standardError() + remainder)
            << "the class " << patterns[m] << ": " << describe(stats[m], want) << " (z " << z
            << "). A class's light is the sum of throughput * emitted over the vertices whose "
               "strings match; a string reads L, the events from the light back to the eye, "
               "then E, with D and S not confused (§29.8)";
    }
}

// ---------------------------------------------------------------- Images

namespace {
cg::testing::StatisticalCheck pictureCheck() {
    cg::testing::StatisticalCheck check;
    check.spp = 32;
    check.referenceSpp = 4096;
    check.seed = seeded(3);
    check.tileSize = 8;
    return check;
}
} // namespace

TEST(Images, Task4_SeriesBounceByBounce) {
    cg::testing::expectConvergesTo(
        "series",
        [](int spp, uint64_t seed) { return seriesPicture(seriesScene(), 24, spp, seed); },
        pictureCheck(),
        "Left to right: at most 0, 1, 2 and 4 bounces, then all of them (roulette). The first "
        "panel is the cap alone; each later one is brighter by the same amount everywhere. A "
        "panel too dark or too bright: check the bounce count and the weights (§29.7).");
}

TEST(Images, Task5_PathClasses) {
    cg::testing::expectConvergesTo(
        "classes",
        [](int spp, uint64_t seed) {
            return classesPicture(classesScene(), kClassPatterns, 24, spp, seed);
        },
        pictureCheck(),
        "Left to right: all the light, L(D|S)*E; LS*E, the cap and its mirror images; LD+E; "
        "paths that met the mirror. A panel black or equal to another: check the strings' "
        "order and letters, and the matcher (§29.8).");
}

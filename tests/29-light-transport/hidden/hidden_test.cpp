// Hidden variants of lab 29-light-transport (instructor only: left out of the student release).
// Other radii, caps, albedos, seeds and patterns than the visible tests use, so a submission
// that special-cases the visible cases loses these points. Everything they need is here or in
// ../support.h (the grader runs them without this folder's other files).
#include "../support.h"
#include <cmath>
#include <regex>

using namespace lt;
using namespace lttest;

namespace {
const char* kHint = "a hidden variant: check the task against other inputs than the visible tests";
}

// Two points of a sphere of radius 7, and two facing points 3 m apart with tilted normals.
TEST(Hidden, Task1_OtherKernels) {
    const glm::dvec3 x = 7.0 * dir(0.4, 0.1), y = 7.0 * dir(2.2, 3.0);
    EXPECT_NEAR(transportKernel(x, -x / 7.0, y, -y / 7.0, 0.3) * 4 * kPi * 49, 0.3, 1e-12) << kHint;
    // x at the origin facing +z; y = (0, 0, 3) facing (0, 0.6, -0.8): cos_x = 1, cos_y = 0.8.
    EXPECT_NEAR(transportKernel({0, 0, 0}, {0, 0, 1}, {0, 0, 3}, {0, 0.6, -0.8}, 0.9),
                0.9 / kPi * 0.8 / 9, 1e-15)
        << kHint;
}

// A cap above z = -0.5 R on a sphere of 4 m, Le = 2.5, rho = 0.85.
TEST(Hidden, Task2_OtherScene) {
    const SphereScene s = scene(-0.5, 0.85, 0, 4.0, 2.5);
    for (const glm::dvec3& d : {dir(0.1, 0), dir(2.5, 1), dir(3.0, 2)}) {
        const glm::dvec3 y = 4.0 * d;
        EXPECT_NEAR(exactRadiance(s, y), wantRadiance(s, y), 1e-12 * wantRadiance(s, y)) << kHint;
        for (int K : {0, 3, 40})
            EXPECT_NEAR(exactPartialSum(s, y, K), wantPartialSum(s, y, K), 1e-12 * wantRadiance(s, y))
                << kHint;
    }
}

// Seven zones, a cap edge inside zone 5, rho_d = 0.45, R = 0.3: the series against the zone
// means of the closed form.
TEST(Hidden, Task3_OtherZones) {
    const SphereScene s = scene(0.62, 0.45, 0, 0.3);
    const int n = 7, K = 12;
    const std::vector<double> Le = zoneEmission(s, n);
    ASSERT_EQ(Le.size(), size_t(n));
    // zone 5 is [3/7, 5/7]: the cap above 0.62 covers (5/7 - 0.62) / (2/7) of it.
    EXPECT_NEAR(Le[5], (5.0 / 7 - 0.62) / (2.0 / 7), 1e-13) << kHint;
    const std::vector<std::vector<double>> sums = neumannSeries(transportMatrix(s, n), Le, K);
    ASSERT_EQ(sums.size(), size_t(K + 1)) << kHint;
    double series = 0, power = 1;
    for (int k = 0; k <= K; ++k) {
        if (k > 0) series += (power *= 0.45);
        for (int i = 0; i < n; ++i)
            EXPECT_NEAR(sums[size_t(k)][size_t(i)], Le[size_t(i)] + meanEmission(s) * series, 1e-12)
                << kHint;
    }
}

// Another furnace and a Lambertian cap scene, another seed and eye directions.
TEST(Hidden, Task4_OtherScenesAndSeeds) {
    expectUnbiased(estimateAt(scene(-1, 0.25, 0.6, 2.0, 0.5), {-0.7, 0.1, 0.2}, {}, 20000, 901),
                   0.5 / 0.15, kHint);
    const SphereScene s = scene(0.1, 0.8, 0, 0.5);
    const glm::dvec3 d(0.5, -0.5, 0.4);
    const glm::dvec3 y = wallHit(s, {0, 0, 0}, glm::normalize(d));
    expectUnbiased(estimateAt(s, d, {}, 20000, 902), wantRadiance(s, y), kHint);
    TraceOptions o;
    o.maxBounces = 3;
    o.roulette = false;
    expectUnbiased(estimateAt(s, -d, o, 20000, 903),
                   wantPartialSum(s, wallHit(s, {0, 0, 0}, glm::normalize(-d)), 3), kHint);
}

// The scattering test at other albedos, radius, cells and seed.
TEST(Hidden, Task4_ScatterAtOtherAlbedos) {
    expectScatterFits(scene(0.5, 0.3, 0.6, 2.5), 30000, 6, 10, 4242, kHint);
}

// Other patterns against std::regex, and another furnace's classes.
TEST(Hidden, Task5_OtherPatterns) {
    const char* patterns[] = {"L(DD|S)*E", "LS?D+S?E", "(LS|LD)E?", "L(D+S+)*E", "LSS*D*E"};
    std::vector<std::string> strings = {""}, last = {""};
    for (int n = 1; n <= 6; ++n) {
        std::vector<std::string> next;
        for (const std::string& s : last)
            for (const char c : {'L', 'D', 'S', 'E'})
                next.push_back(s + c);
        strings.insert(strings.end(), next.begin(), next.end());
        last.swap(next);
    }
    for (const char* p : patterns) {
        const std::regex reference(p, std::regex::ECMAScript);
        const HeckbertMatcher m = compileHeckbert(p);
        int wrong = 0;
        for (const std::string& s : strings)
            if (m(s) != std::regex_match(s, reference) && ++wrong <= 2)
                ADD_FAILURE() << "pattern '" << p << "', string '" << s << "'. " << kHint;
    }
    // The furnace with rho_d = 0.3, rho_s = 0.3: the light of LS+E is the sum of 0.3^m, m >= 1,
    // = 0.3 / 0.7.
    const SphereScene s = scene(-1, 0.3, 0.3);
    const HeckbertMatcher mirrorOnly = compileHeckbert("LS+E");
    cg::Rng rng(seeded(77), 9);
    cg::RunningStats st;
    Path path;
    for (int i = 0; i < 20000; ++i) {
        tracePath(s, {0.1, 0, 0}, dir(0.5 + 0.0001 * i, 0.7 * i), rng, {}, path);
        st.add(radianceOfClass(path, mirrorOnly));
    }
    expectUnbiased(st, 0.3 / 0.7, kHint);
}

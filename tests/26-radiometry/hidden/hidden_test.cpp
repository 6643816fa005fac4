// Hidden variants of lab 26-radiometry (instructor only: left out of the student release).
// Other lights, receivers, triangles and indices than the visible tests use, so a submission
// that special-cases the visible cases loses these points.
#include "../support.h"
#include <cmath>

using namespace rad;
using namespace radtest;

namespace {
const char* kHint = "a hidden variant: check the task against other inputs than the visible tests";
}

// r = 3, d = 4: cos theta = 4/5, Omega = 2 pi / 5. A triangle off to one side, against Girard.
TEST(Hidden, Task1_OtherDiskAndTriangle) {
    EXPECT_NEAR(diskSolidAngle(3, 4), 2 * M_PI / 5, 1e-14) << kHint;
    const glm::dvec3 a(2, -1, 1), b(3, 1, 0.5), c(1.5, 0.5, 3);
    EXPECT_NEAR(triangleSolidAngle(a, b, c), girardSolidAngle(a, b, c), 1e-11) << kHint;
}

// r = 2, h = 3, below the rim: x = 9, y = 3 sqrt(16 + 9) = 15, E = (pi L / 2)(1 - 9 / 15).
TEST(Hidden, Task2_OtherLight) {
    EXPECT_NEAR(diskIrradiance({2, 3, 0.5}, 2), 0.25 * M_PI * (1 - 0.6), 1e-14) << kHint;
    EXPECT_NEAR(diskIrradiance({2e-7, 3, 1}, 0) / (M_PI * 4e-14 / 9), 1.0, 1e-9) << kHint;
}

TEST(Hidden, Task3_OtherReceivers) {
    const DiskLight light{1.2, 0.8, 3.0};
    cg::Rng rng(9261, 5);
    for (double a : {0.3, 2.2}) {
        expectUnbiased(estimateIrradianceArea(light, {0, a, 0}, 20000, rng),
                       diskIrradiance(light, a), kHint, kHint);
        expectUnbiased(estimateIrradianceSolidAngle(light, {a * 0.6, -a * 0.8, 0}, 20000, rng),
                       diskIrradiance(light, a), kHint, kHint);
    }
}

// Diamond (2.42) and water (1.33), against the angle form; from diamond the critical angle is
// asin(1 / 2.42) = 24.4 degrees, so 30 degrees is total internal reflection.
TEST(Hidden, Task4_OtherIndices) {
    for (const auto& [etaI, etaT] : {std::pair{1.0, 2.42}, {1.33, 1.0}})
        for (double degrees : {12.0, 33.0, 47.0}) {
            const double t = degrees * M_PI / 180;
            if (etaI * std::sin(t) >= etaT) continue;
            const Reflectance want = snellAngleForm(t, etaI, etaT);
            EXPECT_NEAR(fresnelUnpolarized(std::cos(t), etaI, etaT), 0.5 * (want.s + want.p), 1e-12)
                << kHint;
        }
    EXPECT_EQ(fresnelUnpolarized(std::cos(30 * M_PI / 180), 2.42, 1), 1.0) << kHint;
    EXPECT_NEAR(schlick(1, 1.33, 1), std::pow(0.33 / 2.33, 2), 1e-15) << kHint;
}

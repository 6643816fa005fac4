// Lab 32 extremes: where a path tracer's numbers break (handouts/README.md, row 32).
#include "support.h"

#include <cmath>
#include <gtest/gtest.h>

using namespace lab32;
using namespace lab32::testing;

namespace {

// Guards against NaN weights: pA^2 overflows to inf above about 1e154 (and inf / inf is NaN)
// and underflows to 0 below about 1e-162 (0 / 0). A pdf per steradian grows as r^2 / cos(theta)
// and is that large at a grazing light sample; one NaN weight turns its pixel NaN.
TEST(Extremes, Task4_PdfsWhoseSquaresOverflowOrUnderflow) {
    const char* hint = "Task 32.4: pA^2 / (pA^2 + pB^2) is inf / inf or 0 / 0 at these pdfs; "
                       "divide through by pA^2 first (one ratio, pB / pA) (§31.18.4)";
    EXPECT_NEAR(powerHeuristic(1e200, 1e200), 0.5, 1e-12) << hint;
    EXPECT_NEAR(powerHeuristic(1e-200, 1e-200), 0.5, 1e-12) << hint;
    EXPECT_NEAR(powerHeuristic(2e180, 1e180), 0.8, 1e-12) << hint;
    EXPECT_NEAR(powerHeuristic(1e-300, 0.0), 1.0, 1e-12) << hint;
    for (double a : {1e-300, 1e-170, 1e-3, 1.0, 1e170, 1e300})
        for (double b : {1e-290, 1e-160, 0.5, 1e160, 1e290}) {
            const double wa = powerHeuristic(a, b), wb = powerHeuristic(b, a);
            EXPECT_TRUE(std::isfinite(wa) && wa >= 0.0 && wa <= 1.0)
                << "w(" << a << ", " << b << ") = " << wa << ". " << hint;
            EXPECT_NEAR(wa + wb, 1.0, 1e-12) << "w(" << a << ", " << b << ") + w(" << b << ", "
                                             << a << ") must be 1. " << hint;
        }
}

// Guards against self-intersection at scale: the Cornell box shrunk to 2 mm and grown to
// 200 km. Radiance does not depend on scale, so both must converge to the reference of the
// 2 m box; a fixed epsilon leaks light at 1e-3 or shadows every surface at 1e5. The offset is
// Task 32.5's, but these run the whole path tracer: they are Task 32.6's checks, the last task
// they need.
TEST(Extremes, Task6_SelfIntersectionTinyScene) {
    const cg::Scene scene = scaled(cornellBox(), 1e-3);
    cg::testing::expectConvergesTo(
        "cornell", [&](int spp, uint64_t seed) { return renderScene(scene, 32, spp, seed); },
        cornellCheck(3),
        "At 1e-3 scale: an offset that does not shrink with the scene puts ray origins "
        "through walls (§32.5.1).");
}

TEST(Extremes, Task6_SelfIntersectionHugeScene) {
    const cg::Scene scene = scaled(cornellBox(), 1e5);
    cg::testing::expectConvergesTo(
        "cornell", [&](int spp, uint64_t seed) { return renderScene(scene, 32, spp, seed); },
        cornellCheck(4),
        "At 1e5 scale: an offset that does not grow with the coordinates leaves rays on "
        "their own surface, which then shadows itself (§32.5.1).");
}

// Guards against a biased Russian roulette: with albedo 0.99 paths last hundreds of bounces
// and almost all of them end by roulette; L = 0.01 / (1 - 0.99) = 1 only if every surviving
// path is divided by its survival probability.
TEST(Extremes, Task6_FurnaceAlbedoNearOne) {
    const cg::Scene s = furnace(glm::vec3(0.99f), glm::vec3(0.01f));
    const ImageMean m = imageMean(renderScene(s, 8, 16, 5), 1);
    const double z = m.z(1.0);
    EXPECT_LT(std::abs(z), 5.0) << "Task 32.6, albedo 0.99: radiance " << m.mean << " +- "
                                << std::sqrt(m.variance) << ", exactly 1 (z = " << z
                                << "): Russian roulette must divide by the survival "
                                   "probability (§32.5.2)";
}

// Guards against fireflies from a tiny bright light: the lamp shrunk to 1/50 of its side with
// the same power (radiance times 2500). A bounce almost never finds it; light samples always
// do, so with next-event estimation the image stays as precise as with the big lamp. (The
// camera looks below the lamp: an eye ray that hits a tiny lamp directly is a firefly no light
// sample can prevent.)
TEST(Extremes, Task6_TinyBrightLightStaysPrecise) {
    cg::Scene big = cornellBox();
    big.camera.target = {0, 0.6, 0};
    big.camera.verticalFovDegrees = 30;
    cg::Scene tiny = big;
    const int lamp = [&] {
        for (size_t i = 0; i < tiny.materials.size(); ++i)
            if (tiny.materials[i].name == "lamp") return int(i);
        return -1;
    }();
    ASSERT_GE(lamp, 0);
    for (cg::Triangle& t : tiny.triangles)
        if (t.material == lamp)
            for (glm::dvec3& p : t.p)
                p = glm::dvec3(0, 1.99, 0) + (p - glm::dvec3(0, 1.99, 0)) * 0.02;
    tiny.materials[size_t(lamp)].emission *= 2500.0f;
    // The green channel (each channel is tested on its own; see support.h).
    const ImageMean withBig = imageMean(renderScene(big, 32, 16, 6), 1);
    const ImageMean m = imageMean(renderScene(tiny, 32, 16, 7), 1);
    const double relative = std::sqrt(m.variance) / m.mean;
    EXPECT_LT(relative, 0.02) << "Task 32.6: the image mean is " << m.mean
                              << " with a relative standard "
                                 "error of "
                              << relative
                              << ": next-event estimation (a light sample at every bounce, "
                                 "§32.5.2) keeps a tiny light from making fireflies";
    EXPECT_NEAR(m.mean / withBig.mean, 1.0, 0.1)
        << "Task 32.6: the tiny lamp has the big one's power, so it lights the box about as much: "
           "image means "
        << m.mean << " and " << withBig.mean << " (light samples, §32.5.2)";
}

} // namespace

// Hidden variants of lab 20-texturing (instructor only: left out of the student release). Other
// texture sizes, coordinates, footprints and cell faces than the visible tests use, so a
// submission that special-cases the visible cases loses these points.
#include "../support.h"

using namespace texturingtest;

namespace {
const char* kHint = "a hidden variant: check the task against other inputs than the visible tests";
}

TEST(Hidden, Task2_OtherTextureSize) {
    const cg::Grid g = randomTexture(7, 3, 9201);
    const OiioTexture t = makeOiioTexture(g, "hidden7");
    cg::Rng rng(9202, 20);
    for (Border b : cg::kBorders)
        for (int k = 0; k < 200; ++k) {
            const glm::vec2 uv(float(-5 + 11 * rng.uniformDouble()),
                               float(-5 + 11 * rng.uniformDouble()));
            ASSERT_NEAR(bilinear(g, uv, b), oiioLookup(t, OiioMode::Bilinear, uv, Derivatives{}, b),
                        1e-5)
                << cg::borderName(b) << ". " << kHint;
        }
}

TEST(Hidden, Task4_OtherTextureAndFootprints) {
    const cg::Grid g = randomTexture(40, 24, 9203);
    const OiioTexture t = makeOiioTexture(g, "hidden40");
    cg::Rng rng(9204, 20);
    for (int k = 0; k < 300; ++k) {
        const glm::vec2 uv(float(rng.uniformDouble()), float(rng.uniformDouble()));
        const float a = float(std::pow(10.0, -3 + 3 * rng.uniformDouble()));
        const Derivatives d{a, 0.3f * a, -0.1f * a, 2.5f * a}; // stretched: dvdy the largest
        ASSERT_NEAR(trilinear(t.levels, uv, d, Border::Wrap),
                    oiioLookup(t, OiioMode::Trilinear, uv, d, Border::Wrap), 1e-5)
            << kHint;
    }
}

TEST(Hidden, Task7_SmoothAcrossOtherFaces) {
    const double h = 1e-6;
    for (glm::dvec3 axis : {glm::dvec3(0, 1, 0), glm::dvec3(0, 0, 1)})
        for (glm::dvec3 p : {glm::dvec3(0.4, -2, 1.3), glm::dvec3(2.2, 5, -3)}) {
            const glm::dvec3 face = p * (glm::dvec3(1) - axis) + glm::floor(p) * axis;
            const double left = (perlinNoise(face) - perlinNoise(face - h * axis)) / h;
            const double right = (perlinNoise(face + h * axis) - perlinNoise(face)) / h;
            EXPECT_NEAR(left, right, 1e-3) << kHint;
        }
}

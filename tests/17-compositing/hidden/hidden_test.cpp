// Hidden variants of lab 17-compositing (instructor only: left out of the student release).
// Other layers, seeds, regions, sizes and scenes than the visible tests use, so a submission
// that special-cases the visible cases loses these points.
#include "../support.h"

using namespace comp;
using namespace comptest;

namespace {
const char* kHint = "a hidden variant: check the task against other inputs than the visible tests";
}

TEST(Hidden, Task1_OtherPixels) {
    const cg::Image layer = randomLayer(53, 7, 9171);
    const cg::Image straight = mapPixels(layer, unpremultiply);
    expectClose(straight, fromBuf(IBA::unpremult(toBuf(layer))), 4e-7, kHint);
    expectClose(mapPixels(straight, premultiply), fromBuf(IBA::premult(toBuf(straight))), 4e-7,
                kHint);
    expectPixel(unpremultiply({0.05f, 0.0f, 0.1f, 0.125f}), {0.4f, 0.0f, 0.8f, 0.125f}, 4e-7,
                kHint);
}

// [2.2, 2.8) across pixel 2 at n = 5: of the centres 2.1, 2.3, 2.5, 2.7, 2.9 three are inside,
// 0.6. A ring of radii 6 and 14 has area pi (196 - 36) = 502.65; 6 x 6 subsamples count it to
// within a pixel.
TEST(Hidden, Task2_OtherRegionsAndGrids) {
    EXPECT_NEAR(coverage(box({2.2, -5}, {2.8, 50}), 2, 4, 5), 0.6f, 1e-7) << kHint;
    const Region r = ring({20.3, 19.6}, 6, 14);
    double sum = 0;
    for (int y = 0; y < 40; ++y)
        for (int x = 0; x < 40; ++x)
            sum += coverage(r, x, y, 6);
    EXPECT_NEAR(sum, M_PI * (196 - 36), 1.5) << kHint;
}

TEST(Hidden, Task3_OtherLayers) {
    for (auto [w, h, seed] : {std::tuple{1, 1, 9173}, std::tuple{13, 3, 9174}}) {
        const cg::Image a = randomLayer(w, h, seed), b = randomLayer(w, h, seed + 100);
        expectClose(overImages(a, b), fromBuf(IBA::over(toBuf(a), toBuf(b))), 4e-7, kHint);
    }
}

TEST(Hidden, Task4_OperatorsOtherScene) {
    OperatorScene s;
    s.size = 64;
    s.centreA = {40.3, 24.8};
    s.radiusA = 19;
    s.minB = {8.5, 20.25};
    s.maxB = {46, 58.5};
    s.colourA = {0.1f, 0.7f, 0.2f};
    s.colourB = {0.8f, 0.05f, 0.6f};
    s.opacityA = 0.7f;
    s.opacityB = 0.6f;
    cg::testing::expectMatchesReferenceIn(CG_LAB_HIDDEN_REF_DIR, "operators_other",
                                          operatorsPicture(s), kHint, cg::testing::labThresholds());
}

TEST(Hidden, Task5_OtherImages) {
    const cg::Image a = randomStoredLayer(11, 23, 9175), b = randomStoredLayer(11, 23, 9176);
    expectClose(overInLinearLight(a, b), referenceStoredOver(a, b, true), 2e-6, kHint);
    expectClose(overOnEncodedValues(a, b), referenceStoredOver(a, b, false), 2e-6, kHint);
}

TEST(Hidden, Task6_PyramidOtherSize) {
    const cg::Image base = randomLayer(129, 3, 9177);
    expectPixel(pixelAt(mipPyramid(base).back(), 0, 0), referenceMean(base), 2e-6, kHint);
    cg::testing::expectMatchesReferenceIn(CG_LAB_HIDDEN_REF_DIR, "mip_other", mipPicture(45, 77),
                                          kHint, cg::testing::labThresholds());
}

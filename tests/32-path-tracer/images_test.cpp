// Lab 32 image tests: the Cornell box against a converged reference, by a z-test of the mean
// over the whole image and over 8 x 8 tiles (never pixel by pixel: the picture is noisy).
#include "support.h"

#include <gtest/gtest.h>

using namespace lab32;
using namespace lab32::testing;

namespace {

constexpr const char* kHint =
    "Too dark all over: rays that start on their own surface hit it (offsetOrigin, §32.5.1). "
    "Too bright: light counted twice (MIS weights, §31.18.4), or light samples weighted by their "
    "density per square metre, without the geometry term r^2 / cos (§32.5.2). Open z.png: red "
    "tiles are too bright, blue too dark.";

TEST(Images, Task6_CornellBox) {
    const cg::Scene scene = cornellBox();
    cg::testing::expectConvergesTo(
        "cornell", [&](int spp, uint64_t seed) { return renderScene(scene, 32, spp, seed); },
        cornellCheck(), kHint);
}

// Light samples alone (no MIS) converge to the same picture: a different estimator of the
// same integral.
TEST(Images, Task6_CornellBoxLightSamplesOnly) {
    const cg::Scene scene = cornellBox();
    cg::testing::expectConvergesTo(
        "cornell",
        [&](int spp, uint64_t seed) {
            return renderScene(scene, 32, spp, seed, {Sampler::Cosine, true, false});
        },
        cornellCheck(2), kHint);
}

} // namespace

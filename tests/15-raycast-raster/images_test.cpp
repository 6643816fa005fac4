// Lab 15 image tests: the default scene through your renderers, against the references the
// instructor's solution made (tests/15-raycast-raster/ref/), and against each other.
#include "support.h"

#include <cg/testing.h>
#include <gtest/gtest.h>

using namespace lab15;
using namespace lab15test;

namespace {

TEST(Images, Task3_RaycastWithoutShadowsMatchesReference) {
    const cg::Image image = renderRaycast(defaultScene(), small(false));
    cg::testing::expectMatchesReference(
        "raycast_noshadows", image,
        "tasks 15.1-15.3: an image upside down or mirrored is an eye-ray mistake (§15.4.1); "
        "dark or black surfaces facing a light point at shadePointLight's cosine, 1/pi or "
        "1/(4 pi r^2) (§15.4.5-15.4.6); a missing highlight at the glossy lobe (§15.4.7)");
}

TEST(Images, Task4_RaycastWithShadowsMatchesReference) {
    const cg::Image image = renderRaycast(defaultScene(), small(true));
    cg::testing::expectMatchesReference(
        "raycast", image,
        "task 15.4: speckled dark dots on lit surfaces are shadow acne, the shadow ray hitting "
        "its own surface: offset its origin (§15.4.8)");
}

TEST(Images, Task7_RasterMatchesReference) {
    const cg::Image image = renderRaster(defaultScene(), small(true));
    cg::testing::expectMatchesReference(
        "raster", image,
        "tasks 15.5-15.8: holes or seams along shared edges are the fill rule (Task 15.5); far "
        "surfaces drawn over near ones are the depth test; shading that slides across the floor "
        "is perspective-incorrect interpolation (§15.6.4)");
}

// §15.1's claim: both algorithms compute the same picture. They shade the same points, so
// only pixel centres within rounding of a silhouette edge may differ.
TEST(Images, Task8_RasterAgreesWithRaycast) {
    const cg::Scene scene = defaultScene();
    const cg::Image cast = renderRaycast(scene, small(true));
    const cg::Image raster = renderRaster(scene, small(true));
    cg::CompareThresholds agree;
    agree.failPerChannel = 2.0 / 255;
    agree.maxFailFraction = 0.001; // 19 of 19,200 pixels
    agree.hardCap = 1.0;           // a pixel on an edge may show the other surface
    const cg::CompareResult r = cg::compareImages(cast, raster, agree);
    EXPECT_TRUE(r.passed) << "the rasterizer and the ray caster disagree on " << r.failingPixels
                          << " of " << r.totalPixels
                          << " pixels: compare raster.png with raycast.png, where they differ "
                             "says which is wrong (weights that are not perspective-correct shade "
                             "the wrong points across a surface, §15.6.4; a mistake in the eye "
                             "rays moves the whole ray-cast picture, §15.4.1)";
}

} // namespace

// Lab 16 image tests: the desk scene through your whole pipeline, against the references the
// instructor's solution made (tests/16-opengl/ref/). Mesa's software GL draws them here; the
// thresholds (rubric.json) leave room for a real GPU's rounding at the silhouettes.
#include "support.h"

#include <cg/testing.h>
#include <gtest/gtest.h>

using namespace lab16;
using namespace lab16test;

namespace {

TEST(Images, Task2_LampMatchesReference) {
    const Frame f = renderDesk(LampPose{}, kWidth, kHeight);
    cg::testing::expectMatchesReference(
        "lamp", f.colour,
        "tasks 16.1-16.3: nothing but background is the camera's uniforms or the vertex "
        "shader's order of matrices (§16.3); flat, unlit parts are the Lambertian term or "
        "the normals (§16.3); a shade lit on the wrong side is the normal matrix");
}

TEST(Images, Task4_PosedLampMatchesReference) {
    const Frame f = renderDesk(LampPose{150, 35, -80, -70}, kWidth, kHeight);
    cg::testing::expectMatchesReference(
        "lamp_posed", f.colour,
        "task 16.4: parts that float apart or stretch are the matrix stack: multiply on the "
        "right, pop after each part's scale, rotate each joint in its parent's frame (§16.2)");
}

} // namespace

// Lab 16 hidden variants: the desk scene in a picture twice as wide as it is high, and the
// lamp in a pose no visible check uses (graded, not in the release).
#include "../support.h"

#include <cg/testing.h>
#include <gtest/gtest.h>

using namespace lab16;
using namespace lab16test;

namespace {

void expectHidden(const std::string& name, const cg::Image& image, const std::string& hint) {
    cg::testing::expectMatchesReferenceIn(CG_LAB_HIDDEN_REF_DIR, name, image, hint,
                                          cg::testing::labThresholds());
}

TEST(Hidden, Task3_WidePictureMatchesReference) {
    expectHidden("lamp_wide", renderDesk(LampPose{}, 144, 72).colour,
                 "a 2:1 picture: the projection must use the aspect ratio it is given (§16.2.5)");
}

TEST(Hidden, Task4_AnotherPoseMatchesReference) {
    expectHidden("lamp_other_pose", renderDesk(LampPose{-100, -20, 130, 40}, kWidth, kHeight).colour,
                 "another pose: each joint's rotation in its parent's frame, at its parent's end "
                 "(§16.2)");
}

} // namespace

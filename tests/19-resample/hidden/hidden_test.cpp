// Hidden variants of lab 19-resample (instructor only: left out of the student release). Other
// sizes, seeds, ratios and pictures than the visible tests use, so a submission that special-
// cases the visible cases loses these points.
#include "../support.h"

#include "pictures.h"

using namespace resampletest;

namespace {
const char* kHint = "a hidden variant: check the task against other inputs than the visible tests";
}

TEST(Hidden, Task5_OtherSizesAgainstOpenImageIO) {
    const cg::Grid in = randomGrid(53, 41, 9190);
    for (Filter f : {Filter::Tent, Filter::Mitchell, Filter::Lanczos3})
        for (auto [w, h] : {std::pair{17, 13}, std::pair{106, 41}, std::pair{123, 6}}) {
            const cg::Grid got = resize(in, w, h, cg::Kernel{f}, Border::Clamp);
            const Difference d = largestDifference(got, oiioResize(in, w, h, f));
            EXPECT_LE(d.largest, kOiioTolerance)
                << cg::Kernel{f}.name() << ", 53 x 41 -> " << w << " x " << h << ": "
                << oiioHint(d, got, 53, 41) << ". " << kHint;
        }
}

TEST(Hidden, Task5_OtherPicture) {
    const cg::Grid card = testCard(36);
    const cg::Grid g = resize(card, 61, 23, cg::Kernel{Filter::Mitchell}, Border::Mirror);
    cg::testing::expectMatchesReferenceIn(CG_LAB_HIDDEN_REF_DIR, "card_other", cg::toImage(g),
                                          kHint, cg::testing::labThresholds());
}

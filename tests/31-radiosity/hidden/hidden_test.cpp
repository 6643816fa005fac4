// Hidden variants of lab 31-radiosity (instructor only: left out of the student release).
// Other rectangles, another box and another seed than the visible tests use, so a submission
// that special-cases the visible cases loses these points. Everything they need is in this
// source and in ../support.h (the grader runs them without the hidden/ folder's files).
#include "../support.h"
#include <cmath>

using namespace lab31;
using namespace lab31::testing;

namespace {
const char* kHint = "a hidden variant: check the task against other inputs than the visible tests";
}

// Opposed 3 x 0.5 rectangles 0.8 apart (C-11); a wall 0.7 high on a floor 0.4 wide along an
// edge of 2.5 (C-14); a point off to one side of a small ceiling (Howell's corner sum).
TEST(Hidden, Task2_OtherRectangles) {
    EXPECT_NEAR(formFactor(floorPatch(0, 3, 0, 0.5), ceilingPatch(0, 3, 0, 0.5, 0.8), 12),
                howellParallelOpposed(3, 0.5, 0.8), 1e-3)
        << kHint;
    EXPECT_NEAR(formFactor(floorPatch(0, 0.4, 0, 2.5), wallPatch(0, 2.5, 0, 0.7), 16),
                howellPerpendicularCommonEdge(2.5, 0.4, 0.7), 3e-3)
        << kHint;
    const double c = 1.3, x0 = -0.6, y0 = 0.2;
    const auto corner = [&](double a, double b) { return howellPointParallelCorner(a, b, c); };
    const double want = corner(0.9 - x0, 1.4 - y0) - corner(0.1 - x0, 1.4 - y0) -
                        corner(0.9 - x0, 0.5 - y0) + corner(0.1 - x0, 0.5 - y0);
    EXPECT_NEAR(pointToPatchFormFactor({x0, y0, 0}, {0, 0, 1}, ceilingPatch(0.1, 0.9, 0.5, 1.4, c)),
                want, 1e-13)
        << kHint;
}

// The closed box at 5 x 5 patches a wall: rows sum to 1, reciprocity holds.
TEST(Hidden, Task3_OtherBox) {
    const Box box = cornellBox({5, true});
    const FormFactors f = formFactorMatrix(box.patches, 3);
    ASSERT_EQ(f.size, int(box.patches.size())) << kHint;
    for (double s : rowSums(f)) ASSERT_NEAR(s, 1.0, 1.5e-2) << kHint;
    for (int i = 0; i < f.size; i += 7)
        for (int j = i + 1; j < f.size; j += 5)
            ASSERT_NEAR(box.patches[i].area() * f(i, j), box.patches[j].area() * f(j, i), 1e-13)
                << kHint;
}

// A closed grey box reflecting 0.6, against the random walk at another seed.
TEST(Hidden, Task5_GreyBoxAgainstMonteCarlo) {
    const Box box = cornellBox({2, true, 0.6});
    const Solution s = solveGaussSeidel(box.patches, formFactorMatrix(box.patches, 4), {1e-9, 10000});
    ASSERT_EQ(s.radiosity.size(), box.patches.size()) << kHint;
    for (size_t i = 1; i < box.patches.size(); i += 3) {
        cg::Rng rng(seeded(7331), i);
        const PatchEstimate e = estimatePatch(box, int(i), 2000, rng);
        for (int c = 0; c < 3; ++c)
            EXPECT_LT(std::abs(s.radiosity[i][c] - e.channel[c].mean()),
                      5.0 * e.channel[c].standardError())
                << "patch " << i << ": " << kHint;
    }
}

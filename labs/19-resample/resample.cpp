// Lab 19-resample: your file. Book chapter 19, "Enlarging and Shrinking Images" (§19.2-19.6).
//
// Tasks, in order (handouts/19-resample.md has the details and the pictures):
//   19.1 sourcePosition   where an output pixel's centre falls among the input's samples
//   19.2 kernelScale      the kernel's width: 1 enlarging, the shrink factor shrinking
//   19.3 weightsFor       the normalized weights of one output sample
//   19.4 resample1D       a 1D signal resampled to a new length
//   19.5 resize           an image resized separably: rows, then columns
//
// Each CG_TODO throws "not implemented" until you replace it with your code.
#include "resample.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace resample {

// Task 19.1 (§19.2): both grids cover [0, size); a sample stands for its pixel's centre.
double sourcePosition(int i, int inSize, int outSize) {
    CG_TODO("Task 19.1: the centre (i + 1/2) of output pixel i, in input samples");
}

// Task 19.2 (§19.3, §19.5.1): never narrower than one input sample.
double kernelScale(int inSize, int outSize) {
    CG_TODO("Task 19.2: 1 when enlarging, the shrink factor when shrinking");
}

// Task 19.3 (§19.4-19.5): kernel((j - u) / s) for the j within radius s of u, then normalized.
Weights weightsFor(const cg::Kernel& kernel, int i, int inSize, int outSize) {
    CG_TODO("Task 19.3: kernel((j - u) / s) for |j - u| <= radius s, divided by their sum");
}

// Task 19.4 (§19.2-19.3): each output sample, its weights times the samples through the border.
Signal resample1D(const Signal& in, int outSize, const cg::Kernel& kernel, cg::Border border) {
    CG_TODO("Task 19.4: the weighted sum of the input samples, read through the border mode");
}

// Task 19.5 (§19.4, §19.6): rows to the new width, then columns to the new height.
cg::Grid resize(const cg::Grid& image, int width, int height, const cg::Kernel& kernel,
                cg::Border border) {
    CG_TODO("Task 19.5: every row resampled to the new width, then every column to the height");
}

} // namespace resample

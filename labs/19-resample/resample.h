// Lab 19-resample: enlarging and shrinking images by separable resampling (book chapter 19,
// §19.2-19.5).
//
// You write, in resample.cpp: where each output pixel's centre falls among the input's samples,
// how wide the kernel must be (the band limit of the smaller of the two grids), the normalized
// weights of one output sample, resampling a 1D signal, and resizing a 2D image by rows and then
// by columns. The given driver enlarges a test card, shrinks a zone plate and measures its
// aliasing, and resizes a picture of yours; the framework gives the sample grid, the border
// modes and their indexing (cg/signal.h, cg/border.h), the kernels and the aliasing measure.
//
// Conventions (every test depends on them; they are OpenImageIO's ImageBufAlgo::resize's too):
//   - a signal of n samples covers [0, n) of its own axis, sample j standing for the centre of
//     its pixel, j + 1/2, and both grids of a resize cover the same interval: input and output
//     pixel edges meet at 0 and at the far end;
//   - positions below are in input samples: sample j sits at j (its centre);
//   - a kernel at scale s is k(d / s), d in input samples; weights are divided by their own sum.
//
// This header is given: read it, don't edit it.
#pragma once
#include "cg/border.h"
#include "cg/error.h"
#include "cg/signal.h"
#include "cg/todo.h" // CG_TODO, in the starter
#include <vector>

namespace resample {

using Signal = std::vector<double>;

// Task 19.1 (§19.2): the centre of output sample i, of outSize, in input samples, where the two
// grids cover the same interval: (i + 1/2) inSize / outSize - 1/2. Throws cg::InputError unless
// inSize, outSize >= 1 and 0 <= i < outSize.
double sourcePosition(int i, int inSize, int outSize);

// Task 19.2 (§19.3, §19.5.1): the kernel's scale in input samples. Enlarging (or keeping the
// size), the input's samples are the coarser grid: scale 1. Shrinking, the output's are: the
// kernel is widened by the shrink factor, inSize / outSize, so that it band-limits the signal to
// the output's Nyquist frequency. Throws cg::InputError unless inSize, outSize >= 1.
double kernelScale(int inSize, int outSize);

// The weights of one output sample: weights[k] multiplies input sample first + k (which may lie
// outside 0 ... inSize - 1: the border mode says what stands there).
struct Weights {
    long first = 0;
    std::vector<double> weights;
};

// Task 19.3 (§19.4-19.5): the weights of output sample i: u = sourcePosition(i, ...) and s =
// kernelScale(...); every input index j with |j - u| <= radius s, from ceil(u - radius s) to
// floor(u + radius s), weighted by kernel((j - u) / s), then all divided by their sum so that a
// constant signal stays constant. Throws cg::InputError as Task 19.1 does.
Weights weightsFor(const cg::Kernel& kernel, int i, int inSize, int outSize);

// Task 19.4 (§19.2-19.3): the signal resampled to outSize samples: each output sample the sum
// of its weights (Task 19.3) times the input samples they stand for, read through the border
// mode (cg::sampleAt, cg/border.h). Throws cg::InputError for an empty signal or outSize < 1.
Signal resample1D(const Signal& in, int outSize, const cg::Kernel& kernel, cg::Border border);

// Task 19.5 (§19.4, §19.6): the image resized to width x height, separably: every row resampled
// to the new width (a grid of width x image.height), then every column of that to the new
// height, each axis with its own scale. Compute each output column's and each output row's
// weights once, not once per pixel. Throws cg::InputError for an empty image or a width or
// height < 1.
cg::Grid resize(const cg::Grid& image, int width, int height, const cg::Kernel& kernel,
                cg::Border border);

} // namespace resample

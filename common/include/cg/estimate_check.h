// The z-test of a Monte Carlo image against its converged reference, as a verdict: used by the
// tests (cg/testing.h) and, on the pictures a graded submission wrote, by the grader's own
// cg-compare --estimate, so the two decide in the same way.
#pragma once
#include "cg/image.h"
#include "cg/stats.h"
#include <string>

namespace cg {

struct EstimateCheckParams {
    int spp = 16;            // samples per pixel of the image under test
    int referenceSpp = 4096; // of the converged reference
    int tileSize = 8;        // pixels
    double zBound = 5.0;     // |z| must stay below this everywhere
};

struct EstimateVerdict {
    bool passed = false;
    ZTest test;
    std::string whole;     // "too bright over the whole image, red channel: the mean is ..."
    std::string worstTile; // the same for the worst tile, with the number of tiles
    std::string failure;   // why it failed, in one sentence (empty when it passed)
};

// The z-test of `output` against `reference` (the same size; throws cg::InputError if not).
// Each of the output's pixels counts with at least the reference's variance scaled to
// params.spp (an estimate from few samples often misses a pixel's rare bright paths and claims
// too small a variance) and at most kVarianceCap times that: a variance the image under test
// reports for itself cannot make any mean pass (the grader reads it from a submission's files).
EstimateVerdict checkEstimate(const ImageEstimate& output, const ImageEstimate& reference,
                              const EstimateCheckParams& params);
inline constexpr double kVarianceCap = 64.0;

// One pixel per tile, scaled up: red where `output` is brighter than `reference`, blue where
// darker, full colour at |z| = params.zBound.
Image zPicture(const ImageEstimate& output, const ImageEstimate& reference,
               const EstimateCheckParams& params);

} // namespace cg

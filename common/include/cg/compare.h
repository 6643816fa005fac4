// Image comparison as the grader does it (common/README.md, "Image tests"): dimensions first, then
// per-channel error on display-encoded values, a bound on the fraction of pixels that fail and a
// hard cap on the largest error. Built on OpenImageIO's ImageBufAlgo::compare.
#pragma once
#include "cg/image.h"
#include <string>

namespace cg {

struct CompareThresholds {
    double failPerChannel = 1.0 / 255; // a pixel fails when a channel differs by more than this
    double maxFailFraction = 0.0002;   // at most this fraction of pixels may fail (0.02%)
    double hardCap = 3.0 / 255;        // and no channel anywhere may differ by more than this
};

struct CompareResult {
    bool passed = false;
    bool sizeMismatch = false;
    std::string sizes;        // "200x200 vs 100x100" when the sizes differ
    long failingPixels = 0;
    long totalPixels = 0;
    double failFraction = 0;  // failingPixels / totalPixels
    double maxError = 0;      // largest per-channel difference, encoded values in [0, 1]
    int maxX = 0, maxY = 0;   // where it is
    long nonFinite = 0;       // output pixels that are not numbers (NaN or infinite): a fail
    std::string summary(const CompareThresholds& t) const; // one line for a person
};

// Compares sRGB-encoded values of two linear images, clamped to [0, 1] as a PNG stores them: 1/255
// means one code value of a PNG, and a radiance above 1 is the same white as 1.
CompareResult compareImages(const Image& reference, const Image& output,
                            const CompareThresholds& thresholds = {});

// Writes |reference - output|, amplified so one code value shows, as a PNG.
void writeDiffImage(const Image& reference, const Image& output, const std::string& path);

} // namespace cg

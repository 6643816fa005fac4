// Statistics for Monte Carlo labs (common/README.md, "Tests and grading"): running means and variances,
// images that carry the variance of each pixel's estimate, and the z-test with which the tests
// compare a noisy image with a converged reference, never pixel for pixel.
#pragma once
#include "cg/image.h"

#include <cmath>
#include <string>
#include <vector>

namespace cg {

// Welford's running mean and variance, in double: stable for any number of samples.
class RunningStats {
public:
    void add(double x) {
        ++n_;
        const double d = x - mean_;
        mean_ += d / double(n_);
        m2_ += d * (x - mean_);
    }
    long count() const { return n_; }
    double mean() const { return mean_; }
    // The unbiased sample variance (n - 1 in the denominator); 0 for fewer than 2 samples.
    double variance() const { return n_ > 1 ? m2_ / double(n_ - 1) : 0.0; }
    // The variance of the mean of the samples: variance() / n.
    double varianceOfMean() const { return n_ > 0 ? variance() / double(n_) : 0.0; }
    double standardError() const { return std::sqrt(varianceOfMean()); }

private:
    long n_ = 0;
    double mean_ = 0.0, m2_ = 0.0;
};

// A Monte Carlo image: each pixel's estimate (the mean of its samples) and the variance of
// that estimate, per channel, both linear RGB of the same size.
struct ImageEstimate {
    Image mean;
    Image variance; // of the mean: the samples' variance divided by their number
};

// Files: <path>.exr holds the mean, <path>.var.exr the variance (OpenEXR, linear floats).
void saveEstimate(const ImageEstimate& estimate, const std::string& path);
ImageEstimate loadEstimate(const std::string& path); // throws cg::InputError

// The z-test of one region: z = (mean_a - mean_b) / sqrt(var_a + var_b), over the pixels of a
// region and one channel, where each var is the variance of that region's average (the sum of
// its pixels' variances over the square of their number: pixels are independent estimates).
struct ZScore {
    double z = 0.0; // 0 when both means agree exactly; +-inf if they differ with no variance
    double difference = 0.0; // mean_a - mean_b, averaged over the region
    double sigma = 0.0;      // the standard deviation of that difference
    std::string region;      // "the whole image, green" or "tile at (32, 16), red"
};

struct ZTest {
    ZScore whole;     // the largest |z| of the three channels over the whole image
    ZScore worstTile; // the largest |z| over all tiles and channels
    int tiles = 0;
    // Both within the bound.
    bool passes(double bound) const {
        return std::abs(whole.z) < bound && std::abs(worstTile.z) < bound;
    }
};

// The z-score of one channel `c` over the pixels [x0, x1) x [y0, y1): sums in double of the mean
// difference and of the variances (`floor` as for zTest below). zTest and the grader's z.png
// both take their numbers from here.
ZScore regionZ(const ImageEstimate& a, const ImageEstimate& b, int x0, int y0, int x1, int y1,
               int c, double floor);

// Compares two estimates of the same image over the whole image and over square tiles of
// `tileSize` pixels (the edge tiles may be smaller). Sizes must match (throws cg::InputError).
// With varianceFloor = k > 0, each pixel of `a` counts with at least k times the variance of
// `b`'s pixel: for a noisy `a` against a converged `b` of k times as many samples, b's variance
// predicts a's (from k times more samples), where a's own estimate from few samples misses the
// rare bright paths of a heavy-tailed pixel and comes out too small.
ZTest zTest(const ImageEstimate& a, const ImageEstimate& b, int tileSize,
            double varianceFloor = 0.0);

// The z of a scalar estimate against an exact value: (mean - exact) / standardError; the
// standard error is that of the mean, from the samples themselves.
inline double zScore(const RunningStats& s, double exact) {
    const double se = s.standardError();
    if (se == 0.0) return s.mean() == exact ? 0.0 : (s.mean() > exact ? INFINITY : -INFINITY);
    return (s.mean() - exact) / se;
}

} // namespace cg

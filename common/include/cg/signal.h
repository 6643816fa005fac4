// Sampled signals for the image-processing labs (18 sampling, 19 resampling, 20 texturing): a
// 2D grid of samples, the border modes that say what lies beyond its edges, the table of
// continuous filter kernels with their support and integral, a zone plate (a test scene whose
// local frequency grows with the distance from its centre), and a measure of the aliasing in a
// sampled zone plate. No algorithm a lab teaches is here: convolution, the DFT, sampling and
// reconstruction are the labs' own. (Border-mode indexing is in cg/border.h, library cg_border.)
#pragma once
#include "cg/image.h"
#include <array>
#include <string>
#include <vector>

namespace cg {

// What a signal is taken to be outside its n samples 0 ... n - 1 (§18.3): 0 (Zero); the nearest
// edge sample (Clamp); the signal repeated with period n (Wrap); the signal reflected at its
// ends with the edge sample repeated, ... 1 0 | 0 1 ... n-1 | n-1 n-2 ..., period 2n (Mirror).
enum class Border { Zero, Clamp, Wrap, Mirror };
constexpr std::array<Border, 4> kBorders = {Border::Zero, Border::Clamp, Border::Wrap,
                                            Border::Mirror};
const char* borderName(Border border); // "zero", "clamp", "wrap", "mirror"
// The border of that name; throws cg::InputError naming the choices otherwise.
Border parseBorder(const std::string& name);

// A 2D signal: width x height samples of one channel, row-major, row 0 at the top; sample
// (x, y) stands for the point (x + 1/2, y + 1/2) of the plane, the centre of its pixel.
struct Grid {
    int width = 0, height = 0;  // samples
    std::vector<double> values; // width * height of them
    Grid() = default;
    Grid(int width, int height, double fill = 0.0); // throws cg::InputError for a negative size
    double& at(int x, int y) { return values[size_t(y) * size_t(width) + size_t(x)]; }
    double at(int x, int y) const { return values[size_t(y) * size_t(width) + size_t(x)]; }
};

// A grid as a grey picture: lo black, hi white, linear, clamped to [lo, hi].
Image toImage(const Grid& grid, double lo = 0.0, double hi = 1.0);

// Grids side by side, `gap` samples of `fill` apart, a shorter one centred vertically: one
// picture of several signals (the labs' strips of variants).
Grid sideBySide(const std::vector<Grid>& panels, int gap = 2, double fill = 1.0);

// The continuous filter kernels of chapters 18 and 19, each at its natural size (scale 1, one
// sample spacing), symmetric, zero outside [-radius, radius]:
//   box       1 for |x| < 1/2, 1/2 at |x| = 1/2 (the mean of the two sides), radius 1/2;
//   tent      1 - |x|, radius 1;
//   gaussian  exp(-x^2 / (2 s^2)) / (s sqrt(2 pi)), s = 1/2, cut at 3 s: radius 3/2;
//   mitchell  Mitchell and Netravali's cubic with B = C = 1/3, radius 2;
//   lanczos3  sinc(x) sinc(x / 3), sinc(x) = sin(pi x) / (pi x), radius 3.
// At scale s the kernel is k(x / s) / s, with radius s radius().
enum class Filter { Box, Tent, Gaussian, Mitchell, Lanczos3 };
constexpr std::array<Filter, 5> kFilters = {Filter::Box, Filter::Tent, Filter::Gaussian,
                                            Filter::Mitchell, Filter::Lanczos3};

struct Kernel {
    Filter filter = Filter::Box;
    const char* name() const; // "box", "tent", "gaussian", "mitchell", "lanczos3"
    double radius() const;    // the support is [-radius, radius]
    double operator()(double x) const;
    // The integral over the support: 1 for box, tent and mitchell; erf(3 / sqrt 2) = 0.99730
    // for the cut gaussian; 0.99706 for lanczos3 (a windowed sinc's integral is not 1).
    // A kernel sampled into weights is normalized by the weights' own sum, never by this.
    double integral() const;
};
// The kernel of that name; throws cg::InputError naming the choices otherwise.
Kernel kernelNamed(const std::string& name);

// A zone plate (§18.20): f(x, y) = 1/2 + 1/2 cos(pi F r^2 / R), r the distance of (x, y) from the
// centre (size/2, size/2) and R = size/2, in pixels. Its local frequency, d(phase)/dr / 2 pi =
// F r / R cycles per pixel, grows linearly from 0 at the centre to F at the middle of an edge
// (F sqrt 2 in the corners): position stands for frequency. Sampled once per pixel, everything
// beyond the Nyquist radius (local frequency 1/2 cycle per pixel) is above the Nyquist frequency.
struct ZonePlate {
    int size = 128;             // pixels, square
    double edgeFrequency = 1.0; // F: cycles per pixel at r = size / 2
    double operator()(double x, double y) const;
    double localFrequency(double r) const; // cycles per pixel at distance r (pixels)
    double nyquistRadius() const;          // where the local frequency is 1/2
};

// How much aliasing a sampled zone plate holds, and how much of the wanted signal it kept: the
// zone plate's position-for-frequency map turns "energy above Nyquist" into "energy beyond the
// Nyquist radius". There an ideal low-pass prefilter leaves flat grey (1/2), so whatever varies
// there is alias: high frequencies folded down to low ones. Each is a mean of (value - 1/2)^2
// over the pixels whose centres lie in a band of radii, divided by 1/8, the mean of
// (cos / 2)^2, so that point sampling scores about 1 for both and an ideal prefilter 0 for
// aliasing and 1 for the passband.
struct AliasingMeasure {
    double aliased = 0;  // pixels at r >= nyquistRadius(): above Nyquist (0 is ideal)
    double passband = 0; // pixels at r <= nyquistRadius() / 2: below half Nyquist (1 is ideal)
    long aliasedPixels = 0, passbandPixels = 0;
};
// Throws cg::InputError unless the grid is plate.size x plate.size.
AliasingMeasure measureAliasing(const Grid& sampled, const ZonePlate& plate);

} // namespace cg

// The framework's sampled signals (cg/signal.h): grids, border names, the kernel table, the zone
// plate and its aliasing measure.
#include "cg/signal.h"

#include "cg/error.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace cg {

namespace {
constexpr double kPi = std::numbers::pi;

double sinc(double x) {
    if (x == 0) return 1.0;
    return std::sin(kPi * x) / (kPi * x);
}

// Mitchell and Netravali's cubic, "Reconstruction filters in computer graphics" (SIGGRAPH 1988).
double mitchell(double x, double b, double c) {
    x = std::fabs(x);
    if (x < 1)
        return ((12 - 9 * b - 6 * c) * x * x * x + (-18 + 12 * b + 6 * c) * x * x + (6 - 2 * b)) /
               6;
    if (x < 2)
        return ((-b - 6 * c) * x * x * x + (6 * b + 30 * c) * x * x + (-12 * b - 48 * c) * x +
                (8 * b + 24 * c)) /
               6;
    return 0;
}

// Composite Simpson's rule with `panels` (even) panels.
template <typename F> double simpson(const F& f, double a, double b, int panels) {
    const double h = (b - a) / panels;
    double sum = f(a) + f(b);
    for (int i = 1; i < panels; ++i)
        sum += (i % 2 ? 4 : 2) * f(a + i * h);
    return sum * h / 3;
}
} // namespace

const char* borderName(Border border) {
    switch (border) {
    case Border::Zero:
        return "zero";
    case Border::Clamp:
        return "clamp";
    case Border::Wrap:
        return "wrap";
    case Border::Mirror:
        return "mirror";
    }
    return "?";
}

Border parseBorder(const std::string& name) {
    for (Border b : kBorders)
        if (name == borderName(b)) return b;
    throw InputError("unknown border mode '" + name + "' (zero, clamp, wrap or mirror)");
}

Grid::Grid(int w, int h, double fill) : width(w), height(h) {
    if (w < 0 || h < 0)
        throw InputError("a grid of " + std::to_string(w) + " x " + std::to_string(h) +
                         " samples: the sizes must not be negative");
    values.assign(size_t(w) * size_t(h), fill);
}

Grid sideBySide(const std::vector<Grid>& panels, int gap, double fill) {
    int width = -gap, height = 0;
    for (const Grid& p : panels) {
        width += p.width + gap;
        height = std::max(height, p.height);
    }
    Grid out(std::max(width, 0), height, fill);
    int left = 0;
    for (const Grid& p : panels) {
        const int top = (height - p.height) / 2;
        for (int y = 0; y < p.height; ++y)
            for (int x = 0; x < p.width; ++x) out.at(left + x, top + y) = p.at(x, y);
        left += p.width + gap;
    }
    return out;
}

Image toImage(const Grid& grid, double lo, double hi) {
    Image image(grid.width, grid.height, 3);
    for (int y = 0; y < grid.height; ++y)
        for (int x = 0; x < grid.width; ++x) {
            const double v = std::clamp((grid.at(x, y) - lo) / (hi - lo), 0.0, 1.0);
            image.setRgb(x, y, glm::vec3(float(v)));
        }
    return image;
}

const char* Kernel::name() const {
    switch (filter) {
    case Filter::Box:
        return "box";
    case Filter::Tent:
        return "tent";
    case Filter::Gaussian:
        return "gaussian";
    case Filter::Mitchell:
        return "mitchell";
    case Filter::Lanczos3:
        return "lanczos3";
    }
    return "?";
}

double Kernel::radius() const {
    switch (filter) {
    case Filter::Box:
        return 0.5;
    case Filter::Tent:
        return 1.0;
    case Filter::Gaussian:
        return 1.5;
    case Filter::Mitchell:
        return 2.0;
    case Filter::Lanczos3:
        return 3.0;
    }
    return 0;
}

double Kernel::operator()(double x) const {
    const double a = std::fabs(x);
    if (!(a <= radius())) return 0.0; // outside the support (and NaN)
    switch (filter) {
    case Filter::Box:
        return a < 0.5 ? 1.0 : 0.5;
    case Filter::Tent:
        return 1.0 - a;
    case Filter::Gaussian: {
        const double s = 0.5;
        return std::exp(-x * x / (2 * s * s)) / (s * std::sqrt(2 * kPi));
    }
    case Filter::Mitchell:
        return mitchell(a, 1.0 / 3, 1.0 / 3);
    case Filter::Lanczos3:
        return a < 3.0 ? sinc(x) * sinc(x / 3) : 0.0;
    }
    return 0;
}

double Kernel::integral() const {
    switch (filter) {
    case Filter::Box:
    case Filter::Tent:
    case Filter::Mitchell:
        return 1.0;
    case Filter::Gaussian:
        return std::erf(3.0 / std::sqrt(2.0));
    case Filter::Lanczos3: {
        // Smooth on [-3, 3] (its derivatives are bounded): Simpson's error with 6000 panels is
        // far below 1e-12.
        static const double value =
            simpson([](double x) { return sinc(x) * sinc(x / 3); }, -3.0, 3.0, 6000);
        return value;
    }
    }
    return 0;
}

Kernel kernelNamed(const std::string& name) {
    for (Filter f : kFilters)
        if (name == Kernel{f}.name()) return Kernel{f};
    throw InputError("unknown filter '" + name + "' (box, tent, gaussian, mitchell or lanczos3)");
}

double ZonePlate::operator()(double x, double y) const {
    const double half = size / 2.0, dx = x - half, dy = y - half;
    return 0.5 + 0.5 * std::cos(kPi * edgeFrequency * (dx * dx + dy * dy) / half);
}

double ZonePlate::localFrequency(double r) const {
    return edgeFrequency * r / (size / 2.0);
}

double ZonePlate::nyquistRadius() const {
    return 0.5 * (size / 2.0) / edgeFrequency;
}

AliasingMeasure measureAliasing(const Grid& sampled, const ZonePlate& plate) {
    if (sampled.width != plate.size || sampled.height != plate.size)
        throw InputError("measureAliasing: a " + std::to_string(sampled.width) + " x " +
                         std::to_string(sampled.height) + " grid for a zone plate of " +
                         std::to_string(plate.size) + " x " + std::to_string(plate.size));
    AliasingMeasure m;
    const double half = plate.size / 2.0, rn = plate.nyquistRadius();
    double above = 0, below = 0;
    for (int y = 0; y < plate.size; ++y)
        for (int x = 0; x < plate.size; ++x) {
            const double r = std::hypot(x + 0.5 - half, y + 0.5 - half);
            const double d = sampled.at(x, y) - 0.5;
            if (r >= rn) above += d * d, ++m.aliasedPixels;
            if (r <= rn / 2) below += d * d, ++m.passbandPixels;
        }
    // The mean of (cos(phase) / 2)^2 over many cycles is 1/8.
    if (m.aliasedPixels) m.aliased = above / double(m.aliasedPixels) * 8;
    if (m.passbandPixels) m.passband = below / double(m.passbandPixels) * 8;
    return m;
}

} // namespace cg

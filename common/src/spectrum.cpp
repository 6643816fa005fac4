// Sampled spectra and the CIE's tables (cg/spectrum.h).
#include "cg/spectrum.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace cg {

namespace cie_tables { // cie_tables.cpp
extern const double kObserverFirstNm, kObserverLastNm;
extern const std::size_t kObserverCount;
extern const double kXBar[471], kYBar[471];
extern const std::size_t kZBarNonzero;
extern const double kZBar[];
extern const double kD65FirstNm, kD65StepNm;
extern const std::size_t kD65Count;
extern const double kD65[107];
} // namespace cie_tables

WavelengthGrid wavelengthGrid(double firstNm, double lastNm, double stepNm) {
    if (!(stepNm > 0) || !(lastNm >= firstNm) || !std::isfinite(lastNm - firstNm))
        throw std::invalid_argument("wavelengthGrid: need a step > 0 and last >= first");
    const double steps = (lastNm - firstNm) / stepNm;
    const double whole = std::round(steps);
    if (std::fabs(steps - whole) > 1e-9 * std::max(1.0, whole))
        throw std::invalid_argument("wavelengthGrid: " + std::to_string(lastNm - firstNm) +
                                    " nm is not a whole number of " + std::to_string(stepNm) +
                                    " nm steps");
    return {firstNm, stepNm, std::size_t(whole) + 1};
}

Spectrum::Spectrum(WavelengthGrid g, std::vector<double> v) : grid(g), values(std::move(v)) {
    if (values.size() != grid.count)
        throw std::invalid_argument("Spectrum: " + std::to_string(values.size()) +
                                    " values for a grid of " + std::to_string(grid.count));
}

double Spectrum::at(double nm) const {
    if (grid.count == 0 || !(nm >= grid.firstNm) || !(nm <= grid.lastNm())) return 0;
    const double u = (nm - grid.firstNm) / grid.stepNm;
    const double whole = std::round(u);
    // On a sample (to rounding): the sample itself, so resampling onto a coarser grid of the
    // same samples reproduces them exactly.
    if (std::fabs(u - whole) <= 1e-9) return values[std::size_t(whole)];
    const std::size_t i = std::size_t(std::floor(u));
    if (i + 1 >= grid.count) return values.back();
    const double t = u - double(i);
    return (1 - t) * values[i] + t * values[i + 1];
}

Spectrum Spectrum::resampled(const WavelengthGrid& g) const {
    std::vector<double> v(g.count);
    for (std::size_t i = 0; i < g.count; ++i)
        v[i] = at(g.nm(i));
    return Spectrum(g, std::move(v));
}

Spectrum constantSpectrum(const WavelengthGrid& grid, double value) {
    return Spectrum(grid, std::vector<double>(grid.count, value));
}

namespace {
void requireSameGrid(const Spectrum& a, const Spectrum& b, const char* what) {
    if (!(a.grid == b.grid))
        throw std::invalid_argument(std::string(what) +
                                    ": the spectra are on different wavelength grids "
                                    "(resample one onto the other's grid first)");
}
} // namespace

Spectrum product(const Spectrum& a, const Spectrum& b) {
    requireSameGrid(a, b, "product");
    Spectrum p = a;
    for (std::size_t i = 0; i < p.values.size(); ++i)
        p.values[i] *= b.values[i];
    return p;
}

double integrate(const Spectrum& a, const Spectrum& b) {
    requireSameGrid(a, b, "integrate");
    double sum = 0;
    for (std::size_t i = 0; i < a.values.size(); ++i)
        sum += a.values[i] * b.values[i];
    return sum * a.grid.stepNm;
}

double integrate(const Spectrum& a) {
    double sum = 0;
    for (double v : a.values)
        sum += v;
    return sum * a.grid.stepNm;
}

const ColourMatchingFunctions& cie1931() {
    static const ColourMatchingFunctions table = [] {
        using namespace cie_tables;
        const WavelengthGrid g = wavelengthGrid(kObserverFirstNm, kObserverLastNm, 1);
        std::vector<double> z(kObserverCount, 0.0);
        for (std::size_t i = 0; i < kZBarNonzero; ++i)
            z[i] = kZBar[i];
        return ColourMatchingFunctions{
            Spectrum(g, std::vector<double>(kXBar, kXBar + kObserverCount)),
            Spectrum(g, std::vector<double>(kYBar, kYBar + kObserverCount)),
            Spectrum(g, std::move(z))};
    }();
    return table;
}

ColourMatchingFunctions cie1931(const WavelengthGrid& grid) {
    const ColourMatchingFunctions& t = cie1931();
    return {t.xBar.resampled(grid), t.yBar.resampled(grid), t.zBar.resampled(grid)};
}

const Spectrum& cieD65() {
    static const Spectrum d65 = [] {
        using namespace cie_tables;
        return Spectrum(wavelengthGrid(kD65FirstNm,
                                       kD65FirstNm + kD65StepNm * double(kD65Count - 1),
                                       kD65StepNm),
                        std::vector<double>(kD65, kD65 + kD65Count));
    }();
    return d65;
}

// CIE 15: S_A(λ) = 100 (560 / λ)^5 (exp(c2 / (2848 × 560 nm)) - 1) / (exp(c2 / (2848 λ)) - 1),
// c2 = 1.435e-2 m K = 1.435e7 nm K: Planck's law for 2848 K, relative to its value at 560 nm.
double cieIlluminantA(double nm) {
    if (!(nm > 0)) return 0;
    const double c2 = 1.435e7, T = 2848;
    return 100 * std::pow(560 / nm, 5) * std::expm1(c2 / (T * 560)) / std::expm1(c2 / (T * nm));
}

Spectrum cieA(const WavelengthGrid& grid) {
    std::vector<double> v(grid.count);
    for (std::size_t i = 0; i < grid.count; ++i)
        v[i] = cieIlluminantA(grid.nm(i));
    return Spectrum(grid, std::move(v));
}

} // namespace cg

// Spectra for the colour and light labs (28, and 01, 05, 26 after it): values on an even grid
// of wavelengths, their integral against a response, and the CIE's standard tables: the 1931
// colour-matching functions and the illuminants D65 and A (library cg_spectrum).
//
// The framework holds the data and the arithmetic of sampled spectra, nothing more: what a
// spectrum's colour is (XYZ, chromaticity, sRGB, L*a*b*) is lab 28's to write (§28.8.1).
#pragma once
#include <cstddef>
#include <vector>

namespace cg {

// An even grid of wavelengths: firstNm, firstNm + stepNm, ..., `count` of them.
struct WavelengthGrid {
    double firstNm = 360; // nm
    double stepNm = 1;    // nm, > 0
    std::size_t count = 0;

    double nm(std::size_t i) const { return firstNm + stepNm * double(i); }
    double lastNm() const { return count ? nm(count - 1) : firstNm; }
    bool operator==(const WavelengthGrid&) const = default;
};

// The grid firstNm, firstNm + stepNm, ..., lastNm. Throws std::invalid_argument unless
// stepNm > 0, lastNm >= firstNm and (lastNm - firstNm) / stepNm is a whole number (to 1e-9).
WavelengthGrid wavelengthGrid(double firstNm, double lastNm, double stepNm);

// A sampled spectrum: one value per wavelength of its grid (a spectral power distribution, a
// reflectance, a response). Between samples it is linear, outside its grid 0.
struct Spectrum {
    WavelengthGrid grid;
    std::vector<double> values; // values[i] at grid.nm(i)

    Spectrum() = default;
    // Throws std::invalid_argument when values.size() != grid.count.
    Spectrum(WavelengthGrid grid, std::vector<double> values);

    // The value at nm: the sample itself on the grid, linear between samples, 0 outside.
    double at(double nm) const;
    // This spectrum at each wavelength of `grid` (by at()).
    Spectrum resampled(const WavelengthGrid& grid) const;
};

// The spectrum with `value` at every wavelength of the grid (a perfect white reflector is 1).
Spectrum constantSpectrum(const WavelengthGrid& grid, double value);
// The spectrum a(λ) b(λ), sample by sample. Throws std::invalid_argument unless both are on
// the same grid.
Spectrum product(const Spectrum& a, const Spectrum& b);
// The integral of a(λ) b(λ) over the grid as the CIE computes it (CIE 15): the sum of a_i b_i
// times the interval stepNm. Throws std::invalid_argument unless both are on the same grid.
double integrate(const Spectrum& a, const Spectrum& b);
// The integral of a(λ) alone, the same way.
double integrate(const Spectrum& a);

// The CIE 1931 2-degree standard observer's colour-matching functions x̄, ȳ, z̄, each on the
// same grid.
struct ColourMatchingFunctions {
    Spectrum xBar, yBar, zBar;
};

// The CIE's own table: 1 nm from 360 to 830 nm (471 values each), as tabulated in CIE 018:2019
// and ISO/CIE 11664-1 (common/src/cie_tables.cpp names the source).
const ColourMatchingFunctions& cie1931();
// The table on another grid: at whole nanometres its own values (the CIE's 5 nm table is its
// 1 nm table at every fifth wavelength), linear between them, 0 outside 360-830 nm.
ColourMatchingFunctions cie1931(const WavelengthGrid& grid);

// CIE standard illuminant D65, relative spectral power, 100 at 560 nm: the CIE's table, 5 nm
// from 300 to 830 nm (ISO/CIE 11664-2). Finer grids by linear interpolation (resampled()).
const Spectrum& cieD65();
// CIE standard illuminant A at nm, by its definition (CIE 15): Planck's law for 2848 K with
// c2 = 1.435e-2 m K, scaled to 100 at 560 nm. 0 for nm <= 0.
double cieIlluminantA(double nm);
// Illuminant A on a grid.
Spectrum cieA(const WavelengthGrid& grid);

} // namespace cg

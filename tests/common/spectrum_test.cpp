// cg/spectrum.h: the arithmetic of sampled spectra, and the CIE's tables checked against the
// numbers the CIE publishes beside them (CIE 15:2004): the sums of the 5 nm observer, the
// chromaticities of the spectrum locus, and the white points of D65 and A. The colour
// arithmetic here (sums over the grid, x = X / (X + Y + Z)) is the test's own.
#include "cg/spectrum.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace {

struct XYZ {
    double X, Y, Z;
};

// k Σ S x̄ Δλ and so on, with Y = 100 for the illuminant itself (CIE 15's normalization).
XYZ whitePoint(const cg::Spectrum& illuminant, const cg::WavelengthGrid& grid) {
    const cg::ColourMatchingFunctions cmf = cg::cie1931(grid);
    const cg::Spectrum light = illuminant.resampled(grid);
    const double k = 100 / cg::integrate(light, cmf.yBar);
    return {k * cg::integrate(light, cmf.xBar), 100, k * cg::integrate(light, cmf.zBar)};
}

double chromaticityX(const XYZ& c) {
    return c.X / (c.X + c.Y + c.Z);
}
double chromaticityY(const XYZ& c) {
    return c.Y / (c.X + c.Y + c.Z);
}

// CIE 15's tables of colorimetry are computed at 5 nm from 380 to 780 nm.
const cg::WavelengthGrid k5nm = cg::wavelengthGrid(380, 780, 5);

} // namespace

TEST(Spectrum, GridsAreEvenAndWhole) {
    const cg::WavelengthGrid g = cg::wavelengthGrid(360, 830, 5);
    EXPECT_EQ(g.count, 95u);
    EXPECT_EQ(g.nm(0), 360);
    EXPECT_EQ(g.lastNm(), 830);
    EXPECT_THROW(cg::wavelengthGrid(360, 830, 7), std::invalid_argument) << "470 nm is not 7s";
    EXPECT_THROW(cg::wavelengthGrid(360, 830, 0), std::invalid_argument);
    EXPECT_THROW(cg::wavelengthGrid(830, 360, 5), std::invalid_argument);
    EXPECT_THROW(cg::Spectrum(g, {1, 2, 3}), std::invalid_argument) << "3 values, 95 wavelengths";
}

TEST(Spectrum, LinearBetweenSamplesZeroOutside) {
    const cg::Spectrum s(cg::wavelengthGrid(400, 420, 10), {1, 3, 2});
    EXPECT_EQ(s.at(400), 1);
    EXPECT_EQ(s.at(410), 3);
    EXPECT_DOUBLE_EQ(s.at(405), 2);
    EXPECT_DOUBLE_EQ(s.at(417.5), 2.25);
    EXPECT_EQ(s.at(420), 2);
    EXPECT_EQ(s.at(399.9), 0);
    EXPECT_EQ(s.at(420.1), 0);
    EXPECT_EQ(s.at(NAN), 0);
    const cg::Spectrum fine = s.resampled(cg::wavelengthGrid(400, 420, 2.5));
    ASSERT_EQ(fine.values.size(), 9u);
    EXPECT_DOUBLE_EQ(fine.values[1], 1.5);
}

TEST(Spectrum, IntegralIsTheSumTimesTheStep) {
    const cg::WavelengthGrid g = cg::wavelengthGrid(500, 520, 5);
    const cg::Spectrum a(g, {1, 2, 3, 4, 5}), b = cg::constantSpectrum(g, 2);
    EXPECT_DOUBLE_EQ(cg::integrate(a), 75);
    EXPECT_DOUBLE_EQ(cg::integrate(a, b), 150);
    EXPECT_DOUBLE_EQ(cg::product(a, b).values[4], 10);
    const cg::Spectrum other(cg::wavelengthGrid(500, 520, 10), {1, 2, 3});
    EXPECT_THROW(cg::integrate(a, other), std::invalid_argument) << "different grids";
    EXPECT_THROW(cg::product(a, other), std::invalid_argument);
}

// The 1 nm table: 471 values from 360 to 830 nm; spot values as the CIE prints them.
TEST(Spectrum, ObserverTableSpotValues) {
    const cg::ColourMatchingFunctions& t = cg::cie1931();
    EXPECT_EQ(t.xBar.grid, cg::wavelengthGrid(360, 830, 1));
    EXPECT_EQ(t.yBar.values.size(), 471u);
    EXPECT_EQ(t.zBar.values.size(), 471u);
    EXPECT_EQ(t.xBar.at(380), 0.001368);
    EXPECT_EQ(t.yBar.at(380), 0.000039);
    EXPECT_EQ(t.zBar.at(380), 0.006450001);
    EXPECT_EQ(t.yBar.at(555), 1.0) << "ȳ peaks at 1 at 555 nm";
    EXPECT_EQ(t.xBar.at(600), 1.0622);
    EXPECT_EQ(t.zBar.at(450), 1.7721100);
    EXPECT_EQ(t.zBar.at(645), 0.00001);
    for (double nm = 650; nm <= 830; ++nm)
        EXPECT_EQ(t.zBar.at(nm), 0.0) << nm << " nm: z̄ is 0 from 650 nm on";
    EXPECT_EQ(t.xBar.at(830), 0.000001251141);
    EXPECT_EQ(t.yBar.at(830), 0.0000004518100);
    // Off the 1 nm grid: linear between the table's values.
    EXPECT_DOUBLE_EQ(t.yBar.at(554.5), (0.9997482 + 1.0) / 2);
}

// CIE 15:2004 prints the sums of its 5 nm table from 380 to 780 nm: 21.371524, 21.371327 and
// 21.371540 (its values rounded to 6 decimals, hence the tolerance).
TEST(Spectrum, ObserverFiveNanometreSums) {
    const cg::ColourMatchingFunctions cmf = cg::cie1931(k5nm);
    EXPECT_NEAR(cg::integrate(cmf.xBar) / 5, 21.371524, 3e-6);
    EXPECT_NEAR(cg::integrate(cmf.yBar) / 5, 21.371327, 3e-6);
    EXPECT_NEAR(cg::integrate(cmf.zBar) / 5, 21.371540, 3e-6);
}

// The spectrum locus: chromaticities of monochromatic light as the CIE tabulates them (to the
// fifth decimal), at both ends of the visible range and in between.
TEST(Spectrum, SpectrumLocusChromaticities) {
    const cg::ColourMatchingFunctions& t = cg::cie1931();
    const struct {
        double nm, x, y;
    } locus[] = {{360, 0.17556, 0.00529}, {380, 0.17411, 0.00496}, {460, 0.14396, 0.02970},
                 {520, 0.07430, 0.83380}, {700, 0.73469, 0.26531}, {830, 0.73469, 0.26531}};
    for (const auto& p : locus) {
        const XYZ c{t.xBar.at(p.nm), t.yBar.at(p.nm), t.zBar.at(p.nm)};
        EXPECT_NEAR(chromaticityX(c), p.x, 6e-6) << p.nm << " nm";
        EXPECT_NEAR(chromaticityY(c), p.y, 6e-6) << p.nm << " nm";
    }
}

// D65: the table itself, then its white point: x = 0.31272, y = 0.32903 and
// X, Y, Z = 95.04, 100, 108.88 (CIE 15:2004, 2-degree observer).
TEST(Spectrum, D65WhitePoint) {
    const cg::Spectrum& d65 = cg::cieD65();
    EXPECT_EQ(d65.grid, cg::wavelengthGrid(300, 830, 5));
    EXPECT_EQ(d65.at(300), 0.0341);
    EXPECT_EQ(d65.at(560), 100.0);
    EXPECT_EQ(d65.at(830), 60.3125);
    const XYZ w = whitePoint(d65, k5nm);
    EXPECT_NEAR(chromaticityX(w), 0.31272, 6e-6);
    EXPECT_NEAR(chromaticityY(w), 0.32903, 6e-6);
    EXPECT_NEAR(w.X, 95.04, 0.006);
    EXPECT_NEAR(w.Z, 108.88, 0.006);
    // sRGB's white (IEC 61966-2-1) is D65 rounded to 4 decimals: 0.3127, 0.3290; at 1 nm too.
    const XYZ fine = whitePoint(d65, cg::wavelengthGrid(360, 830, 1));
    EXPECT_NEAR(chromaticityX(fine), 0.3127, 5e-5);
    EXPECT_NEAR(chromaticityY(fine), 0.3290, 5e-5);
}

// A: the formula at its anchor and ends, then its white point: x = 0.44757, y = 0.40745 and
// X, Y, Z = 109.85, 100, 35.58 (CIE 15:2004).
TEST(Spectrum, IlluminantAWhitePoint) {
    EXPECT_DOUBLE_EQ(cg::cieIlluminantA(560), 100);
    EXPECT_NEAR(cg::cieIlluminantA(300), 0.930483, 5e-7) << "CIE 15's table of A";
    EXPECT_NEAR(cg::cieIlluminantA(830), 261.602, 5e-4);
    EXPECT_EQ(cg::cieIlluminantA(0), 0);
    const XYZ w = whitePoint(cg::cieA(k5nm), k5nm);
    EXPECT_NEAR(chromaticityX(w), 0.44757, 1e-5);
    EXPECT_NEAR(chromaticityY(w), 0.40745, 1e-5);
    EXPECT_NEAR(w.X, 109.85, 0.006);
    EXPECT_NEAR(w.Z, 35.58, 0.006);
}

// Lab 28-color: unit and image tests. Test names carry the task ids of handouts/28-color.md
// (Task1_ is Task 28.1). Expected values come from LittleCMS 2 (support.h), from the numbers
// the standards publish (CIE 15:2004's white points, IEC 61966-2-1's matrix), from Python's
// colorsys (HSV and HLS, hue times 360), or are worked out in the comments; never from the
// solution.
#include "support.h"

using namespace color;
using namespace ctest;

namespace {

// 27 colours on a 3 x 3 x 3 grid of [0, 1], and some off it.
std::vector<RGB> someColours() {
    std::vector<RGB> c;
    for (double r : {0.0, 0.5, 1.0})
        for (double g : {0.0, 0.5, 1.0})
            for (double b : {0.0, 0.5, 1.0})
                c.emplace_back(r, g, b);
    for (const RGB& x :
         {RGB(0.2, 0.4, 0.6), RGB(0.9, 0.3, 0.5), RGB(0.01, 0.002, 0.03), RGB(0.75, 0.8, 0.1)})
        c.push_back(x);
    return c;
}

const char* kWhiteHint = "k = 1 / Σ S(λ) ȳ(λ) Δλ, the illuminant's own Y, so that the perfect "
                         "white reflector has Y = 1; the reflected light is S(λ) R(λ) (§28.8.1)";

} // namespace

// ---------------------------------------------------------------- Task 28.1: spectra to XYZ

// CIE 15:2004: D65's white is X, Y, Z = 95.04, 100, 108.88 at x = 0.31272, y = 0.32903, from
// the 5 nm tables over 380-780 nm (here with Y = 1).
TEST(Unit, Task1_D65WhitePoint) {
    const cg::ColourMatchingFunctions cmf = cg::cie1931(grid5nm());
    const XYZ w = objectXYZ(cg::constantSpectrum(grid5nm(), 1), cg::cieD65(), cmf);
    EXPECT_NEAR(w.y, 1.0, 1e-12) << kWhiteHint;
    EXPECT_NEAR(w.x, 0.9504, 6e-5) << kWhiteHint;
    EXPECT_NEAR(w.z, 1.0888, 6e-5) << kWhiteHint;
    const double sum = w.x + w.y + w.z;
    EXPECT_NEAR(w.x / sum, 0.31272, 6e-6) << "D65's published chromaticity x (CIE 15)";
    EXPECT_NEAR(w.y / sum, 0.32903, 6e-6) << "D65's published chromaticity y (CIE 15)";
}

// CIE 15:2004: illuminant A's white is 109.85, 100, 35.58 at x = 0.44757, y = 0.40745.
TEST(Unit, Task1_IlluminantAWhitePoint) {
    const cg::ColourMatchingFunctions cmf = cg::cie1931(grid5nm());
    const XYZ w = objectXYZ(cg::constantSpectrum(grid5nm(), 1), cg::cieA(grid5nm()), cmf);
    EXPECT_NEAR(w.y, 1.0, 1e-12) << kWhiteHint;
    EXPECT_NEAR(w.x, 1.0985, 6e-5) << kWhiteHint;
    EXPECT_NEAR(w.z, 0.3558, 6e-5) << kWhiteHint;
    const double sum = w.x + w.y + w.z;
    EXPECT_NEAR(w.x / sum, 0.44757, 1e-5);
    EXPECT_NEAR(w.y / sum, 0.40745, 1e-5);
}

// Light: X = Σ P x̄ Δλ on the observer's grid. Equal energy (P = 1) gives the integrals of the
// matching functions themselves; a spectrum on a coarser grid is read between its samples.
TEST(Unit, Task1_LightIsTheSumOverTheObserversGrid) {
    const cg::ColourMatchingFunctions& cmf = cg::cie1931();
    const XYZ e = lightXYZ(cg::constantSpectrum(grid1nm(), 1), cmf);
    EXPECT_TRUE(near(
        e, XYZ(cg::integrate(cmf.xBar), cg::integrate(cmf.yBar), cg::integrate(cmf.zBar)), 1e-9))
        << "equal energy: Σ x̄ Δλ, Σ ȳ Δλ, Σ z̄ Δλ (§28.8.1)";
    // A ramp on 10 nm from 400 to 700 nm: the observer's 1 nm grid reads it between samples.
    const cg::WavelengthGrid coarse = cg::wavelengthGrid(400, 700, 10);
    std::vector<double> v;
    for (std::size_t i = 0; i < coarse.count; ++i)
        v.push_back(double(i) / double(coarse.count - 1));
    const cg::Spectrum ramp(coarse, v);
    XYZ want(0.0);
    for (double nm = 400; nm <= 700; ++nm)
        want += ramp.at(nm) * XYZ(cmf.xBar.at(nm), cmf.yBar.at(nm), cmf.zBar.at(nm));
    EXPECT_TRUE(near(lightXYZ(ramp, cmf), want, 1e-9))
        << "resample the spectrum onto the observer's grid (Spectrum::resampled), then sum";
}

TEST(Unit, Task1_ReflectanceScalesTheWhite) {
    const cg::ColourMatchingFunctions cmf = cg::cie1931(grid5nm());
    const XYZ w = objectXYZ(cg::constantSpectrum(grid5nm(), 1), cg::cieD65(), cmf);
    const XYZ half = objectXYZ(cg::constantSpectrum(grid5nm(), 0.5), cg::cieD65(), cmf);
    EXPECT_TRUE(near(half, 0.5 * w, 1e-12)) << "a grey card of 0.5 is half the white";
    // The tomato under D65: its reflected light, summed by the test at 5 nm.
    const cg::Spectrum tomato = dataSpectrum("tomato.txt");
    const cg::Spectrum s = cg::cieD65().resampled(grid5nm());
    XYZ want(0.0);
    double white = 0;
    for (std::size_t i = 0; i < grid5nm().count; ++i) {
        const double nm = grid5nm().nm(i);
        want += s.values[i] * tomato.at(nm) *
                XYZ(cmf.xBar.values[i], cmf.yBar.values[i], cmf.zBar.values[i]);
        white += s.values[i] * cmf.yBar.values[i];
    }
    EXPECT_TRUE(near(objectXYZ(tomato, cg::cieD65(), cmf), want / white, 1e-12)) << kWhiteHint;
}

// ---------------------------------------------------------------- Task 28.2: chromaticity

TEST(Unit, Task2_MatchesLittleCms) {
    for (const XYZ& c : {XYZ(0.9505, 1, 1.089), XYZ(0.2, 0.5, 0.1), XYZ(0.01, 0.002, 0.3),
                         XYZ(3, 2, 1), XYZ(0.4124, 0.2126, 0.0193)}) {
        const cmsCIEXYZ in = toCms(c);
        cmsCIExyY want;
        cmsXYZ2xyY(&want, &in);
        const Chromaticity got = chromaticity(c);
        EXPECT_NEAR(got.x, want.x, 1e-14)
            << "XYZ " << str(c) << ": x = X / (X + Y + Z), not X / (X + Y) (§28.8.1)";
        EXPECT_NEAR(got.y, want.y, 1e-14)
            << "XYZ " << str(c) << ": y = Y / (X + Y + Z), not Y / (X + Y) (§28.8.1)";
        cmsCIEXYZ back;
        cmsxyY2XYZ(&back, &want);
        EXPECT_TRUE(near(fromChromaticity(got, c.y), fromCms(back), 1e-13))
            << "X = x Y / y, Z = (1 - x - y) Y / y (§28.8.1)";
    }
}

// ---------------------------------------------------------------- Task 28.3: RGB and XYZ

// IEC 61966-2-1 prints sRGB's matrix to four decimals.
TEST(Unit, Task3_SrgbMatrixIsTheStandards) {
    const double iec[3][3] = {
        {0.4124, 0.3576, 0.1805}, {0.2126, 0.7152, 0.0722}, {0.0193, 0.1192, 0.9505}};
    const glm::dmat3 m = rgbToXYZMatrix(kSrgbRed, kSrgbGreen, kSrgbBlue, kD65White);
    for (int row = 0; row < 3; ++row)
        for (int col = 0; col < 3; ++col)
            EXPECT_NEAR(m[col][row], iec[row][col], 6e-5)
                << "row " << row << ", column " << col
                << ": each primary's XYZ is a column (GLM's m[col][row]); the matrix transposed "
                   "puts them in rows (§28.13.1)";
    for (const RGB& c : {RGB(1, 0, 0), RGB(0, 1, 0), RGB(0, 0, 1)})
        EXPECT_TRUE(near(linearSrgbToXYZ(c), m * c, 1e-12))
            << "linearSrgbToXYZ is that matrix times the colour";
}

// LittleCMS builds the same matrix from the same primaries and white (and adapts it to D50,
// which the tests undo): every colour of a grid, both ways.
TEST(Unit, Task3_MatchesLittleCms) {
    double worst = 0;
    for (const RGB& c : someColours()) {
        const XYZ want = lcmsLinearSrgb().toXYZ(c);
        EXPECT_TRUE(near(linearSrgbToXYZ(c), want, 1e-6))
            << "linear sRGB " << str(c) << " to XYZ; the matrix transposed mixes the primaries "
            << "(§28.13.1)";
        EXPECT_TRUE(near(xyzToLinearSrgb(want), c, 1e-6))
            << "XYZ " << str(want) << " back to linear sRGB: the inverse of the matrix";
        worst = std::max(worst, largestDifference(linearSrgbToXYZ(c), want));
    }
    RecordProperty("largest_difference_from_littlecms", sci(worst));
}

TEST(Unit, Task3_WhiteIsWhite) {
    EXPECT_TRUE(near(linearSrgbToXYZ(RGB(1)), kD65WhiteXYZ, 1e-12))
        << "(1, 1, 1) must be the white: scale each primary's column (§28.11, §28.13.1)";
    EXPECT_TRUE(near(xyzToLinearSrgb(kD65WhiteXYZ), RGB(1), 1e-12));
    EXPECT_NEAR(linearSrgbToXYZ(RGB(0.5)).y, 0.5, 1e-12) << "grey 0.5 has Y = 0.5";
}

// Another RGB space (Adobe RGB 1998's primaries, D65), against LittleCMS.
TEST(Unit, Task3_OtherPrimaries) {
    const Chromaticity r{0.64, 0.33}, g{0.21, 0.71}, b{0.15, 0.06};
    const glm::dmat3 m = rgbToXYZMatrix(r, g, b, kD65White);
    const cmsCIExyY white{0.3127, 0.3290, 1.0};
    const cmsCIExyYTRIPLE prim{{r.x, r.y, 1.0}, {g.x, g.y, 1.0}, {b.x, b.y, 1.0}};
    cmsToneCurve* linear = cmsBuildGamma(nullptr, 1.0);
    cmsToneCurve* curves[3] = {linear, linear, linear};
    cmsHPROFILE rgb = cmsCreateRGBProfile(&white, &prim, curves), xyz = cmsCreateXYZProfile();
    cmsHTRANSFORM t = cmsCreateTransform(rgb, TYPE_RGB_DBL, xyz, TYPE_XYZ_DBL,
                                         INTENT_RELATIVE_COLORIMETRIC, cmsFLAGS_NOCACHE);
    const cmsCIEXYZ w = srgbWhite();
    for (const RGB& c : someColours()) {
        const double in[3] = {c.r, c.g, c.b};
        cmsCIEXYZ d50, d65;
        cmsDoTransform(t, in, &d50, 1);
        cmsAdaptToIlluminant(&d65, cmsD50_XYZ(), &w, &d50);
        EXPECT_TRUE(near(m * c, fromCms(d65), 1e-6)) << "Adobe RGB " << str(c);
    }
    cmsDeleteTransform(t);
    cmsCloseProfile(rgb);
    cmsCloseProfile(xyz);
    cmsFreeToneCurve(linear);
}

// ---------------------------------------------------------------- Task 28.4: sRGB encoding

TEST(Unit, Task4_KnownValues) {
    EXPECT_NEAR(srgbEncode(0.5), 0.735356983052, 1e-11)
        << "1.055 u^(1/2.4) - 0.055 above 0.0031308 (§28.12); a pure 2.2 power gives 0.7297";
    EXPECT_NEAR(srgbDecode(0.5), 0.214041140482, 1e-11)
        << "((e + 0.055) / 1.055)^2.4 above 0.04045 (§28.12); a pure 2.2 power gives 0.2176";
    EXPECT_NEAR(srgbEncode(0.18), 0.461356129500, 1e-11) << "18% grey";
    EXPECT_NEAR(srgbEncode(0.002), 0.02584, 1e-12) << "12.92 u on the linear segment";
    EXPECT_NEAR(srgbDecode(0.02584), 0.002, 1e-12) << "e / 12.92 on the linear segment";
}

// LittleCMS's own sRGB curve (cmsCreate_sRGBProfile's), evaluated in float: 1001 values.
TEST(Unit, Task4_MatchesLittleCms) {
    double worst = 0;
    for (int k = 0; k <= 1000; ++k) {
        const double u = k / 1000.0;
        const double e = lcmsSrgbCurve().encode(u), d = lcmsSrgbCurve().decode(u);
        EXPECT_NEAR(srgbEncode(u), e, 2e-6)
            << "u = " << u << ": the sRGB curve is a straight segment near black and a 2.4 "
            << "power with an offset above, not a pure 2.2 power (§28.12)";
        EXPECT_NEAR(srgbDecode(u), d, 2e-6) << "e = " << u << ": decoding (§28.12)";
        worst = std::max({worst, std::fabs(srgbEncode(u) - e), std::fabs(srgbDecode(u) - d)});
    }
    RecordProperty("largest_difference_from_littlecms", sci(worst));
}

// ---------------------------------------------------------------- Task 28.5: the gamut

TEST(Unit, Task5_InGamut) {
    EXPECT_TRUE(inSrgbGamut(RGB(0.5)));
    EXPECT_TRUE(inSrgbGamut(RGB(0, 0, 1)));
    EXPECT_TRUE(inSrgbGamut(RGB(1 + 1e-13, 0, -1e-13))) << "to 1e-12: rounding is not out";
    EXPECT_FALSE(inSrgbGamut(RGB(1.01, 0.5, 0.5))) << "a channel above 1";
    EXPECT_FALSE(inSrgbGamut(RGB(0.5, -0.01, 0.5))) << "a channel below 0";
    EXPECT_FALSE(inSrgbGamut(RGB(NAN, 0.5, 0.5))) << "NaN is not a colour";
}

TEST(Unit, Task5_ClipClampsEachChannel) {
    EXPECT_EQ(clipToGamut(RGB(1.2, 0.5, -0.1)), RGB(1, 0.5, 0));
    EXPECT_EQ(clipToGamut(RGB(0.3, 0.6, 0.9)), RGB(0.3, 0.6, 0.9));
}

// Desaturating keeps the luminance (Y = 0.2126 r + 0.7152 g + 0.0722 b, sRGB's middle row),
// stays on the line from the grey to the colour, and moves no further than it must: one
// channel lands on 0 or 1.
TEST(Unit, Task5_DesaturateKeepsLuminance) {
    const glm::dvec3 yRow =
        glm::dvec3(lcmsLinearSrgb().toXYZ(RGB(1, 0, 0)).y, lcmsLinearSrgb().toXYZ(RGB(0, 1, 0)).y,
                   lcmsLinearSrgb().toXYZ(RGB(0, 0, 1)).y);
    for (const RGB& c : {RGB(1.2, 0.5, -0.1), RGB(-0.2, 0.6, 0.3), RGB(0.1, 1.3, 0.2),
                         RGB(1.5, -0.3, 0.9), RGB(-0.05, -0.01, 0.8)}) {
        const RGB got = desaturateToGamut(c);
        const double Y = glm::dot(yRow, c);
        EXPECT_TRUE(inSrgbGamut(got)) << str(c) << " gave " << str(got);
        EXPECT_NEAR(glm::dot(yRow, got), Y, 1e-6)
            << str(c) << ": move toward the grey of the same luminance, (Y, Y, Y), so Y stays "
            << "(§28.8.2); clamping channels changes it";
        // On the line: got - grey is a multiple t of c - grey, with t in [0, 1].
        const RGB d = c - RGB(Y), e = got - RGB(Y);
        const double t = glm::dot(e, d) / glm::dot(d, d);
        EXPECT_TRUE(near(e, t * d, 1e-6)) << str(c) << ": straight toward the grey";
        EXPECT_GE(t, 0.0);
        EXPECT_LE(t, 1.0);
        const double edge = std::min({got.r, got.g, got.b, 1 - got.r, 1 - got.g, 1 - got.b});
        EXPECT_NEAR(edge, 0.0, 1e-9) << str(c) << ": just far enough, onto the gamut's surface";
    }
    EXPECT_EQ(desaturateToGamut(RGB(0.3, 0.6, 0.9)), RGB(0.3, 0.6, 0.9)) << "in gamut: unchanged";
}

// ---------------------------------------------------------------- Task 28.6: L*a*b*

TEST(Unit, Task6_MatchesLittleCms) {
    const XYZ d50 = fromCms(*cmsD50_XYZ());
    double worst = 0;
    for (const XYZ& white : {kD65WhiteXYZ, d50})
        for (const XYZ& c : {XYZ(0.9505, 1, 1.089), XYZ(0.2, 0.5, 0.1), XYZ(0.41, 0.21, 0.02),
                             XYZ(0.05, 0.04, 0.2), XYZ(0.001, 0.002, 0.003), XYZ(0.5, 0.2, 0.9)}) {
            EXPECT_TRUE(near(xyzToLab(c, white), lcmsLab(c, white), 1e-9))
                << "XYZ " << str(c) << " relative to the white " << str(white)
                << ": each of X, Y, Z divided by the white's own (§28.9)";
            const Lab lab = lcmsLab(c, white);
            EXPECT_TRUE(near(labToXYZ(lab, white), lcmsXYZ(lab, white), 1e-12))
                << "L*a*b* " << str(lab) << " back to XYZ";
            const Lab got = xyzToLab(c, white);
            worst = std::max(worst, largestDifference(glm::dvec3(got.L, got.a, got.b),
                                                      glm::dvec3(lab.L, lab.a, lab.b)));
        }
    RecordProperty("largest_difference_from_littlecms", sci(worst));
}

TEST(Unit, Task6_DeltaEMatchesLittleCms) {
    const Lab p{52.3, 10.5, -30.25}, q{48.0, -3.5, 12.0};
    cmsCIELab a{p.L, p.a, p.b}, b{q.L, q.a, q.b};
    EXPECT_NEAR(deltaE76(p, q), cmsDeltaE(&a, &b), 1e-12) << "the distance in L*a*b* (§28.9)";
    EXPECT_EQ(deltaE76(p, p), 0.0);
    EXPECT_NEAR(deltaE76({50, 0, 0}, {53, 4, 0}), 5.0, 1e-12) << "a 3-4-5 triangle";
}

// ---------------------------------------------------------------- Task 28.7: HSV and HLS

// Python's colorsys (hue times 360) for these colours.
TEST(Unit, Task7_KnownValues) {
    const struct {
        RGB rgb;
        HSV hsv;
        HLS hls;
    } cases[] = {
        {{1, 0, 0}, {0, 1, 1}, {0, 0.5, 1}},
        {{0, 1, 0}, {120, 1, 1}, {120, 0.5, 1}},
        {{0, 0, 1}, {240, 1, 1}, {240, 0.5, 1}},
        {{1, 1, 0}, {60, 1, 1}, {60, 0.5, 1}},
        {{1, 0, 1}, {300, 1, 1}, {300, 0.5, 1}},
        {{0.2, 0.4, 0.6}, {210, 2.0 / 3, 0.6}, {210, 0.4, 0.5}},
        {{0.9, 0.3, 0.5}, {340, 2.0 / 3, 0.9}, {340, 0.6, 0.75}},
        {{0.25, 0.75, 0.5}, {150, 2.0 / 3, 0.75}, {150, 0.5, 0.5}},
        {{0.6, 0.4, 0.1}, {36, 5.0 / 6, 0.6}, {36, 0.35, 0.714285714286}},
    };
    for (const auto& c : cases) {
        const HSV hsv = rgbToHsv(c.rgb);
        EXPECT_TRUE(
            near(glm::dvec3(hsv.h, hsv.s, hsv.v), glm::dvec3(c.hsv.h, c.hsv.s, c.hsv.v), 1e-9))
            << "HSV of " << str(c.rgb) << ": v the largest channel, s the chroma over v, h from "
            << "which channel is largest, 60 degrees a sixth (§28.17)";
        const HLS hls = rgbToHls(c.rgb);
        EXPECT_TRUE(
            near(glm::dvec3(hls.h, hls.l, hls.s), glm::dvec3(c.hls.h, c.hls.l, c.hls.s), 1e-9))
            << "HLS of " << str(c.rgb) << ": l the mean of the largest and smallest channel "
            << "(§28.17)";
        EXPECT_TRUE(near(hsvToRgb(c.hsv), c.rgb, 1e-12)) << "back from HSV " << str(c.rgb);
        EXPECT_TRUE(near(hlsToRgb(c.hls), c.rgb, 1e-9)) << "back from HLS " << str(c.rgb);
    }
}

TEST(Unit, Task7_RoundTrips) {
    for (double r = 0; r <= 1; r += 0.125)
        for (double g = 0; g <= 1; g += 0.125)
            for (double b = 0; b <= 1; b += 0.125) {
                const RGB c(r, g, b);
                EXPECT_TRUE(near(hsvToRgb(rgbToHsv(c)), c, 1e-12)) << "HSV round trip " << str(c);
                EXPECT_TRUE(near(hlsToRgb(rgbToHls(c)), c, 1e-12)) << "HLS round trip " << str(c);
            }
}

// ---------------------------------------------------------------- Task 28.8: interpolation

TEST(Unit, Task8_LinearMixesTheLights) {
    EXPECT_TRUE(near(interpolate(RGB(0), RGB(1), 0.5, Space::LinearRgb), RGB(0.5), 1e-15));
    EXPECT_TRUE(near(interpolate(RGB(1, 0, 0), RGB(0, 0, 1), 0.25, Space::LinearRgb),
                     RGB(0.75, 0, 0.25), 1e-15));
}

// Through LittleCMS's curve: decode((1 - t) encode(a) + t encode(b)) per channel.
TEST(Unit, Task8_EncodedMatchesLittleCms) {
    const SrgbCurve& curve = lcmsSrgbCurve();
    for (const auto& pair : kRampPairs)
        for (double t : {0.1, 0.5, 0.8}) {
            RGB want;
            for (int i = 0; i < 3; ++i)
                want[i] = curve.decode((1 - t) * curve.encode(pair.from[i]) +
                                       t * curve.encode(pair.to[i]));
            EXPECT_TRUE(near(interpolate(pair.from, pair.to, t, Space::EncodedSrgb), want, 5e-6))
                << "t = " << t << ": mix the encoded values, then decode (§28.12, §28.18)";
        }
    EXPECT_NEAR(interpolate(RGB(0), RGB(1), 0.5, Space::EncodedSrgb).g, 0.214041140482, 1e-9)
        << "halfway between black and white in encoded values is linear 0.214";
}

// Through LittleCMS: linear sRGB to XYZ to L*a*b* (D65), mixed, and back.
TEST(Unit, Task8_LabMatchesLittleCms) {
    const LinearSrgb& srgb = lcmsLinearSrgb();
    const RGB pairs[][2] = {{RGB(0), RGB(1)},
                            {RGB(0.8, 0.2, 0.1), RGB(0.1, 0.3, 0.7)},
                            {RGB(0.9, 0.9, 0.1), RGB(0.2, 0.2, 0.8)}};
    double worst = 0;
    for (const auto& p : pairs)
        for (double t : {0.25, 0.5, 0.75}) {
            const Lab a = lcmsLab(srgb.toXYZ(p[0]), kD65WhiteXYZ),
                      b = lcmsLab(srgb.toXYZ(p[1]), kD65WhiteXYZ);
            const Lab m{(1 - t) * a.L + t * b.L, (1 - t) * a.a + t * b.a, (1 - t) * a.b + t * b.b};
            const RGB want = srgb.fromXYZ(lcmsXYZ(m, kD65WhiteXYZ));
            worst =
                std::max(worst, largestDifference(interpolate(p[0], p[1], t, Space::Lab), want));
            EXPECT_TRUE(near(interpolate(p[0], p[1], t, Space::Lab), want, 1e-6))
                << str(p[0]) << " to " << str(p[1]) << ", t = " << t
                << ": to XYZ, to L*a*b* relative to D65, mix, and back (§28.9, §28.18)";
        }
    RecordProperty("largest_difference_from_littlecms", sci(worst));
}

// Red (hue 0) to blue (hue 240): the short way is down through 300, magenta; the long way up
// through 120 is green. Orange (encoded, hue 29) to violet (hue 275): through red.
TEST(Unit, Task8_HsvTakesTheShortWay) {
    const RGB mid = interpolate(RGB(1, 0, 0), RGB(0, 0, 1), 0.5, Space::Hsv);
    EXPECT_TRUE(near(mid, RGB(1, 0, 1), 1e-12))
        << "halfway from red to blue in HSV is magenta (hue 300): the hue goes the short way "
           "round the circle, not through green (§28.17, §28.18)";
    const HSV a = rgbToHsv({srgbEncode(1), srgbEncode(0.2), 0}),
              b = rgbToHsv({srgbEncode(0.3), 0, srgbEncode(1)});
    const RGB q = interpolate(RGB(1, 0.2, 0), RGB(0.3, 0, 1), 0.25, Space::Hsv);
    const HSV h = rgbToHsv({srgbEncode(q.r), srgbEncode(q.g), srgbEncode(q.b)});
    double want = a.h - 0.25 * (a.h + 360 - b.h);
    if (want < 0) want += 360;
    EXPECT_NEAR(h.h, want, 1e-6) << "orange to violet goes through red: hue " << a.h << " to "
                                 << b.h << " the short way";
}

// A grey has no hue: it takes the other colour's. Black to red keeps hue 0 all the way while
// s and v go from 0 to 1: at t = 1/2, HSV (0, 0.5, 0.5) is encoded (0.5, 0.25, 0.25).
TEST(Unit, Task8_HsvGreyTakesTheOtherHue) {
    const RGB mid = interpolate(RGB(0), RGB(1, 0, 0), 0.5, Space::Hsv);
    EXPECT_TRUE(near(mid, RGB(srgbDecode(0.5), srgbDecode(0.25), srgbDecode(0.25)), 1e-12))
        << "black to red: the grey end takes red's hue (0), s and v mix from 0 to 1; with "
           "black's own hue taken as it is, any hue but red's would show";
    const RGB w = interpolate(RGB(1), RGB(0, 0, 1), 0.5, Space::Hsv);
    EXPECT_TRUE(near(w, RGB(srgbDecode(0.5), srgbDecode(0.5), 1), 1e-12))
        << "white to blue: light blues, hue 240 all the way";
}

// ---------------------------------------------------------------- images

TEST(Images, Task5_ChromaticityDiagram) {
    cg::testing::expectMatchesReference("chromaticity", chromaticityDiagram(), kDiagramHint);
}

TEST(Images, Task8_RampsLinear) {
    cg::testing::expectMatchesReference("ramps_linear", ramps(Space::LinearRgb), kRampHint);
}
TEST(Images, Task8_RampsSrgb) {
    cg::testing::expectMatchesReference("ramps_srgb", ramps(Space::EncodedSrgb), kRampHint);
}
TEST(Images, Task8_RampsLab) {
    cg::testing::expectMatchesReference("ramps_lab", ramps(Space::Lab), kRampHint);
}
TEST(Images, Task8_RampsHsv) {
    cg::testing::expectMatchesReference("ramps_hsv", ramps(Space::Hsv), kRampHint);
}

// Hidden variants of lab 28-color (instructor only: left out of the student release). Other
// primaries, whites, spectra and colour pairs than the visible tests use, so that a submission
// that special-cases the visible cases loses these points.
#include "../support.h"

using namespace color;
using namespace ctest;

// Rec. 2020's primaries (ITU-R BT.2020), D65, against LittleCMS.
TEST(Hidden, Task3_Rec2020Primaries) {
    const Chromaticity r{0.708, 0.292}, g{0.170, 0.797}, b{0.131, 0.046};
    const glm::dmat3 m = rgbToXYZMatrix(r, g, b, kD65White);
    const cmsCIExyY white{0.3127, 0.3290, 1.0};
    const cmsCIExyYTRIPLE prim{{r.x, r.y, 1.0}, {g.x, g.y, 1.0}, {b.x, b.y, 1.0}};
    cmsToneCurve* linear = cmsBuildGamma(nullptr, 1.0);
    cmsToneCurve* curves[3] = {linear, linear, linear};
    cmsHPROFILE rgb = cmsCreateRGBProfile(&white, &prim, curves), xyz = cmsCreateXYZProfile();
    cmsHTRANSFORM t = cmsCreateTransform(rgb, TYPE_RGB_DBL, xyz, TYPE_XYZ_DBL,
                                         INTENT_RELATIVE_COLORIMETRIC, cmsFLAGS_NOCACHE);
    const cmsCIEXYZ w = srgbWhite();
    for (const RGB& c : {RGB(1, 0, 0), RGB(0, 1, 0), RGB(0, 0, 1), RGB(0.3, 0.7, 0.2)}) {
        const double in[3] = {c.r, c.g, c.b};
        cmsCIEXYZ d50, d65;
        cmsDoTransform(t, in, &d50, 1);
        cmsAdaptToIlluminant(&d65, cmsD50_XYZ(), &w, &d50);
        EXPECT_TRUE(near(m * c, fromCms(d65), 1e-6)) << "a hidden variant: Rec. 2020 " << str(c);
    }
    cmsDeleteTransform(t);
    cmsCloseProfile(rgb);
    cmsCloseProfile(xyz);
    cmsFreeToneCurve(linear);
}

// L*a*b* relative to illuminant A's white, against LittleCMS.
TEST(Hidden, Task6_IlluminantAWhite) {
    const XYZ white(1.0985, 1.0, 0.3558);
    for (const XYZ& c : {XYZ(0.7, 0.6, 0.2), XYZ(0.003, 0.004, 0.001), XYZ(0.2, 0.1, 0.3)})
        EXPECT_TRUE(near(xyzToLab(c, white), lcmsLab(c, white), 1e-9))
            << "a hidden variant: relative to A's white, XYZ " << str(c);
}

// The leaf under A, summed by the test at 5 nm.
TEST(Hidden, Task1_LeafUnderA) {
    const cg::ColourMatchingFunctions cmf = cg::cie1931(grid5nm());
    const cg::Spectrum leaf = dataSpectrum("leaf.txt");
    const cg::Spectrum s = cg::cieA(grid5nm());
    XYZ want(0.0);
    double white = 0;
    for (std::size_t i = 0; i < grid5nm().count; ++i) {
        want += s.values[i] * leaf.at(grid5nm().nm(i)) *
                XYZ(cmf.xBar.values[i], cmf.yBar.values[i], cmf.zBar.values[i]);
        white += s.values[i] * cmf.yBar.values[i];
    }
    EXPECT_TRUE(near(objectXYZ(leaf, s, cmf), want / white, 1e-12)) << "a hidden variant";
}

// Cyan to orange in HSV: hue 180 to about 30, the short way down through green.
TEST(Hidden, Task8_CyanToOrange) {
    const HSV a{180, 1, 1}, b{30, 1, 1};
    auto linear = [](const HSV& h) {
        const RGB e = hsvToRgb(h);
        return RGB(srgbDecode(e.r), srgbDecode(e.g), srgbDecode(e.b));
    };
    const RGB mid = interpolate(linear(a), linear(b), 0.5, Space::Hsv);
    EXPECT_TRUE(near(mid, linear({105, 1, 1}), 1e-9)) << "a hidden variant: hue 105 halfway";
}

TEST(Hidden, Task5_LargerDiagram) {
    cg::testing::expectMatchesReferenceIn(
        CG_LAB_HIDDEN_REF_DIR, "chromaticity_300", chromaticityDiagram(300),
        "a hidden variant: 300 pixels wide", cg::testing::labThresholds());
}

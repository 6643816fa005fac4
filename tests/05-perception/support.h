// Lab 05-perception: what the tests share: LittleCMS 2 as the reference for L* (cmsXYZ2Lab and
// cmsLab2XYZ with a D65 white, as lab 28's tests use them), and the hints.
#pragma once
#include "cg/testing.h"
#include "perception.h"
#include "picture.h"
#include <cmath>
#include <gtest/gtest.h>
#include <lcms2.h>
#include <vector>

namespace ptest {

// D65 as sRGB rounds it, (0.3127, 0.3290), scaled so that its Y is the white's luminance in
// cd/m^2: LittleCMS divides each component by the white's itself, so the tests hand it absolute
// luminances and never divide.
inline cmsCIEXYZ d65(double luminanceCdM2) {
    const cmsCIExyY w{0.3127, 0.3290, luminanceCdM2};
    cmsCIEXYZ c;
    cmsxyY2XYZ(&c, &w);
    return c;
}

// L* of a grey of luminance Y (cd/m^2) under a white of Yw (cd/m^2), by LittleCMS.
inline double lcmsLightness(double luminanceCdM2, double whiteCdM2) {
    const cmsCIEXYZ white = d65(whiteCdM2), grey = d65(luminanceCdM2);
    cmsCIELab lab;
    cmsXYZ2Lab(&white, &lab, &grey);
    return lab.L;
}

// The luminance (cd/m^2) of the grey with that L* under that white, by LittleCMS.
inline double lcmsLuminance(double lstar, double whiteCdM2) {
    const cmsCIEXYZ white = d65(whiteCdM2);
    const cmsCIELab lab{lstar, 0, 0};
    cmsCIEXYZ grey;
    cmsLab2XYZ(&white, &grey, &lab);
    return grey.Y;
}

// The visible steps of a ramp, counted with LittleCMS's L*.
inline perception::Steps lcmsSteps(const std::vector<double>& cdm2, double whiteCdM2,
                                   double jnd) {
    perception::Steps s;
    for (std::size_t i = 1; i < cdm2.size(); ++i) {
        const double d =
            std::abs(lcmsLightness(cdm2[i], whiteCdM2) - lcmsLightness(cdm2[i - 1], whiteCdM2));
        if (d > jnd) ++s.visible;
        s.largestLstar = std::max(s.largestLstar, d);
    }
    return s;
}

// Relative luminance of one pixel (the images are grey: r = g = b).
inline double grey(const cg::Image& image, int x, int y) {
    return double(image.rgb(x, y).x);
}

// The tolerance on L* against LittleCMS: both evaluate the same formula in double; 1e-9 L* is
// far above their rounding (about 1e-13) and far below any mistake's effect (0.01 L* or more).
constexpr double kLstarTolerance = 1e-9;

} // namespace ptest

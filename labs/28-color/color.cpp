// Lab 28-color: your file. Book chapter 28, "Color" (§28.2, §28.8-28.18).
//
// Tasks, in order (handouts/28-color.md has the details and the pictures):
//   28.1 lightXYZ            a spectrum's CIE XYZ, as light and as a lit surface
//   28.2 chromaticity        x and y, and back to XYZ; black's convention
//   28.3 rgbToXYZMatrix      the matrix from primaries and white; XYZ to linear sRGB and back
//   28.4 srgbEncode          sRGB's encoding and decoding
//   28.5 desaturateToGamut   colours the screen cannot show: clip, or desaturate toward grey
//   28.6 xyzToLab            CIE L*a*b* and back, and the colour difference ΔE*ab
//   28.7 rgbToHsv            HSV and HLS, and back
//   28.8 interpolate         ramps between two colours in four spaces
//
// Each CG_TODO throws "not implemented" until you replace it with your code.
#include "color.h"

#include <algorithm>
#include <cmath>
#include <glm/mat3x3.hpp>
#include <glm/matrix.hpp>
#include <string>

namespace color {

// Task 28.1 (§28.2, §28.8.1): resample the spectrum onto the observer's grid, then one
// integral per matching function.
XYZ lightXYZ(const cg::Spectrum& power, const cg::ColourMatchingFunctions& observer) {
    CG_TODO("Task 28.1: resample onto the observer's grid, then X, Y, Z as three integrals");
}

// Task 28.1 (§28.8.1): the light the surface sends back is S(λ) R(λ); divide by the
// illuminant's own Y so that the perfect white has Y = 1.
XYZ objectXYZ(const cg::Spectrum& reflectance, const cg::Spectrum& illuminant,
              const cg::ColourMatchingFunctions& observer) {
    CG_TODO("Task 28.1: the reflected light S R, divided by the illuminant's own Y");
}

// Task 28.2 (§28.8.1): divide by X + Y + Z; black has none, and gets the white's.
Chromaticity chromaticity(const XYZ& c) {
    CG_TODO("Task 28.2: x and y from X + Y + Z, and the convention for black");
}

// Task 28.2: X = x Y / y, Z = (1 - x - y) Y / y; nothing when y is not > 0.
XYZ fromChromaticity(Chromaticity xy, double Y) {
    CG_TODO("Task 28.2: X and Z from x, y and Y");
}

// Task 28.3 (§28.13.1, §28.11): each primary's XYZ with Y = 1 as a column; solve for the three
// scales that add up to the white; scale the columns.
glm::dmat3 rgbToXYZMatrix(Chromaticity red, Chromaticity green, Chromaticity blue,
                          Chromaticity white) {
    CG_TODO("Task 28.3: the primaries as columns, scaled so that (1, 1, 1) is the white");
}

// Task 28.3: sRGB's matrix, and its inverse.
XYZ linearSrgbToXYZ(const RGB& linear) {
    CG_TODO("Task 28.3: sRGB's matrix times the colour");
}

RGB xyzToLinearSrgb(const XYZ& c) {
    CG_TODO("Task 28.3: the inverse of sRGB's matrix times the colour");
}

// Task 28.4 (§28.12): a straight segment near black, a 1/2.4 power above.
double srgbEncode(double linear) {
    CG_TODO("Task 28.4: the linear segment, then the 1/2.4 power");
}

double srgbDecode(double encoded) {
    CG_TODO("Task 28.4: the inverse of the encoding");
}

// Task 28.5 (§28.8.2): every channel in [0, 1], to 1e-12.
bool inSrgbGamut(const RGB& linear) {
    CG_TODO("Task 28.5: every channel in [0, 1]");
}

// Task 28.5: clamp each channel.
RGB clipToGamut(const RGB& linear) {
    CG_TODO("Task 28.5: clamp each channel to [0, 1]");
}

// Task 28.5: the grey of the same Y, and the largest t that keeps each channel of
// grey + t (colour - grey) in [0, 1].
RGB desaturateToGamut(const RGB& linear) {
    CG_TODO("Task 28.5: toward the grey of the same Y, just far enough");
}

// Task 28.6 (§28.9): f of each ratio to the white, then the three differences.
Lab xyzToLab(const XYZ& c, const XYZ& white) {
    CG_TODO("Task 28.6: f of each ratio to the white, then L*, a*, b*");
}

// Task 28.6: undo the differences, then f's inverse.
XYZ labToXYZ(const Lab& lab, const XYZ& white) {
    CG_TODO("Task 28.6: undo L*, a*, b*, then the inverse of f");
}

// Task 28.6: Euclidean distance.
double deltaE76(const Lab& p, const Lab& q) {
    CG_TODO("Task 28.6: the distance between the two colours in L*a*b*");
}

// Task 28.7 (§28.17): value is the largest channel, saturation the chroma over it, hue from
// which channel is largest.
HSV rgbToHsv(const RGB& rgb) {
    CG_TODO("Task 28.7: value, saturation, and the hue from the largest channel");
}

// Task 28.7: the hexagon's colour of that hue, scaled and lifted.
RGB hsvToRgb(const HSV& hsv) {
    CG_TODO("Task 28.7: the hue's colour on the hexagon, scaled by chroma, lifted to v");
}

// Task 28.7: the same hue as HSV; lightness is the mean of the largest and smallest channel,
// saturation the chroma over the most that lightness allows.
HLS rgbToHls(const RGB& rgb) {
    CG_TODO("Task 28.7: lightness, saturation, and the hue as in HSV");
}

// Task 28.7: the chroma that lightness and saturation give, as an HSV colour of the same hue.
RGB hlsToRgb(const HLS& hls) {
    CG_TODO("Task 28.7: the chroma from l and s, then back through the hue");
}

// Task 28.8 (§28.18): into the space, mix there, back to linear sRGB.
RGB interpolate(const RGB& a, const RGB& b, double t, Space space) {
    CG_TODO("Task 28.8: into the space, mix there, back to linear sRGB");
}

} // namespace color

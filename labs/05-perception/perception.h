// Lab 05-perception: what a display's light looks like (book chapter 5; §1.13.5, §28.4.1,
// §28.9).
//
// CIE lightness L* and its inverse, ramps of grey even in luminance or even in L*, three
// stimuli whose look the eye gets "wrong" (Mach bands, simultaneous contrast, fine stripes that
// average to a fifth of white), and the steps of a quantized ramp that are big enough to see.
// You write them in perception.cpp; the given driver draws the pictures with them.
//
// Units (every test depends on them):
//   - luminance in cd/m^2 where a name ends in CdM2;
//   - relative luminance Y / Yn, the display's white = 1, in the stimuli's pixels (an image's
//     grey value is its relative luminance; the PNG holds it sRGB-encoded);
//   - lightness L*, 0 (black) to 100 (the white).
//
// This header is given: read it, don't edit it.
#pragma once
#include "cg/error.h"
#include "cg/image.h"
#include "cg/todo.h" // CG_TODO, in the starter
#include <vector>

namespace perception {

// sRGB's reference display white (IEC 61966-2-1): 80 cd/m^2.
constexpr double kDisplayWhiteCdM2 = 80.0;

// Task 05.1 (§28.9): CIE 1976 lightness of a luminance relative to the white's:
//     L* = 116 f(Y / Yn) - 16,  f(t) = t^(1/3) for t > (6/29)^3,  t / (3 (6/29)^2) + 4/29 below,
// so that L* = (29/3)^3 Y / Yn (about 903.3 Y / Yn) near black. A luminance above the white's
// gives L* above 100 (the formula goes on). Throws cg::InputError when the white is not > 0
// and finite, or the luminance is negative or not finite.
double lightness(double luminanceCdM2, double whiteCdM2);
// Task 05.1: the inverse: the luminance in cd/m^2 with lightness `lstar` relative to that
// white. Throws cg::InputError when the white is not > 0 and finite, or L* is negative or not
// finite.
double luminanceFromLightness(double lstar, double whiteCdM2);

// Task 05.2 (§28.4.1): `steps` luminances in cd/m^2 from black (0) to the white, in order:
//   Spacing::Luminance: even steps of luminance, whiteCdM2 * i / (steps - 1);
//   Spacing::Lightness: even steps of L*, the luminance of L* = 100 i / (steps - 1).
// Throws cg::InputError when steps < 2 or the white is not > 0 and finite.
enum class Spacing { Luminance, Lightness };
std::vector<double> ramp(int steps, Spacing spacing, double whiteCdM2);

// Task 05.3 (§5.2): Mach bands: an image width x height, grey (relative luminance)
// `dark` left of the ramp, `light` from its end on, and straight between. The ramp is
// `rampWidth` pixels wide and starts at column s = (width - rampWidth) / 2 (integer division):
// column x has dark + (light - dark) * (x - s) / rampWidth, clamped to [dark, light] between the
// two, so column s is exactly `dark` and column s + rampWidth exactly `light`.
// Throws cg::InputError unless width, height >= 1, 1 <= rampWidth <= width - 1, and dark and
// light are in [0, 1].
cg::Image machBands(int width, int height, int rampWidth, double dark, double light);

// Task 05.4 (§5.4): simultaneous contrast: two squares of side `size` side by side (the image is
// 2 size x size), the left one's surround of relative luminance `leftSurround`, the right one's
// `rightSurround`, and in the middle of each the same patch, of relative luminance `patch`: the
// patch covers columns and rows [q, q + p) of its square, p = size / 3 and q = (size - p) / 2
// (integer division). Throws cg::InputError unless size >= 3 and the three greys are in [0, 1].
cg::Image simultaneousContrast(int size, double patch, double leftSurround,
                               double rightSurround);

// Task 05.4 (§28.4.1): fine stripes beside their average: an image width x height whose left
// half (columns x < width / 2) has white (1) in every column with x % period == 0 and black
// elsewhere, and whose right half is the uniform grey of the stripes' mean, 1 / period (a fifth
// of white for period 5). Throws cg::InputError unless width >= 2, height >= 1 and
// 2 <= period <= width / 2.
cg::Image brightnessStripes(int width, int height, int period);

// Task 05.5 (§28.4.1, §28.12): the steps between neighbours of a ramp of luminances (cd/m^2,
// in order), measured in L* relative to the white: how many are larger than `jndLstar` (the
// just-noticeable difference in L*: above it, a band edge shows), and the largest step in L*.
// Throws cg::InputError when the ramp has fewer than 2 values, the white is not > 0 and finite,
// or jndLstar is not > 0.
struct Steps {
    int visible = 0;           // steps with |ΔL*| > jndLstar
    double largestLstar = 0;   // the largest |ΔL*| between neighbours
};
Steps visibleSteps(const std::vector<double>& luminanceCdM2, double whiteCdM2, double jndLstar);

} // namespace perception

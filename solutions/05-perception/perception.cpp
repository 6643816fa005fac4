// Lab 05-perception: your file. Book chapter 5, "Perception" (§5.2, §5.4), with §28.4.1 and
// §28.9 for lightness.
//
// Tasks, in order (handouts/05-perception.md has the details and the pictures):
//   05.1 lightness            CIE L* of a luminance, and its inverse
//   05.2 ramp                 grey ramps even in luminance and even in L*
//   05.3 machBands            a flat dark, a straight ramp, a flat light
//   05.4 simultaneousContrast one patch on two surrounds; fine stripes beside their average
//   05.5 visibleSteps         the steps of a ramp big enough to see
//
// Each CG_TODO throws "not implemented" until you replace it with your code.
#include "perception.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace perception {

// Task 05.1 (§28.9): the ratio to the white, f of it (a cube root, or the straight segment
// near black), then 116 f - 16.
double lightness(double luminanceCdM2, double whiteCdM2) {
    if (!(whiteCdM2 > 0) || !std::isfinite(whiteCdM2))
        throw cg::InputError("the white's luminance must be a positive number of cd/m^2, not " +
                             std::to_string(whiteCdM2));
    if (!(luminanceCdM2 >= 0) || !std::isfinite(luminanceCdM2))
        throw cg::InputError("a luminance must be a finite number of cd/m^2, 0 or more, not " +
                             std::to_string(luminanceCdM2));
    const double t = luminanceCdM2 / whiteCdM2;   // relative luminance Y / Yn
    const double delta = 6.0 / 29.0;              // where the cube root meets the line
    const double f = t > delta * delta * delta ? std::cbrt(t)
                                               : t / (3 * delta * delta) + 4.0 / 29.0;
    return 116 * f - 16;
}

// Task 05.1: undo 116 f - 16, then f's inverse (a cube, or the straight segment), times the
// white.
double luminanceFromLightness(double lstar, double whiteCdM2) {
    if (!(whiteCdM2 > 0) || !std::isfinite(whiteCdM2))
        throw cg::InputError("the white's luminance must be a positive number of cd/m^2, not " +
                             std::to_string(whiteCdM2));
    if (!(lstar >= 0) || !std::isfinite(lstar))
        throw cg::InputError("L* must be a finite number, 0 or more, not " + std::to_string(lstar));
    const double f = (lstar + 16) / 116;
    const double delta = 6.0 / 29.0;
    const double t = f > delta ? f * f * f : 3 * delta * delta * (f - 4.0 / 29.0);
    return whiteCdM2 * t;
}

// Task 05.2 (§28.4.1): even steps of luminance, or even steps of L* turned into luminance.
std::vector<double> ramp(int steps, Spacing spacing, double whiteCdM2) {
    if (steps < 2)
        throw cg::InputError("a ramp needs at least 2 steps, not " + std::to_string(steps));
    if (!(whiteCdM2 > 0) || !std::isfinite(whiteCdM2))
        throw cg::InputError("the white's luminance must be a positive number of cd/m^2, not " +
                             std::to_string(whiteCdM2));
    std::vector<double> out(std::size_t(steps), 0.0);
    for (int i = 0; i < steps; ++i) {
        const double u = double(i) / (steps - 1); // 0 to 1 along the ramp
        out[std::size_t(i)] = spacing == Spacing::Luminance
                                  ? whiteCdM2 * u
                                  : luminanceFromLightness(100 * u, whiteCdM2);
    }
    out.back() = whiteCdM2; // exactly the white, whatever the rounding
    return out;
}

// Task 05.3 (§5.2): where the ramp starts, then each column's grey.
cg::Image machBands(int width, int height, int rampWidth, double dark, double light) {
    if (width < 1 || height < 1)
        throw cg::InputError("the Mach band image must be at least 1 x 1 pixels");
    if (rampWidth < 1 || rampWidth > width - 1)
        throw cg::InputError("the ramp must be 1 to width - 1 = " + std::to_string(width - 1) +
                             " pixels wide, not " + std::to_string(rampWidth));
    if (!(dark >= 0 && dark <= 1) || !(light >= 0 && light <= 1))
        throw cg::InputError("the Mach bands' greys must be relative luminances in [0, 1]");
    const int start = (width - rampWidth) / 2; // column of the ramp's first (dark) pixel
    cg::Image image(width, height);
    for (int x = 0; x < width; ++x) {
        const double u = std::clamp(double(x - start) / rampWidth, 0.0, 1.0);
        const float grey = float(dark + (light - dark) * u);
        for (int y = 0; y < height; ++y)
            image.setRgb(x, y, glm::vec3(grey));
    }
    return image;
}

// Task 05.4 (§5.4): two surrounds, one patch in the middle of each.
cg::Image simultaneousContrast(int size, double patch, double leftSurround,
                               double rightSurround) {
    if (size < 3)
        throw cg::InputError("each square must be at least 3 pixels, not " + std::to_string(size));
    for (double g : {patch, leftSurround, rightSurround})
        if (!(g >= 0 && g <= 1))
            throw cg::InputError("the patch and surrounds must be relative luminances in [0, 1]");
    const int p = size / 3, q = (size - p) / 2; // the patch's side and its first row and column
    cg::Image image(2 * size, size);
    for (int y = 0; y < size; ++y)
        for (int x = 0; x < 2 * size; ++x) {
            const int local = x % size; // the column inside its own square
            const bool inPatch = local >= q && local < q + p && y >= q && y < q + p;
            const double surround = x < size ? leftSurround : rightSurround;
            image.setRgb(x, y, glm::vec3(float(inPatch ? patch : surround)));
        }
    return image;
}

// Task 05.4 (§28.4.1): one white column in every `period`, beside their mean.
cg::Image brightnessStripes(int width, int height, int period) {
    if (width < 2 || height < 1)
        throw cg::InputError("the stripes image must be at least 2 x 1 pixels");
    if (period < 2 || period > width / 2)
        throw cg::InputError("the stripes' period must be 2 to width / 2 = " +
                             std::to_string(width / 2) + " pixels, not " + std::to_string(period));
    cg::Image image(width, height);
    for (int x = 0; x < width; ++x) {
        const float grey = x < width / 2 ? (x % period == 0 ? 1.0f : 0.0f) : float(1.0 / period);
        for (int y = 0; y < height; ++y)
            image.setRgb(x, y, glm::vec3(grey));
    }
    return image;
}

// Task 05.5 (§28.4.1, §28.12): each neighbour's step in L* (Task 05.1), counted against the
// just-noticeable difference.
Steps visibleSteps(const std::vector<double>& luminanceCdM2, double whiteCdM2, double jndLstar) {
    if (luminanceCdM2.size() < 2)
        throw cg::InputError("a ramp needs at least 2 luminances to have a step");
    if (!(jndLstar > 0))
        throw cg::InputError("the just-noticeable difference must be a positive L*, not " +
                             std::to_string(jndLstar));
    Steps steps;
    double previous = lightness(luminanceCdM2[0], whiteCdM2); // checks the white too
    for (std::size_t i = 1; i < luminanceCdM2.size(); ++i) {
        const double lstar = lightness(luminanceCdM2[i], whiteCdM2);
        const double step = std::abs(lstar - previous); // ΔL* between neighbours
        if (step > jndLstar) ++steps.visible;
        steps.largestLstar = std::max(steps.largestLstar, step);
        previous = lstar;
    }
    return steps;
}

} // namespace perception

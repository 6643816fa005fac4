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
    CG_TODO("Task 05.1: the ratio to the white, then f and 116 f - 16");
}

// Task 05.1: undo 116 f - 16, then f's inverse (a cube, or the straight segment), times the
// white.
double luminanceFromLightness(double lstar, double whiteCdM2) {
    CG_TODO("Task 05.1: undo 116 f - 16, then the inverse of f, times the white");
}

// Task 05.2 (§28.4.1): even steps of luminance, or even steps of L* turned into luminance.
std::vector<double> ramp(int steps, Spacing spacing, double whiteCdM2) {
    CG_TODO("Task 05.2: even in luminance, or even in L* through Task 05.1's inverse");
}

// Task 05.3 (§5.2): where the ramp starts, then each column's grey.
cg::Image machBands(int width, int height, int rampWidth, double dark, double light) {
    CG_TODO("Task 05.3: dark, then the ramp from column (width - rampWidth) / 2, then light");
}

// Task 05.4 (§5.4): two surrounds, one patch in the middle of each.
cg::Image simultaneousContrast(int size, double patch, double leftSurround,
                               double rightSurround) {
    CG_TODO("Task 05.4: two surrounds side by side, the same patch in each");
}

// Task 05.4 (§28.4.1): one white column in every `period`, beside their mean.
cg::Image brightnessStripes(int width, int height, int period) {
    CG_TODO("Task 05.4: white every period columns on the left, their mean on the right");
}

// Task 05.5 (§28.4.1, §28.12): each neighbour's step in L* (Task 05.1), counted against the
// just-noticeable difference.
Steps visibleSteps(const std::vector<double>& luminanceCdM2, double whiteCdM2, double jndLstar) {
    CG_TODO("Task 05.5: each step in L*, counted against the just-noticeable difference");
}

} // namespace perception

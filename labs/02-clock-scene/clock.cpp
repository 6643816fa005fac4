// Lab 02-clock-scene: your file. Book chapter 2, "Introduction to 2D Graphics Using WPF"
// (§2.3-2.5).
//
// Tasks, in order (handouts/02-clock-scene.md has the details and the pictures):
//   02.1 handAngles             the time of day to the two hands' angles
//   02.2 scaleThenTranslate,    a scale and a translation composed in each order
//        translateThenScale
//   02.3 flatten                the scene-graph traversal: transforms composed down the tree
//   02.4 designToPaper          design units (y down) to paper millimetres (y up)
//   02.5 handTransform          the hand template to one hand: scale it, then turn it
//
// clock.h gives translation, scaling, rotation and applyToPoint; build everything from them.
// Each CG_TODO throws "not implemented" until you replace it with your code.
#include "clock.h"

#include <cmath>
#include <functional>
#include <string>

namespace clock2d {

// Task 02.1 (§2.5): the minute hand turns 360 degrees in 60 minutes; the hour hand 360 degrees
// in 12 hours, and the minutes move it too. Report both in [0, 360): a full turn is 0.
HandAngles handAngles(double hours, double minutes) {
    CG_TODO("Task 02.1: the hour and minute hands' angles, clockwise from 12:00, in [0, 360)");
}

// Task 02.2 (§2.4.5): p' = M p, so the transform applied first stands on the right.
Mat3 scaleThenTranslate(Vec2 s, Vec2 t) {
    CG_TODO("Task 02.2: scale by s, then translate by t");
}

Mat3 translateThenScale(Vec2 s, Vec2 t) {
    CG_TODO("Task 02.2: translate by t, then scale by s");
}

// Task 02.3 (§2.4-2.5): depth first; a child's toWorld is its parent's toWorld times its own
// transform. Paths join the node names with '/'.
std::vector<WorldShape> flatten(const Node& root) {
    CG_TODO("Task 02.3: visit the tree, composing transforms on the way down");
}

// Task 02.4 (§2.4.4-2.4.5): scale by mmPerUnit, then flip y, so design y = 0 (the top of the page)
// lands on paper y = paperHeightMm.
Mat3 designToPaper(double mmPerUnit, double paperHeightMm) {
    CG_TODO("Task 02.4: design units (y down) to paper mm (y up)");
}

// Task 02.5 (§2.4.6): size the template first (width across, length along), then turn it; the
// other order would stretch an already-turned hand along the page's axes.
Mat3 handTransform(double clockwiseDegrees, double width, double length) {
    CG_TODO("Task 02.5: size the hand template, then turn it");
}

} // namespace clock2d

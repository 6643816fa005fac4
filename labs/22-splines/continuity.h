// Lab 22-splines (given): how smooth a piecewise curve is where its segments meet. The jumps in
// position, velocity and acceleration at each joint are measured from the segments themselves,
// by sampling each side of the joint: the driver prints them and the tests hold your curves to
// them (C0, C1, C2: no jump in the point, the first, the second derivative; §22.4, §22.5).
#pragma once
#include "splines.h"
#include <algorithm>
#include <cstddef>
#include <functional>
#include <glm/geometric.hpp>

namespace splines {

// A point of a segment with its first two derivatives, in the segment's own t.
struct Jet {
    Point p;  // mm
    Point d1; // dP/dt, mm per unit of t
    Point d2; // d2P/dt2
};

using SegmentCurve = std::function<Point(double t)>; // one segment, t in [0, 1]

// One-sided differences from four samples h = 1/8 apart (every sample's t exact in binary):
//     f'(0) = (-11 f(0) + 18 f(h) - 9 f(2h) + 2 f(3h)) / (6h),
//     f''(0) = (2 f(0) - 5 f(h) + 4 f(2h) - f(3h)) / h^2.
// Their error is a multiple of the fourth derivative, 0 for a cubic: for the segments of this
// lab they are exact but for rounding (about 1e-13 of the coordinates in f', 1e-11 in f'').
constexpr double kJetStep = 0.125;

inline Jet jetAtStart(const SegmentCurve& f) {
    const double h = kJetStep;
    const Point f0 = f(0), f1 = f(h), f2 = f(2 * h), f3 = f(3 * h);
    return {f0, (-11.0 * f0 + 18.0 * f1 - 9.0 * f2 + 2.0 * f3) / (6 * h),
            (2.0 * f0 - 5.0 * f1 + 4.0 * f2 - f3) / (h * h)};
}

// The same at t = 1, from samples at 1, 1 - h, 1 - 2h, 1 - 3h (the first derivative's sign
// flips with the direction of the steps, the second's does not).
inline Jet jetAtEnd(const SegmentCurve& f) {
    const double h = kJetStep;
    const Point f0 = f(1), f1 = f(1 - h), f2 = f(1 - 2 * h), f3 = f(1 - 3 * h);
    return {f0, (11.0 * f0 - 18.0 * f1 + 9.0 * f2 - 2.0 * f3) / (6 * h),
            (2.0 * f0 - 5.0 * f1 + 4.0 * f2 - f3) / (h * h)};
}

// The largest jumps over a curve's joints: where segment i - 1 ends and segment i starts, for
// i = 1 ... segments - 1, and (closed) where the last segment ends and segment 0 starts.
struct JointJumps {
    double position = 0;     // mm
    double velocity = 0;     // mm per unit of t
    double acceleration = 0; // mm per unit of t, squared
    std::size_t joints = 0;  // how many joints were measured
};

using PiecewiseCurve = std::function<Point(std::size_t segment, double t)>;

inline JointJumps jointJumps(const PiecewiseCurve& curve, std::size_t segments, bool closed) {
    JointJumps worst;
    for (std::size_t i = closed ? 0 : 1; i < segments; ++i) {
        const std::size_t before = (i + segments - 1) % segments;
        const Jet a = jetAtEnd([&](double t) { return curve(before, t); });
        const Jet b = jetAtStart([&](double t) { return curve(i, t); });
        worst.position = std::max(worst.position, glm::distance(a.p, b.p));
        worst.velocity = std::max(worst.velocity, glm::distance(a.d1, b.d1));
        worst.acceleration = std::max(worst.acceleration, glm::distance(a.d2, b.d2));
        ++worst.joints;
    }
    return worst;
}

} // namespace splines

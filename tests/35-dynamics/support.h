// Lab 35-dynamics: what the tests share: the closed forms (the harmonic oscillator, the Kepler
// ellipse through Kepler's equation), the tests' own accelerations for the integrators (so a
// test of Task 35.4 does not depend on Task 35.2), comparisons and the pictures. The Boost.Odeint
// references are in odeint_test.cpp alone (its headers are heavy to compile).
#pragma once
#include "cg/testing.h"
#include "dynamics.h"
#include "picture.h"
#include "scenes.h"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <gtest/gtest.h>
#include <sstream>
#include <string>
#include <vector>

namespace dyntest {

using namespace dynamics;

inline std::string str(const Vec3& p) {
    std::ostringstream s;
    s.precision(12);
    s << "(" << p.x << ", " << p.y << ", " << p.z << ")";
    return s.str();
}
inline bool finite(const Vec3& p) {
    return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z);
}

// |got - want| <= tol times the size of want (at least 1).
inline ::testing::AssertionResult near(const Vec3& got, const Vec3& want, double tol = 1e-12) {
    const double size = std::max({1.0, std::fabs(want.x), std::fabs(want.y), std::fabs(want.z)});
    if (finite(got) && glm::distance(got, want) <= tol * size) return ::testing::AssertionSuccess();
    return ::testing::AssertionFailure() << "got " << str(got) << ", want " << str(want);
}

using cg::testing::expectRefused;

// ---- the tests' own accelerations ---------------------------------------------------------

// One particle on a spring to the origin, rest length 0: a = -omega^2 x (no system, no Task
// 35.2). x(t) = x0 cos(omega t) + v0 / omega sin(omega t).
inline Accelerations harmonic(double omega) {
    return [omega](const State& s, std::vector<Vec3>& a) {
        a.resize(s.x.size());
        for (std::size_t i = 0; i < s.x.size(); ++i)
            a[i] = -omega * omega * s.x[i];
    };
}
inline Vec3 harmonicX(double omega, Vec3 x0, Vec3 v0, double t) {
    return x0 * std::cos(omega * t) + v0 / omega * std::sin(omega * t);
}
inline double harmonicEnergy(double omega, const State& s) {
    return 0.5 * glm::dot(s.v[0], s.v[0]) + 0.5 * omega * omega * glm::dot(s.x[0], s.x[0]);
}

// Newton's pull towards the origin with GM = 1: a = -x / |x|^3.
inline void kepler(const State& s, std::vector<Vec3>& a) {
    a.resize(s.x.size());
    for (std::size_t i = 0; i < s.x.size(); ++i) {
        const double r = glm::length(s.x[i]);
        a[i] = -s.x[i] / (r * r * r);
    }
}
inline double keplerEnergy(const State& s) {
    return 0.5 * glm::dot(s.v[0], s.v[0]) - 1 / glm::length(s.x[0]);
}

// A force that depends on the velocity too (a damped spring, a = -x - 0.3 v, plus a constant
// pull): the integrators must evaluate it at the right velocities.
inline void dampedSpring(const State& s, std::vector<Vec3>& a) {
    a.resize(s.x.size());
    for (std::size_t i = 0; i < s.x.size(); ++i)
        a[i] = -s.x[i] - 0.3 * s.v[i] + Vec3(0, -0.5, 0);
}

// Where the planet of keplerWorld(e) (a = 1, GM = 1, perihelion on +x at t = 0) is at time t:
// the mean anomaly M = t, Kepler's equation M = E - e sin E solved by Newton's method, then
// x = cos E - e, y = sqrt(1 - e^2) sin E.
inline Vec3 keplerX(double e, double t) {
    double E = t;
    for (int k = 0; k < 50; ++k)
        E -= (E - e * std::sin(E) - t) / (1 - e * std::cos(E));
    return Vec3(std::cos(E) - e, std::sqrt(1 - e * e) * std::sin(E), 0);
}

// The velocity of a path just after and just before t, from one side only (a key joins two
// different cubics): (-3 f(t) + 4 f(t + h) - f(t + 2h)) / 2h, exact for quadratics, h = 1e-4.
template <typename F> Vec3 velocityAfter(F f, double t) {
    const double h = 1e-4;
    return (-3.0 * f(t) + 4.0 * f(t + h) - f(t + 2 * h)) / (2 * h);
}
template <typename F> Vec3 velocityBefore(F f, double t) {
    const double h = 1e-4;
    return (3.0 * f(t) - 4.0 * f(t - h) + f(t - 2 * h)) / (2 * h);
}

// Runs `steps` steps of an integrator from a state.
inline State integrate(Integrator m, const Accelerations& f, State s, double dt, long steps) {
    for (long k = 0; k < steps; ++k)
        step(m, f, s, dt);
    return s;
}

// The energy's relative error |E - E0| / |E0| over a run: the largest over its first tenth and
// over its last tenth, and at the end.
struct DriftRecord {
    double early = 0, late = 0, end = 0;
};
template <typename Energy>
DriftRecord drift(Integrator m, const Accelerations& f, State s, double dt, long steps,
                  Energy energy) {
    const double e0 = energy(s);
    DriftRecord r;
    for (long k = 1; k <= steps; ++k) {
        step(m, f, s, dt);
        const double err = std::fabs(energy(s) - e0) / std::fabs(e0);
        if (k <= steps / 10) r.early = std::max(r.early, err);
        if (k > steps - steps / 10) r.late = std::max(r.late, err);
        r.end = err;
    }
    return r;
}

inline const char* name(Integrator m) {
    for (const IntegratorInfo& i : kIntegrators)
        if (i.method == m) return i.name;
    return "?";
}

// ---- pictures -----------------------------------------------------------------------------

inline std::vector<KeyPose> gliderKeys() {
    return readKeyPoses(std::string(CG_LAB_DATA_DIR) + "/glider.txt");
}

constexpr const char* kPictureHint =
    "Compare output.png with reference.png. A path with kinks at the keys or overshooting "
    "loops: the key velocities (Task 35.1). An orbit or a spring that grows where it should "
    "close, or shrinks: the integrator's order of updates or weights (Tasks 35.3-35.5), or the "
    "forces (Task 35.2). A rope that sinks into the ball or the floor, bounces forever, or a red "
    "particle through the wall: the collision response (Task 35.6).";

} // namespace dyntest

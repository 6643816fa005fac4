// Lab 35-dynamics: motion from key poses and from forces (book chapter 35, §35.5-35.7).
//
// Key poses interpolated in time (a spline through the positions, slerp between the
// orientations), the forces on a system of particles (gravity, springs, drag, the pull of a
// heavy body at the origin), four ways of integrating Newton's second law one time step at a
// time (explicit Euler, symplectic Euler, velocity Verlet, classical Runge-Kutta), and
// collisions with planes and spheres, resting contact included. You write them in
// dynamics.cpp; the given driver runs the scenes (scenes.h) and draws them (picture.h).
//
// Conventions (every test depends on them):
//   - SI units: metres, seconds, kilograms; vectors are glm::dvec3, y up;
//   - a system's state is the positions x_i and velocities v_i of its particles (§35.6.6):
//     the first-order system dx/dt = v, dv/dt = a(x, v), where a = F / m;
//   - a particle of infinite mass is pinned: its acceleration is 0, gravity included;
//   - an integrator replaces the state at t by the state at t + dt; it calls the accelerations
//     it is given, never accelerations() itself, so it works for any system.
//
// This header is given: read it, don't edit it.
#pragma once
#include "cg/error.h"
#include "cg/todo.h" // CG_TODO, in the starter
#include <cstddef>
#include <functional>
#include <glm/ext/quaternion_common.hpp> // glm::slerp
#include <glm/ext/quaternion_double.hpp> // glm::dquat
#include <glm/vec3.hpp>
#include <limits>
#include <vector>

namespace dynamics {

using Vec3 = glm::dvec3; // m, m/s, m/s^2 or N, as the name says
using Quat = glm::dquat; // a unit quaternion: an orientation

// ---------------------------------------------------------------- key poses (§35.5)

// A key pose of a rigid object's root frame (§35.5.2): where it is and how it is turned, at a
// time. Keys are sorted by strictly increasing time.
struct KeyPose {
    double time;      // s
    Vec3 position;    // m
    Quat orientation; // unit
};
struct Pose {
    Vec3 position;
    Quat orientation;
};

// Which key interval a time falls in: keys[segment] to keys[segment + 1], at the fraction
// s = (time - t_segment) / (t_{segment+1} - t_segment) in [0, 1].
struct KeySegment {
    std::size_t segment;
    double s;
};

// The orientation between two key poses at the fraction s: GLM's spherical linear
// interpolation, which turns at a constant rate about one axis and takes the shorter way
// (q and -q are the same orientation). Given: lab 11 is where slerp is written.
inline Quat orientationBetween(const KeyPose& a, const KeyPose& b, double s) {
    return glm::slerp(a.orientation, b.orientation, s);
}

// Task 35.1 (§35.5, §35.5.2): the key interval of `time`. A time before the first key is the
// first key (segment 0, s = 0); after the last, the last (the last segment, s = 1); a key time
// t_k with k > 0 is the end of segment k - 1 only when k is the last key, else the start of
// segment k. Throws cg::InputError when there are fewer than 2 keys or time is not finite.
KeySegment locateKey(const std::vector<KeyPose>& keys, double time);

// Task 35.1 (§35.5.2): the pose at `time`. The position is the Hermite cubic over the key
// interval from P_k to P_{k+1} whose velocities at the keys (in m/s) are
//     V_j = (P_{j+1} - P_{j-1}) / (t_{j+1} - t_{j-1})   at an inner key j,
//     V_0 = (P_1 - P_0) / (t_1 - t_0),  V_last = (P_last - P_{last-1}) / (t_last - t_{last-1}),
// the Catmull-Rom spline in time: in the interval's own s, with h = t_{k+1} - t_k,
//     P(s) = (2s^3 - 3s^2 + 1) P_k + (s^3 - 2s^2 + s) h V_k + (-2s^3 + 3s^2) P_{k+1}
//            + (s^3 - s^2) h V_{k+1}.
// The orientation is orientationBetween(keys[k], keys[k + 1], s). Throws as locateKey does.
Pose keyPose(const std::vector<KeyPose>& keys, double time);

// ---------------------------------------------------------------- particles and forces (§35.6)

// A damped spring between particles a and b (§35.6.4).
struct Spring {
    std::size_t a, b;
    double restLength; // m
    double stiffness;  // k, N/m
    double damping;    // c, N s/m, on the rate at which the spring stretches
};

// What moves and what pushes it.
struct System {
    std::vector<double> mass; // kg, one a particle; infinity: pinned
    Vec3 gravity{0.0};        // m/s^2, the same for every particle
    double drag = 0;          // b, N s/m: the force -b v on every particle (slow air, §35.6.4)
    double attraction = 0;    // GM, m^3/s^2: a heavy body at the origin pulls with -GM m x / |x|^3
    std::vector<Spring> springs;
};

// The particles' positions and velocities, one each per particle.
struct State {
    std::vector<Vec3> x; // m
    std::vector<Vec3> v; // m/s
};

// Task 35.2 (§35.6.4): the force on particle a of spring s (b feels the opposite). With
// d = x_b - x_a, L = |d| and the unit u = d / L:
//     F_a = (k (L - restLength) + c (v_b - v_a) . u) u,
// along the spring, pulling a towards b when the spring is stretched. L = 0: no direction,
// no force (the zero vector).
Vec3 springForce(const Spring& s, Vec3 xa, Vec3 xb, Vec3 va, Vec3 vb);

// Task 35.2 (§35.6.4): linear drag, -b v: against the velocity, in proportion to it.
Vec3 dragForce(double b, Vec3 v);

// Task 35.2 (§35.6.4): every particle's acceleration: gravity, plus (drag, the attraction and
// the springs' forces) / m_i; 0 for a pinned particle. The attraction is GM x / |x|^3 towards
// the origin, none at x = 0. Resizes `a` to the number of particles. Throws cg::InputError
// when the state's sizes differ from the system's or a spring names a particle it lacks.
void accelerations(const System& system, const State& state, std::vector<Vec3>& a);

// ---------------------------------------------------------------- integrators (§35.6.7)

// The accelerations of a state: accelerations(system, ...) bound to a system, or a test's own.
using Accelerations = std::function<void(const State&, std::vector<Vec3>& a)>;

// Task 35.3 (§35.6.3, §35.6.7): one explicit (forward) Euler step: the position and the
// velocity both advance by their rates at the start, x += v dt and v += a(x, v) dt, each
// from the old state.
void explicitEuler(const Accelerations& accel, State& state, double dt);

// Task 35.3 (§35.6.7): one symplectic (semi-implicit) Euler step: the velocity first,
// v += a(x, v) dt, then the position with the new velocity, x += v dt.
void symplecticEuler(const Accelerations& accel, State& state, double dt);

// Task 35.4 (§35.6.7): one velocity Verlet step, kick-drift-kick: a half step of velocity with
// a_0 = a(x, v), v' = v + a_0 dt / 2; a whole step of position, x += v' dt; then the second
// half, v = v' + a(x_new, v') dt / 2. For forces of the position alone it is exactly
// x += v dt + a_0 dt^2 / 2, v += (a_0 + a_1) dt / 2, second order and symplectic; the second
// kick reads v', not the new velocity, so it is first order in a force of the velocity (drag,
// damping).
void velocityVerlet(const Accelerations& accel, State& state, double dt);

// Task 35.5 (§35.6.7): one step of the classical fourth-order Runge-Kutta method on the
// first-order system (x, v)' = (v, a(x, v)): four slopes k1 at the start, k2 and k3 at the
// middle (from k1 and k2), k4 at the end (from k3), weighed (k1 + 2 k2 + 2 k3 + k4) / 6.
void rk4(const Accelerations& accel, State& state, double dt);

enum class Integrator { ExplicitEuler, SymplecticEuler, Verlet, Rk4 };

// One step of the integrator chosen.
inline void step(Integrator method, const Accelerations& accel, State& state, double dt) {
    switch (method) {
    case Integrator::ExplicitEuler:
        return explicitEuler(accel, state, dt);
    case Integrator::SymplecticEuler:
        return symplecticEuler(accel, state, dt);
    case Integrator::Verlet:
        return velocityVerlet(accel, state, dt);
    case Integrator::Rk4:
        return rk4(accel, state, dt);
    }
}

// The largest omega dt at which each integrator stays bounded on an undamped spring of angular
// frequency omega = sqrt(k / m) (§35.7): explicit Euler grows at every step size (0); the
// symplectic Euler and Verlet steps are stable for omega dt < 2, that is k dt^2 / m < 4;
// RK4 for omega dt < 2 sqrt(2), k dt^2 / m < 8. Past it, the amplitude grows geometrically.
inline double stabilityLimit(Integrator method) {
    switch (method) {
    case Integrator::ExplicitEuler:
        return 0;
    case Integrator::SymplecticEuler:
    case Integrator::Verlet:
        return 2;
    case Integrator::Rk4:
        return 2.8284271247461903; // 2 sqrt(2)
    }
    return 0;
}

// ---------------------------------------------------------------- collisions (§35.6.5)

// A plane with unit normal n: the free side is n . x >= offset; the solid is the slab
// offset - thickness <= n . x < offset behind it (infinite thickness: a floor's half-space).
struct Plane {
    Vec3 normal;
    double offset;
    double thickness = std::numeric_limits<double>::infinity(); // m
};
// A solid ball.
struct Sphere {
    Vec3 centre;
    double radius;
};
// How a collision responds.
struct Contact {
    double restitution = 0.5; // e in [0, 1]: the normal speed kept after a bounce
    double restingSpeed = 0;  // m/s: a normal speed below this after a bounce is set to 0
};

// Task 35.6 (§35.6.5): the collision of one particle, which moved from xOld to x during the
// step, with a plane. It collides when x is behind the front face (n . x < offset) and either
// lies in the solid slab or its step started in front of the face: that second, swept test is
// what stops a fast particle from passing through a thin wall in one step. Then x moves back
// onto the face along n; a normal velocity v_n = v . n < 0 becomes -e v_n (the tangential part
// is kept), and a normal speed below restingSpeed becomes 0: resting contact, no bounce that
// jitters, no sinking. Returns whether it collided (x and v are untouched otherwise).
bool collidePlane(const Plane& plane, const Contact& contact, Vec3 xOld, Vec3& x, Vec3& v);

// Task 35.6 (§35.6.5): the same response with a sphere, when x is inside it (|x - c| < r), the
// normal n = (x - c) / |x - c| (straight up, (0, 1, 0), at the very centre): x moves onto the
// surface along n, and v as collidePlane changes it. A test at the end of the step only: a
// particle must not move more than the radius in one step. Returns whether it collided.
bool collideSphere(const Sphere& sphere, const Contact& contact, Vec3& x, Vec3& v);

} // namespace dynamics

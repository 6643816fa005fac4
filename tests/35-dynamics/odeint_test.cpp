// Lab 35-dynamics: the integrators and the rope's forces held against Boost.Odeint, on the same
// systems. The only file of the lab's tests that includes Odeint (its headers are heavy).
//   - Odeint's own steppers of the same method, step for step: explicit Euler (`euler`), velocity
//     Verlet (`velocity_verlet`, whose second half kick reads the old velocity, so it is the
//     same method only for forces of the position alone: the orbit) and RK4 (`runge_kutta4`):
//     within 1e-10 of the coordinates' size after 1000 steps (rounding only, which the orbit's
//     close pass by the sun magnifies to about 1e-12; a wrong weight or order moves them 1e-4
//     or more).
//   - Odeint's adaptive Dormand-Prince 5(4) (`runge_kutta_dopri5`, tolerances 1e-12) as the true
//     trajectory: each fixed step within its order's error bound.
#include "support.h"
#include <boost/numeric/odeint.hpp>
#include <cstdio>

using namespace dynamics;
using namespace dyntest;
namespace odeint = boost::numeric::odeint;

namespace {

using Flat = std::vector<double>; // x_0, ..., x_{n-1}, v_0, ..., v_{n-1}, 3 numbers each

Flat flatten(const State& s) {
    Flat y;
    for (const std::vector<Vec3>* part : {&s.x, &s.v})
        for (const Vec3& p : *part)
            y.insert(y.end(), {p.x, p.y, p.z});
    return y;
}
State unflatten(const Flat& y) {
    const std::size_t n = y.size() / 6;
    State s;
    for (std::size_t i = 0; i < n; ++i) {
        s.x.push_back(Vec3(y[3 * i], y[3 * i + 1], y[3 * i + 2]));
        s.v.push_back(Vec3(y[3 * (n + i)], y[3 * (n + i) + 1], y[3 * (n + i) + 2]));
    }
    return s;
}

// The first-order system (x, v)' = (v, a(x, v)) as Odeint calls it.
struct FirstOrder {
    Accelerations accel;
    void operator()(const Flat& y, Flat& dydt, double) const {
        const State s = unflatten(y);
        std::vector<Vec3> a;
        accel(s, a);
        State d{s.v, a};
        dydt = flatten(d);
    }
};

// The largest |a - b| over the coordinates, relative to their size (at least 1).
double difference(const State& a, const State& b) {
    const Flat p = flatten(a), q = flatten(b);
    double worst = 0;
    for (std::size_t i = 0; i < p.size(); ++i)
        worst = std::max(worst, std::fabs(p[i] - q[i]) / std::max(1.0, std::fabs(q[i])));
    return worst;
}

// The true trajectory's end: Odeint's adaptive Dormand-Prince, tolerances 1e-12.
State dopri5(const Accelerations& accel, const State& start, double seconds) {
    Flat y = flatten(start);
    odeint::integrate_adaptive(
        odeint::make_controlled(1e-12, 1e-12, odeint::runge_kutta_dopri5<Flat>()),
        FirstOrder{accel}, y, 0.0, seconds, 1e-3);
    return unflatten(y);
}

// Two planets (a planet's pull on the other is left out: each orbits the sun alone).
State twoPlanets() {
    return State{{Vec3(0.5, 0, 0), Vec3(0, 1.2, 0.1)},
                 {Vec3(0, std::sqrt(3.0), 0), Vec3(-0.8, 0, 0.05)}};
}
// Three beads on the damped spring of support.h, a velocity-dependent force.
State threeBeads() {
    return State{{Vec3(1, 0, 0), Vec3(0, 2, 0), Vec3(-1, 0.5, 0.3)},
                 {Vec3(0, 1, 0), Vec3(0.5, 0, 0), Vec3(0, 0, -1)}};
}

void report(const char* what, double d) {
    std::printf("[ odeint ] %s: largest difference %.3g\n", what, d);
}

} // namespace

// ---------------------------------------------------------------- the same methods

TEST(Unit, Task3_ExplicitEulerMatchesOdeintEuler) {
    for (int system = 0; system < 2; ++system) {
        const Accelerations f = system == 0 ? Accelerations(kepler) : Accelerations(dampedSpring);
        State s = system == 0 ? twoPlanets() : threeBeads();
        Flat y = flatten(s);
        odeint::euler<Flat> stepper;
        const double dt = 1e-3;
        for (int k = 0; k < 1000; ++k) {
            explicitEuler(f, s, dt);
            stepper.do_step(FirstOrder{f}, y, k * dt, dt);
        }
        const double d = difference(s, unflatten(y));
        report(system == 0 ? "explicit Euler, orbits" : "explicit Euler, damped springs", d);
        EXPECT_LE(d, 1e-10) << "explicit Euler is Odeint's `euler` stepper: x += v dt, v += a dt, "
                               "both from the old state (§35.6.3); 1000 steps differ by "
                            << d;
    }
}

TEST(Unit, Task4_VerletMatchesOdeintVelocityVerlet) {
    State s = twoPlanets();
    Flat x, v;
    for (const Vec3& p : s.x)
        x.insert(x.end(), {p.x, p.y, p.z});
    for (const Vec3& p : s.v)
        v.insert(v.end(), {p.x, p.y, p.z});
    auto accel = [](const Flat& xs, const Flat& vs, Flat& as, double) {
        Flat y = xs;
        y.insert(y.end(), vs.begin(), vs.end());
        std::vector<Vec3> a;
        kepler(unflatten(y), a);
        as.clear();
        for (const Vec3& p : a)
            as.insert(as.end(), {p.x, p.y, p.z});
    };
    odeint::velocity_verlet<Flat> stepper;
    const double dt = 2 * M_PI / 200;
    for (int k = 0; k < 1000; ++k) {
        velocityVerlet(kepler, s, dt);
        auto xv = std::make_pair(std::ref(x), std::ref(v));
        stepper.do_step(accel, xv, k * dt, dt);
    }
    Flat y = x;
    y.insert(y.end(), v.begin(), v.end());
    const double d = difference(s, unflatten(y));
    report("velocity Verlet, orbits", d);
    EXPECT_LE(d, 1e-10) << "on the orbit velocity Verlet is Odeint's `velocity_verlet`: x += v dt "
                           "+ a dt^2 / 2, v += (a_old + a_new) dt / 2 (§35.6.7); 1000 steps "
                           "differ by "
                        << d;
}

TEST(Unit, Task5_Rk4MatchesOdeintRk4) {
    for (int system = 0; system < 2; ++system) {
        const Accelerations f = system == 0 ? Accelerations(kepler) : Accelerations(dampedSpring);
        State s = system == 0 ? twoPlanets() : threeBeads();
        Flat y = flatten(s);
        odeint::runge_kutta4<Flat> stepper;
        const double dt = system == 0 ? 2 * M_PI / 200 : 0.01;
        for (int k = 0; k < 1000; ++k) {
            rk4(f, s, dt);
            stepper.do_step(FirstOrder{f}, y, k * dt, dt);
        }
        const double d = difference(s, unflatten(y));
        report(system == 0 ? "RK4, orbits" : "RK4, damped springs", d);
        EXPECT_LE(d, 1e-10) << "RK4 is Odeint's `runge_kutta4`: slopes at 0, dt/2, dt/2, dt "
                               "weighed 1, 2, 2, 1 over 6 (§35.6.7); 1000 steps differ by "
                            << d;
    }
}

// ---------------------------------------------------------------- against the true trajectory

// On the damped springs for 2 s, against Dormand-Prince: the error of a first-order method is
// about C dt, of a second-order one C dt^2, of RK4 C dt^4; measured at two steps, each within
// a bound well above its own error and well below the next worse order's.
TEST(Unit, Task3_SymplecticEulerFollowsDopri5) {
    const State truth = dopri5(dampedSpring, threeBeads(), 2.0);
    const double e = difference(integrate(Integrator::SymplecticEuler, dampedSpring, threeBeads(),
                                          1e-3, 2000),
                                truth);
    report("symplectic Euler at dt = 1e-3 against dopri5", e);
    EXPECT_LE(e, 2e-3) << "symplectic Euler strays " << e << " from the true trajectory in 2 s "
                       << "at dt = 1e-3 (first order: about 1e-3) (§35.6.7)";
    EXPECT_GE(e, 1e-5) << "symplectic Euler is first order: " << e << " is too close for it";
}

// With a force of the velocity the last half kick reads v', not the new velocity, so the step
// is first order in that force (dynamics.h): half the step, half the error.
TEST(Unit, Task4_VerletWithDampingFollowsDopri5) {
    const State truth = dopri5(dampedSpring, threeBeads(), 2.0);
    const double e1 =
        difference(integrate(Integrator::Verlet, dampedSpring, threeBeads(), 0.01, 200), truth);
    const double e2 =
        difference(integrate(Integrator::Verlet, dampedSpring, threeBeads(), 0.005, 400), truth);
    report("velocity Verlet at dt = 0.01 against dopri5", e1);
    EXPECT_LE(e1, 2e-3) << "velocity Verlet with damping strays " << e1
                        << " from the true trajectory at dt = 0.01 (§35.6.7)";
    EXPECT_NEAR(e1 / e2, 2.0, 0.3) << "with a velocity-dependent force, half the step halves the "
                                      "error; it fell by "
                                   << e1 / e2 << " (kick with a(x, v), drift, kick with "
                                   << "a(x_new, v'), §35.6.7)";
}

TEST(Unit, Task5_Rk4FollowsDopri5) {
    const State truth = dopri5(dampedSpring, threeBeads(), 2.0);
    const double e =
        difference(integrate(Integrator::Rk4, dampedSpring, threeBeads(), 0.01, 200), truth);
    report("RK4 at dt = 0.01 against dopri5", e);
    EXPECT_LE(e, 1e-9) << "RK4 strays " << e << " from the true trajectory at dt = 0.01";
}

// ---------------------------------------------------------------- the rope's forces

// The rope of scenes.h (its first bead pinned, no collisions) for 0.3 s, integrated both times by Odeint's
// Dormand-Prince: once on your accelerations, once on the tests' own sum of the forces.
TEST(Unit, Task2_RopeTrajectoryMatchesOdeint) {
    const World w = ropeWorld();
    const Accelerations yours = [&](const State& s, std::vector<Vec3>& a) {
        accelerations(w.system, s, a);
    };
    const Accelerations ours = [&](const State& s, std::vector<Vec3>& a) {
        a.assign(s.x.size(), Vec3(0.0));
        for (std::size_t i = 0; i < s.x.size(); ++i)
            a[i] = w.system.gravity - w.system.drag * s.v[i] / w.system.mass[i];
        for (const Spring& sp : w.system.springs) {
            const Vec3 d = s.x[sp.b] - s.x[sp.a];
            const double L = glm::length(d);
            const Vec3 f = (sp.stiffness * (L - sp.restLength) +
                            sp.damping * glm::dot(s.v[sp.b] - s.v[sp.a], d) / L) *
                           d / L;
            a[sp.a] += f / w.system.mass[sp.a];
            a[sp.b] -= f / w.system.mass[sp.b];
        }
        for (std::size_t i = 0; i < s.x.size(); ++i)
            if (std::isinf(w.system.mass[i])) a[i] = Vec3(0.0); // the pinned first bead
    };
    // Kick the rope sideways so every spring stretches and turns.
    State start = w.start;
    for (std::size_t i = 0; i < start.v.size(); ++i)
        start.v[i] = Vec3(0.3 * std::sin(double(i)), 0.5 * std::cos(0.7 * double(i)), 0);
    const double d = difference(dopri5(yours, start, 0.3), dopri5(ours, start, 0.3));
    report("the rope on your accelerations against the tests' own", d);
    EXPECT_LE(d, 1e-8) << "the rope's trajectory on your accelerations differs by " << d
                       << " m from the one on the sum of gravity, drag and the damped springs "
                          "(§35.6.4)";
}

// Lab 35-dynamics: unit and image tests. Test names carry the task ids of
// handouts/35-dynamics.md (Task1_ is Task 35.1). Expected values are worked out in the
// comments, come from closed forms (the harmonic oscillator, Kepler's equation), from GLM
// (glm::catmullRom, glm::slerp) or from the tests' own sums of the definitions, never from the
// solution. The Boost.Odeint cross-checks are in odeint_test.cpp.
#define GLM_ENABLE_EXPERIMENTAL // glm/gtx is GLM's "experimental" shelf; spline.hpp is stable
#include "support.h"
#include <glm/gtc/quaternion.hpp>
#include <glm/gtx/spline.hpp>

using namespace dynamics;
using namespace dyntest;

namespace {

// Five keys a second apart, and the same points at uneven times.
const std::vector<Vec3> kPoints = {{0, 0, 0}, {1, 2, 0}, {3, 2.5, 1}, {4, 0.5, 1}, {6, 1, -1}};
std::vector<KeyPose> keysAt(const std::vector<double>& times) {
    std::vector<KeyPose> keys;
    for (std::size_t i = 0; i < times.size(); ++i)
        keys.push_back({times[i], kPoints[i],
                        glm::angleAxis(0.4 * double(i), glm::normalize(Vec3(0.2, 1, 0.1 * i)))});
    return keys;
}
const std::vector<double> kUniform = {0, 1, 2, 3, 4}, kUneven = {0, 0.5, 2, 2.25, 4};

// The angle between two orientations (q and -q are the same one).
double angleBetween(const Quat& a, const Quat& b) {
    return 2 * std::acos(std::min(1.0, std::fabs(glm::dot(a, b))));
}

} // namespace

// ---------------------------------------------------------------- Task 35.1: key poses

TEST(Unit, Task1_LocateKey) {
    const std::vector<KeyPose> keys = keysAt(kUneven);
    auto expect = [&](double t, std::size_t segment, double s) {
        const KeySegment at = locateKey(keys, t);
        EXPECT_EQ(at.segment, segment) << "time " << t << " s: keys at 0, 0.5, 2, 2.25, 4 s";
        EXPECT_NEAR(at.s, s, 1e-15) << "time " << t << " s: s = (t - t_k) / (t_{k+1} - t_k)";
    };
    expect(0, 0, 0);
    expect(0.25, 0, 0.5);
    expect(0.5, 1, 0);       // a key is the start of the next interval
    expect(1.625, 1, 0.75);  // (1.625 - 0.5) / 1.5
    expect(2.125, 2, 0.5);
    expect(3.5, 3, 1.25 / 1.75); // (3.5 - 2.25) / (4 - 2.25)
    expect(4, 3, 1);         // the last key ends the last interval
    expect(-3, 0, 0);        // before the first key: the first key
    expect(9, 3, 1);         // after the last: the last
}

TEST(Unit, Task1_PassesThroughTheKeys) {
    const std::vector<KeyPose> keys = keysAt(kUneven);
    for (const KeyPose& k : keys) {
        const Pose p = keyPose(keys, k.time);
        EXPECT_TRUE(near(p.position, k.position, 1e-14))
            << "at the key time " << k.time << " s the position must be the key's (§35.5.2)";
        EXPECT_LE(angleBetween(p.orientation, k.orientation), 1e-7)
            << "at the key time " << k.time << " s the orientation must be the key's";
    }
}

// With keys a second apart, V_j h = (P_{j+1} - P_{j-1}) / 2: the uniform Catmull-Rom segment,
// which GLM's glm::catmullRom(P_{k-1}, P_k, P_{k+1}, P_{k+2}, s) evaluates.
TEST(Unit, Task1_UniformKeysMatchGlmCatmullRom) {
    const std::vector<KeyPose> keys = keysAt(kUniform);
    for (std::size_t k = 1; k + 2 < keys.size(); ++k)
        for (double s : {0.0, 0.2, 0.5, 0.8, 1.0})
            EXPECT_TRUE(near(keyPose(keys, double(k) + s).position,
                             glm::catmullRom(kPoints[k - 1], kPoints[k], kPoints[k + 1],
                                             kPoints[k + 2], s),
                             1e-13))
                << "interval " << k << ", s = " << s
                << ": with keys 1 s apart the path is the uniform Catmull-Rom spline, tangents "
                   "(P_{k+1} - P_{k-1}) / 2 (§35.5.2)";
}

// The velocity dP/dt at an inner key, measured on both sides, must be the key's V_j: C1 in
// time. A velocity not multiplied by the interval's duration h makes it jump where the
// neighbouring intervals differ in length.
TEST(Unit, Task1_VelocityContinuousAtKeys) {
    const std::vector<KeyPose> keys = keysAt(kUneven);
    for (std::size_t j = 1; j + 1 < keys.size(); ++j) {
        const double t = keys[j].time;
        const Vec3 want = (kPoints[j + 1] - kPoints[j - 1]) / (kUneven[j + 1] - kUneven[j - 1]);
        auto at = [&](double time) { return keyPose(keys, time).position; };
        const Vec3 before = velocityBefore(at, t), after = velocityAfter(at, t);
        EXPECT_TRUE(near(before, want, 1e-4) && near(after, want, 1e-4))
            << "at the key " << j << " (t = " << t << " s) the velocity is " << str(before)
            << " before and " << str(after) << " after, not V_j = " << str(want)
            << ": each Hermite tangent is the key's velocity scaled by the interval's duration "
               "h (§35.5.2)";
    }
}

// Between two keys the orientation is GLM's slerp at the same fraction s.
TEST(Unit, Task1_OrientationIsSlerp) {
    std::vector<KeyPose> keys = keysAt(kUneven);
    for (double t : {0.1, 1.0, 2.1, 3.0}) {
        const KeySegment at = locateKey(keys, t);
        const Quat want =
            glm::slerp(keys[at.segment].orientation, keys[at.segment + 1].orientation, at.s);
        EXPECT_LE(angleBetween(keyPose(keys, t).orientation, want), 1e-7)
            << "time " << t << " s: the orientation is orientationBetween(keys[k], keys[k + 1], "
               "s) (§35.5.2)";
    }
}

// ---------------------------------------------------------------- Task 35.2: forces

// A spring of rest length 1, k = 10, stretched to 3 along x: 20 N on a towards b; squeezed to
// 0.5, 5 N pushing a away.
TEST(Unit, Task2_SpringForceHooke) {
    const Spring s{0, 1, 1.0, 10.0, 0.0};
    EXPECT_TRUE(near(springForce(s, Vec3(1, 0, 0), Vec3(4, 0, 0), Vec3(0.0), Vec3(0.0)),
                     Vec3(20, 0, 0)))
        << "stretched by 2 m, k = 10 N/m: 20 N pulling a towards b; with the sign turned, the "
           "spring pushes a stretched spring apart (§35.6.4)";
    EXPECT_TRUE(near(springForce(s, Vec3(1, 0, 0), Vec3(1.5, 0, 0), Vec3(0.0), Vec3(0.0)),
                     Vec3(-5, 0, 0)))
        << "squeezed by 0.5 m: 5 N pushing a away from b (§35.6.4)";
}

// In any direction the force lies along d = x_b - x_a, with size k (L - L0) + c (v_b - v_a).u.
TEST(Unit, Task2_SpringForceIsAlongTheSpring) {
    const Spring s{0, 1, 0.5, 7.0, 0.4};
    const Vec3 xa(0.3, -1.2, 2.0), xb(1.9, 0.4, 1.1), va(0.5, 0.1, -0.2), vb(-0.3, 0.8, 0.6);
    const Vec3 d = xb - xa, u = glm::normalize(d);
    const double size = 7.0 * (glm::length(d) - 0.5) + 0.4 * glm::dot(vb - va, u);
    EXPECT_TRUE(near(springForce(s, xa, xb, va, vb), size * u, 1e-13))
        << "F_a = (k (L - L0) + c (v_b - v_a) . u) u, u = (x_b - x_a) / L: along the spring, "
           "not along the positions or the velocities (§35.6.4)";
}

// Damping acts on the rate of stretching only: a relative velocity across the spring turns it
// and gives no damping force; one along it gives c times the rate.
TEST(Unit, Task2_DampingOnlyOnTheStretchingRate) {
    const Spring s{0, 1, 2.0, 3.0, 0.5};
    const Vec3 xa(0.0), xb(2, 0, 0); // at rest length: no spring force
    EXPECT_TRUE(near(springForce(s, xa, xb, Vec3(0.0), Vec3(0, 4, 0)), Vec3(0.0)))
        << "b moving across the spring: no damping force. Damping c (v_b - v_a) without "
           "projecting it on u drags the particles sideways (§35.6.4)";
    EXPECT_TRUE(near(springForce(s, xa, xb, Vec3(0.0), Vec3(4, 0, 0)), Vec3(2, 0, 0)))
        << "b moving away at 4 m/s, c = 0.5: 2 N on a towards b (§35.6.4)";
}

TEST(Unit, Task2_DragAgainstTheVelocity) {
    EXPECT_TRUE(near(dragForce(0.25, Vec3(2, -4, 8)), Vec3(-0.5, 1, -2)))
        << "drag is -b v: against the velocity, in proportion to it (§35.6.4)";
    EXPECT_TRUE(near(dragForce(0.25, Vec3(0.0)), Vec3(0.0))) << "at rest: no drag";
}

// Every force summed per particle, from the definitions: two beads and a pinned one, gravity,
// drag, the attraction and two springs.
TEST(Unit, Task2_AccelerationsSumTheForces) {
    System sys;
    sys.mass = {2.0, 0.5, kInf};
    sys.gravity = Vec3(0, -9.81, 0);
    sys.drag = 0.1;
    sys.attraction = 3.0;
    sys.springs = {{0, 1, 1.0, 20.0, 0.5}, {1, 2, 0.5, 8.0, 0.0}};
    State s;
    s.x = {Vec3(1, 2, 0), Vec3(2.5, 1, 0.5), Vec3(3, 3, 3)};
    s.v = {Vec3(0.2, -0.1, 0), Vec3(-1, 0.5, 0.3), Vec3(0.0)};
    std::vector<Vec3> a;
    accelerations(sys, s, a);
    ASSERT_EQ(a.size(), 3u) << "one acceleration a particle";
    auto hooke = [&](const Spring& sp) { // on sp.a, the definition written out
        const Vec3 d = s.x[sp.b] - s.x[sp.a];
        const double L = std::sqrt(d.x * d.x + d.y * d.y + d.z * d.z);
        const Vec3 u = d / L, dv = s.v[sp.b] - s.v[sp.a];
        return (sp.stiffness * (L - sp.restLength) +
                sp.damping * (dv.x * u.x + dv.y * u.y + dv.z * u.z)) * u;
    };
    for (std::size_t i = 0; i < 2; ++i) {
        const double r = glm::length(s.x[i]);
        Vec3 f = -0.1 * s.v[i] - 3.0 * sys.mass[i] * s.x[i] / (r * r * r);
        for (const Spring& sp : sys.springs) {
            if (sp.a == i) f += hooke(sp);
            if (sp.b == i) f -= hooke(sp);
        }
        EXPECT_TRUE(near(a[i], sys.gravity + f / sys.mass[i], 1e-12))
            << "particle " << i << ": a = g + (drag + attraction + springs) / m, each spring "
            << "pulling its two ends with opposite forces (§35.6.4)";
    }
    EXPECT_EQ(a[2], Vec3(0.0)) << "a pinned particle (infinite mass) does not accelerate, not "
                                  "even under gravity";
}

// Drag depends on the velocity, never on where the particle is.
TEST(Unit, Task2_DragDoesNotDependOnPosition) {
    System sys;
    sys.mass = {1.0};
    sys.drag = 0.5;
    std::vector<Vec3> a, b;
    accelerations(sys, State{{Vec3(0.0)}, {Vec3(1, 0, 0)}}, a);
    accelerations(sys, State{{Vec3(40, -7, 3)}, {Vec3(1, 0, 0)}}, b);
    EXPECT_TRUE(near(a[0], Vec3(-0.5, 0, 0)) && near(b[0], Vec3(-0.5, 0, 0)))
        << "drag is -b v / m wherever the particle is: got " << str(a[0]) << " at the origin and "
        << str(b[0]) << " at (40, -7, 3); a drag proportional to the position is a spring (§35.6.4)";
}

// ---------------------------------------------------------------- Task 35.3: the Euler steps

TEST(Unit, Task3_ExplicitEulerOneStep) {
    State s{{Vec3(1, 2, 0)}, {Vec3(0.5, 0, -1)}};
    explicitEuler(harmonic(2.0), s, 0.1); // a = -4 x
    EXPECT_TRUE(near(s.x[0], Vec3(1.05, 2, -0.1)))
        << "x += v dt with the old velocity (0.5, 0, -1) (§35.6.3)";
    EXPECT_TRUE(near(s.v[0], Vec3(0.1, -0.8, -1)))
        << "v += a dt with a = -4 x at the old position (§35.6.3)";
}

TEST(Unit, Task3_SymplecticEulerOneStep) {
    State s{{Vec3(1, 2, 0)}, {Vec3(0.5, 0, -1)}};
    symplecticEuler(harmonic(2.0), s, 0.1);
    EXPECT_TRUE(near(s.v[0], Vec3(0.1, -0.8, -1))) << "v += a dt first, a at the old x (§35.6.7)";
    EXPECT_TRUE(near(s.x[0], Vec3(1.01, 1.92, -0.1)))
        << "then x += v dt with the new velocity (0.1, -0.8, -1); with the old one it is "
           "explicit Euler, whose energy grows (§35.6.7)";
}

// On the oscillator explicit Euler multiplies the energy by exactly 1 + (omega dt)^2 a step:
// after 1e5 steps at omega dt = 0.01, by 1.0001^100000 = e^9.9995 = 22015.
TEST(Unit, Task3_ExplicitEulerEnergyGrows) {
    const State s0{{Vec3(1, 0, 0)}, {Vec3(0.0)}};
    const State s = integrate(Integrator::ExplicitEuler, harmonic(1.0), s0, 0.01, 100000);
    const double ratio = harmonicEnergy(1.0, s) / harmonicEnergy(1.0, s0);
    EXPECT_NEAR(ratio / std::pow(1.0001, 100000), 1.0, 1e-6)
        << "after 1e5 explicit Euler steps the energy grew " << ratio
        << " times, not 1.0001^1e5 = 22015: both updates must use the old state (§35.6.3, §35.7)";
}

// Symplectic Euler keeps the oscillator's energy within omega dt of its start, with no trend:
// after 1e5 steps as near as in the first 1e4.
TEST(Unit, Task3_SymplecticEulerEnergyBounded) {
    const DriftRecord d = drift(Integrator::SymplecticEuler, harmonic(1.0),
                                State{{Vec3(1, 0, 0)}, {Vec3(0.0)}}, 0.01, 100000,
                                [](const State& s) { return harmonicEnergy(1.0, s); });
    EXPECT_LE(d.late, 0.011) << "symplectic Euler's energy error must stay below about omega dt "
                                "= 0.01 over 1e5 steps (§35.6.7): it grew to "
                             << d.late;
    EXPECT_LE(d.late, 1.5 * d.early + 1e-12)
        << "the energy error must not grow: " << d.early << " in the first tenth, " << d.late
        << " in the last (a drift: check which velocity moves x, §35.6.7)";
}

// First order: halving dt halves the error at t = 1.
TEST(Unit, Task3_FirstOrder) {
    for (Integrator m : {Integrator::ExplicitEuler, Integrator::SymplecticEuler}) {
        const State s0{{Vec3(1, 0, 0)}, {Vec3(0, 1, 0)}};
        const Vec3 want = harmonicX(1.0, s0.x[0], s0.v[0], 1.0);
        const double e1 = glm::distance(integrate(m, harmonic(1.0), s0, 1.0 / 200, 200).x[0], want);
        const double e2 = glm::distance(integrate(m, harmonic(1.0), s0, 1.0 / 400, 400).x[0], want);
        EXPECT_NEAR(e1 / e2, 2.0, 0.15)
            << name(m) << ": the error should halve with the step (first order, §35.6.7); it "
            << "fell by " << e1 / e2;
    }
}

// ---------------------------------------------------------------- Task 35.4: Verlet

// With a(x) only: x1 = x0 + v0 dt + a0 dt^2 / 2, v1 = v0 + (a0 + a1) dt / 2.
TEST(Unit, Task4_VerletOneStep) {
    const double dt = 0.1;
    State s{{Vec3(1, 2, 0)}, {Vec3(0.5, 0, -1)}};
    const Vec3 a0 = -4.0 * s.x[0];
    const Vec3 x1 = s.x[0] + s.v[0] * dt + a0 * (dt * dt / 2);
    const Vec3 v1 = s.v[0] + (a0 - 4.0 * x1) * (dt / 2);
    velocityVerlet(harmonic(2.0), s, dt);
    EXPECT_TRUE(near(s.x[0], x1, 1e-14))
        << "x += v dt + a dt^2 / 2: the half kick before the drift; without it x moves with the "
           "old velocity alone (§35.6.7)";
    EXPECT_TRUE(near(s.v[0], v1, 1e-14))
        << "v += (a(x_old) + a(x_new)) dt / 2: the second half kick at the new position (§35.6.7)";
}

// With a velocity-dependent force the second half kick uses the half-step velocity.
TEST(Unit, Task4_VerletWithDamping) {
    const double dt = 0.2;
    State s{{Vec3(1, 0, 0)}, {Vec3(0, 1, 0)}};
    std::vector<Vec3> a;
    dampedSpring(s, a);
    State half{{s.x[0] + (s.v[0] + a[0] * (dt / 2)) * dt}, {s.v[0] + a[0] * (dt / 2)}};
    dampedSpring(half, a);
    const Vec3 v1 = half.v[0] + a[0] * (dt / 2);
    velocityVerlet(dampedSpring, s, dt);
    EXPECT_TRUE(near(s.x[0], half.x[0], 1e-14) && near(s.v[0], v1, 1e-14))
        << "kick-drift-kick: v' = v + a(x, v) dt / 2, x += v' dt, v = v' + a(x_new, v') dt / 2 "
           "(§35.6.7)";
}

TEST(Unit, Task4_SecondOrder) {
    const State s0{{Vec3(1, 0, 0)}, {Vec3(0, 1, 0)}};
    const Vec3 want = harmonicX(1.0, s0.x[0], s0.v[0], 1.0);
    const double e1 =
        glm::distance(integrate(Integrator::Verlet, harmonic(1.0), s0, 1.0 / 50, 50).x[0], want);
    const double e2 =
        glm::distance(integrate(Integrator::Verlet, harmonic(1.0), s0, 1.0 / 100, 100).x[0], want);
    EXPECT_NEAR(e1 / e2, 4.0, 0.3) << "Verlet's error should fall four times with half the step "
                                      "(second order, §35.6.7); it fell by "
                                   << e1 / e2;
}

// Verlet's energy error on the oscillator swings up to (omega dt)^2 / 4, and is bounded.
TEST(Unit, Task4_VerletEnergyBounded) {
    const DriftRecord d = drift(Integrator::Verlet, harmonic(1.0),
                                State{{Vec3(1, 0, 0)}, {Vec3(0.0)}}, 0.01, 100000,
                                [](const State& s) { return harmonicEnergy(1.0, s); });
    EXPECT_LE(d.late, 3e-5) << "Verlet's energy error on the spring must stay near (omega dt)^2 / "
                               "4 = 2.5e-5 over 1e5 steps (§35.6.7); it reached "
                            << d.late << " (a half step dropped?)";
    EXPECT_LE(d.late, 1.5 * d.early + 1e-12) << "and must not grow: " << d.early << " early, "
                                             << d.late << " late";
}

// ---------------------------------------------------------------- Task 35.5: RK4

// On x'' = -x one RK4 step is the Taylor series to fourth order:
//     x1 = (1 - h^2/2 + h^4/24) x0 + (h - h^3/6) v0,  v1 = (1 - h^2/2 + h^4/24) v0 - (h - h^3/6) x0.
TEST(Unit, Task5_Rk4OneStep) {
    const double h = 0.5, c = 1 - h * h / 2 + h * h * h * h / 24, sn = h - h * h * h / 6;
    State s{{Vec3(1, 2, 0)}, {Vec3(0.5, 0, -1)}};
    const Vec3 x1 = c * s.x[0] + sn * s.v[0], v1 = c * s.v[0] - sn * s.x[0];
    rk4(harmonic(1.0), s, h);
    EXPECT_TRUE(near(s.x[0], x1, 1e-14) && near(s.v[0], v1, 1e-14))
        << "one RK4 step on x'' = -x must be the series of cos and sin to h^4; got x "
        << str(s.x[0]) << " v " << str(s.v[0]) << ", want x " << str(x1) << " v " << str(v1)
        << ": the weights are (k1 + 2 k2 + 2 k3 + k4) / 6, k2 and k3 at dt / 2 (§35.6.7)";
}

TEST(Unit, Task5_FourthOrder) {
    const State s0{{Vec3(1, 0, 0)}, {Vec3(0, 1, 0)}};
    const Vec3 want = harmonicX(1.0, s0.x[0], s0.v[0], 2.0);
    const double e1 =
        glm::distance(integrate(Integrator::Rk4, harmonic(1.0), s0, 2.0 / 20, 20).x[0], want);
    const double e2 =
        glm::distance(integrate(Integrator::Rk4, harmonic(1.0), s0, 2.0 / 40, 40).x[0], want);
    EXPECT_NEAR(e1 / e2, 16.0, 1.5) << "RK4's error should fall 16 times with half the step "
                                       "(fourth order, §35.6.7); it fell by "
                                    << e1 / e2;
}

// One period of the e = 0.5 orbit in 2000 steps: the planet follows Kepler's equation.
TEST(Unit, Task5_KeplerClosedForm) {
    const World w = keplerWorld(0.5);
    State s = w.start;
    const double dt = 2 * M_PI / 2000;
    double worst = 0;
    for (int k = 1; k <= 2000; ++k) {
        rk4(kepler, s, dt);
        worst = std::max(worst, glm::distance(s.x[0], keplerX(0.5, k * dt)));
    }
    EXPECT_LE(worst, 1e-8) << "RK4 on the orbit, 2000 steps a period: at most 1e-8 m from the "
                              "Kepler ellipse (§35.6.7); it strayed "
                           << worst;
}

// RK4 is not symplectic: on the oscillator its energy decays, by about (omega dt)^6 / 72 a
// step: 1.4e-9 in 1e5 steps at omega dt = 0.01; tiny, and never a gain.
TEST(Unit, Task5_Rk4EnergyDecaysSlowly) {
    const State s0{{Vec3(1, 0, 0)}, {Vec3(0.0)}};
    const State s = integrate(Integrator::Rk4, harmonic(1.0), s0, 0.01, 100000);
    const double change = harmonicEnergy(1.0, s) / harmonicEnergy(1.0, s0) - 1;
    EXPECT_LE(change, 0.0) << "RK4's energy on the spring must decay, not grow";
    EXPECT_GE(change, -1e-8) << "after 1e5 steps at omega dt = 0.01 it lost " << -change
                             << " of its energy, not about 1.4e-9 (§35.6.7)";
}

// ---------------------------------------------------------------- Task 35.6: collisions

// A particle that crossed the floor, moving (1, -2, 0): back onto the floor, the normal part
// reversed and scaled by e = 0.5, the tangential part kept.
TEST(Unit, Task6_PlaneBounce) {
    const Plane floor{Vec3(0, 1, 0), 0.0};
    Vec3 x(0.5, -0.03, 0.2), v(1, -2, 0);
    EXPECT_TRUE(collidePlane(floor, Contact{0.5, 0.0}, Vec3(0.4, 0.05, 0.2), x, v));
    EXPECT_TRUE(near(x, Vec3(0.5, 0, 0.2))) << "back onto the face along the normal (§35.6.5)";
    EXPECT_TRUE(near(v, Vec3(1, 1, 0)))
        << "v_n = -2 becomes -e v_n = 1 and the tangential 1 m/s is kept; reflecting the whole "
           "velocity turns the particle back along its path (§35.6.5)";
}

TEST(Unit, Task6_NoCollisionInFront) {
    const Plane floor{Vec3(0, 1, 0), 0.0};
    Vec3 x(0.5, 0.01, 0), v(1, -2, 0);
    EXPECT_FALSE(collidePlane(floor, Contact{}, Vec3(0.5, 0.1, 0), x, v))
        << "in front of the face: no collision";
    EXPECT_EQ(x, Vec3(0.5, 0.01, 0));
    EXPECT_EQ(v, Vec3(1, -2, 0)) << "x and v untouched without a collision";
}

// A tilted plane, moving away from it after being pushed in: the position is corrected, the
// velocity (already leaving) is kept.
TEST(Unit, Task6_TiltedPlaneLeaving) {
    const Vec3 n = glm::normalize(Vec3(1, 1, 0));
    const Plane p{n, 1.0};
    Vec3 x = 0.9 * n + Vec3(0, 0, 2), v = 3.0 * n;
    EXPECT_TRUE(collidePlane(p, Contact{0.5, 0.0}, x, x, v));
    EXPECT_TRUE(near(x, n + Vec3(0, 0, 2))) << "onto the face n . x = offset";
    EXPECT_TRUE(near(v, 3.0 * n)) << "a particle already moving out keeps its velocity";
}

TEST(Unit, Task6_SphereBounce) {
    const Sphere ball{Vec3(1, 1, 0), 0.5};
    Vec3 x(1, 1.4, 0), v(2, -3, 0);
    EXPECT_TRUE(collideSphere(ball, Contact{0.25, 0.0}, x, v));
    EXPECT_TRUE(near(x, Vec3(1, 1.5, 0))) << "out along the radius, onto the surface (§35.6.5)";
    EXPECT_TRUE(near(v, Vec3(2, 0.75, 0))) << "v_n = -3 becomes 0.75 with e = 1/4; the "
                                              "tangential 2 m/s is kept (§35.6.5)";
    Vec3 y(3, 3, 0), w(1, 1, 1);
    EXPECT_FALSE(collideSphere(ball, Contact{}, y, w)) << "outside the ball: no collision";
}

// A normal speed below restingSpeed after the bounce is set to 0.
TEST(Unit, Task6_RestingSpeed) {
    const Plane floor{Vec3(0, 1, 0), 0.0};
    Vec3 x(0, -0.001, 0), v(0.3, -0.1, 0);
    collidePlane(floor, Contact{0.5, 0.2}, Vec3(0.0), x, v);
    EXPECT_TRUE(near(v, Vec3(0.3, 0, 0)))
        << "the bounce 0.05 m/s is below restingSpeed 0.2 m/s: resting, v_n = 0 (§35.6.5)";
    Vec3 y(0, -0.001, 0), w(0.3, -1, 0);
    collidePlane(floor, Contact{0.5, 0.2}, Vec3(0.0), y, w);
    EXPECT_TRUE(near(w, Vec3(0.3, 0.5, 0))) << "a bounce of 0.5 m/s is kept";
}

// ---------------------------------------------------------------- pictures

TEST(Images, Task1_KeyPoses) {
    cg::testing::expectMatchesReference(
        "keyposes", keyPosesPicture(gliderKeys()).render(kPixelsPerMm), kPictureHint);
}
TEST(Images, Task3_ExplicitEuler) {
    cg::testing::expectMatchesReference(
        "euler", integratorPicture(Integrator::ExplicitEuler).render(kPixelsPerMm), kPictureHint);
}
TEST(Images, Task3_SymplecticEuler) {
    cg::testing::expectMatchesReference(
        "symplectic_euler", integratorPicture(Integrator::SymplecticEuler).render(kPixelsPerMm),
        kPictureHint);
}
TEST(Images, Task4_Verlet) {
    cg::testing::expectMatchesReference(
        "verlet", integratorPicture(Integrator::Verlet).render(kPixelsPerMm), kPictureHint);
}
TEST(Images, Task5_Rk4) {
    cg::testing::expectMatchesReference(
        "rk4", integratorPicture(Integrator::Rk4).render(kPixelsPerMm), kPictureHint);
}
TEST(Images, Task6_Rope) {
    const World rope = ropeScene(0.3, kRopeStepsPerSecond);
    cg::testing::expectMatchesReference(
        "particles",
        ropePicture(rope, ropeFrames(rope, Integrator::Verlet, kRopeStepsPerSecond))
            .render(kPixelsPerMm),
        kPictureHint);
}
TEST(Images, Task6_Bounce) {
    cg::testing::expectMatchesReference(
        "collisions", bouncePicture(bounceWorld(), Integrator::Verlet).render(kPixelsPerMm),
        kPictureHint);
}

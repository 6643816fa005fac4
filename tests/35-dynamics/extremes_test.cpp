// Lab 35-dynamics: extremes (handouts/README.md: stiff springs, large time steps, resting
// contact; and from the lab's issue: a thin wall at high speed) and bad input. Each test names
// the failure it guards against.
#include "support.h"
#include <limits>

using namespace dynamics;
using namespace dyntest;

namespace {
const double kNaN = std::numeric_limits<double>::quiet_NaN();

// The largest |x| over `steps` steps of the oscillator x'' = -omega^2 x at k dt^2 / m = kdt2
// (omega = 1, dt = sqrt(kdt2)), from x = 1 at rest.
double largestSwing(Integrator m, double kdt2, long steps) {
    State s{{Vec3(1, 0, 0)}, {Vec3(0.0)}};
    double worst = 0;
    for (long k = 0; k < steps && worst < 1e30; ++k) {
        step(m, harmonic(1.0), s, std::sqrt(kdt2));
        worst = std::max(worst, glm::length(s.x[0]));
    }
    return worst;
}
} // namespace

// ---------------------------------------------------------------- Task 35.1

// Guards against: dividing by t_{k+1} - t_{k-1} at the first or last key (there is no k - 1 or
// k + 1): two keys make one interval whose velocities are both its chord over its duration,
// a straight line at constant speed.
TEST(Extremes, Task1_TwoKeysAStraightLine) {
    const std::vector<KeyPose> keys = {{1, Vec3(0, 0, 0), Quat(1, 0, 0, 0)},
                                       {3, Vec3(4, 2, 0), Quat(1, 0, 0, 0)}};
    for (double s : {0.0, 0.25, 0.5, 0.9, 1.0})
        EXPECT_TRUE(near(keyPose(keys, 1 + 2 * s).position, s * Vec3(4, 2, 0), 1e-14))
            << "s = " << s << ": the end keys' velocities are one-sided differences (§35.5.2)";
}

// Guards against: extrapolating past the keys (a cubic leaves quickly), or indexing past the
// last key at t = t_last.
TEST(Extremes, Task1_TimesOutsideTheKeys) {
    const std::vector<KeyPose> keys = {{0, Vec3(0.0), Quat(1, 0, 0, 0)},
                                       {1, Vec3(1, 0, 0), glm::angleAxis(1.0, Vec3(0, 0, 1))},
                                       {2, Vec3(1, 1, 0), glm::angleAxis(2.0, Vec3(0, 0, 1))}};
    EXPECT_TRUE(near(keyPose(keys, -100).position, Vec3(0.0))) << "before the first key";
    EXPECT_TRUE(near(keyPose(keys, 2).position, Vec3(1, 1, 0))) << "exactly at the last key";
    EXPECT_TRUE(near(keyPose(keys, 1e9).position, Vec3(1, 1, 0))) << "long after the last key";
}

// Guards against: interpolating quaternions the long way round: q and -q are the same
// orientation, and the turn between keys must be the shorter one.
TEST(Extremes, Task1_ShorterWayRound) {
    const Quat a = glm::angleAxis(0.2, Vec3(0, 0, 1)), b = -glm::angleAxis(0.6, Vec3(0, 0, 1));
    const std::vector<KeyPose> keys = {{0, Vec3(0.0), a}, {1, Vec3(0.0), b}};
    const Quat mid = keyPose(keys, 0.5).orientation;
    const Quat want = glm::angleAxis(0.4, Vec3(0, 0, 1));
    EXPECT_NEAR(std::fabs(glm::dot(mid, want)), 1.0, 1e-12)
        << "halfway from 0.2 rad to 0.6 rad about z is 0.4 rad, even when the second key is "
           "stored as -q: orientationBetween (glm::slerp) takes the shorter way";
}

TEST(BadInput, Task1_FewerThanTwoKeys) {
    const std::vector<KeyPose> one = {{0, Vec3(0.0), Quat(1, 0, 0, 0)}};
    expectRefused([&] { keyPose(one, 0); }, "2", "one key is no interval");
    expectRefused([&] { locateKey({}, 0); }, "2", "no keys");
}

TEST(BadInput, Task1_NonFiniteTime) {
    const std::vector<KeyPose> keys = {{0, Vec3(0.0), Quat(1, 0, 0, 0)},
                                       {1, Vec3(1.0), Quat(1, 0, 0, 0)}};
    expectRefused([&] { locateKey(keys, kNaN); }, "finite", "a NaN time");
}

// ---------------------------------------------------------------- Task 35.2

// Guards against: u = d / |d| at |d| = 0 (NaN everywhere after one step).
TEST(Extremes, Task2_CoincidentEnds) {
    const Vec3 f = springForce({0, 1, 1.0, 100.0, 2.0}, Vec3(1, 1, 1), Vec3(1, 1, 1), Vec3(1, 0, 0),
                               Vec3(0.0));
    EXPECT_EQ(f, Vec3(0.0)) << "a spring of length 0 has no direction: no force, not NaN";
}

// Guards against: a force that is fine for one particle and wrong for a chain: 1000 beads of
// a stiff rope at rest, each inner one pulled equally both ways.
TEST(Extremes, Task2_StiffChainAtRestHasNoNetForce) {
    System sys;
    State s;
    for (std::size_t i = 0; i < 1000; ++i) {
        sys.mass.push_back(0.01);
        s.x.push_back(Vec3(0.002 * double(i), 0, 0));
        s.v.push_back(Vec3(0.0));
        if (i) sys.springs.push_back({i - 1, i, 0.001, 1e6, 10.0});
    }
    std::vector<Vec3> a;
    accelerations(sys, s, a);
    // Every spring is stretched by 1 mm: 1000 N a spring, 1e5 m/s^2 on the end beads.
    EXPECT_TRUE(near(a.front(), Vec3(1e5, 0, 0), 1e-9) && near(a.back(), Vec3(-1e5, 0, 0), 1e-9))
        << "the end beads feel one spring each: 1000 N / 0.01 kg, towards the chain";
    double inner = 0;
    for (std::size_t i = 1; i + 1 < a.size(); ++i)
        inner = std::max(inner, glm::length(a[i]));
    EXPECT_LE(inner, 1e-6) << "inner beads are pulled equally both ways (Newton's third law)";
}

TEST(BadInput, Task2_StateOfAnotherSize) {
    System sys;
    sys.mass = {1.0, 1.0};
    std::vector<Vec3> a;
    expectRefused([&] { accelerations(sys, State{{Vec3(0.0)}, {Vec3(0.0)}}, a); },
                  "one position for two particles");
    sys.springs = {{0, 5, 1, 1, 0}};
    expectRefused(
        [&] { accelerations(sys, State{{Vec3(0.0), Vec3(1.0)}, {Vec3(0.0), Vec3(0.0)}}, a); },
        "a spring to particle 5 of 2");
}

// ---------------------------------------------------------------- stiff springs (35.3-35.5)

// Guards against: a stiff spring taken for a bug. The stated limits (stabilityLimit, §35.7):
// symplectic Euler and Verlet are stable for k dt^2 / m < 4 and blow up past it; RK4 below 8
// and past it. Tested on both sides, 2000 steps each.
TEST(Extremes, Task3_SymplecticEulerStiffSpringLimit) {
    EXPECT_LE(largestSwing(Integrator::SymplecticEuler, 3.8, 2000), 10.0)
        << "k dt^2 / m = 3.8 < 4: symplectic Euler must stay bounded (§35.7)";
    EXPECT_GE(largestSwing(Integrator::SymplecticEuler, 4.2, 2000), 1e6)
        << "k dt^2 / m = 4.2 > 4: symplectic Euler must blow up, as the stated limit says; a "
           "step that stays bounded here is not the symplectic Euler step";
}

TEST(Extremes, Task3_ExplicitEulerGrowsAtAnyStep) {
    EXPECT_GE(largestSwing(Integrator::ExplicitEuler, 1e-4, 200000), 2.0)
        << "explicit Euler gains energy at every step size on an undamped spring: even at "
           "k dt^2 / m = 1e-4, 2e5 steps swing past twice the start (§35.7)";
}

TEST(Extremes, Task4_VerletStiffSpringLimit) {
    EXPECT_LE(largestSwing(Integrator::Verlet, 3.8, 2000), 10.0)
        << "k dt^2 / m = 3.8 < 4: Verlet must stay bounded (§35.7)";
    EXPECT_GE(largestSwing(Integrator::Verlet, 4.2, 2000), 1e6)
        << "k dt^2 / m = 4.2 > 4: Verlet must blow up, as the stated limit says";
}

TEST(Extremes, Task5_Rk4StiffSpringLimit) {
    EXPECT_LE(largestSwing(Integrator::Rk4, 7.8, 2000), 10.0)
        << "k dt^2 / m = 7.8 < 8: RK4 must stay bounded (§35.7)";
    EXPECT_GE(largestSwing(Integrator::Rk4, 8.2, 2000), 1e6)
        << "k dt^2 / m = 8.2 > 8: RK4 must blow up, as the stated limit says";
}

// Guards against: an orbit integrator that needs small steps to stay bound: at 50 steps a
// period (dt = 0.13 s; near the sun a step covers a quarter of the distance to it) Verlet keeps
// the planet bound for 1e5 steps, 2000 orbits, as a symplectic method does. (RK4 does not: its
// energy drifts, and by then the planet has escaped; the handout's drift table shows it.)
TEST(Extremes, Task4_LargeStepOrbitStaysBound) {
    const World w = keplerWorld(0.5);
    const State s = integrate(Integrator::Verlet, kepler, w.start, 2 * M_PI / 50, 100000);
    EXPECT_TRUE(finite(s.x[0]) && std::fabs(keplerEnergy(s) + 0.5) < 0.05)
        << "Verlet at 50 steps a period: after 1e5 steps the energy must still be near -1/2 J, "
        << "got " << keplerEnergy(s) << " (§35.6.7, §35.7)";
}

// ---------------------------------------------------------------- Task 35.6

// Guards against: a resting ball that jitters or sinks: on the floor, under gravity, for 1e4
// steps of each integrator (through advance, as the scenes run).
TEST(Extremes, Task6_RestingContactNeitherJittersNorSinks) {
    for (const IntegratorInfo& info : kIntegrators) {
        World w;
        w.system.mass = {1.0};
        w.system.gravity = Vec3(0, -kGravity, 0);
        w.start = {{Vec3(0.3, 0, 0)}, {Vec3(0.0)}};
        w.planes = {{Vec3(0, 1, 0), 0.0}};
        const double dt = 1.0 / 240;
        w.contact = {0.5, restingSpeedFor(dt)};
        State s = w.start;
        double low = 0, high = 0;
        for (int k = 0; k < 10000; ++k) {
            advance(w, info.method, s, dt);
            low = std::min(low, s.x[0].y);
            high = std::max(high, s.x[0].y);
        }
        EXPECT_GE(low, -1e-12) << info.name << ": a resting ball sank to " << low
                               << " m: put it back on the face (§35.6.5)";
        EXPECT_LE(high, 1e-9) << info.name << ": a resting ball bounced up to " << high
                              << " m: a normal speed below restingSpeed must become 0 (§35.6.5)";
    }
}

// Guards against: tunnelling: at 150 m/s and 1/100 s a step the particle moves 1.5 m a step and
// is never inside the 2 cm wall at the end of one: only the swept test (the step started in
// front of the face) catches it.
TEST(Extremes, Task6_NoTunnellingThroughAThinWall) {
    const World w = bounceWorld();
    State s = w.start;
    double farthest = 0;
    for (int k = 0; k < 50; ++k) {
        advance(w, Integrator::Verlet, s, 0.01);
        farthest = std::max(farthest, s.x[1].x);
    }
    EXPECT_LE(farthest, 2.5 + 1e-12)
        << "the fast particle reached x = " << farthest
        << " m, through the wall at 2.5 m: it tunnelled. Test whether the step crossed the face "
           "(from xOld in front to x behind), not only whether x ended inside (§35.6.5)";
    EXPECT_LT(s.v[1].x, 0) << "it must bounce back off the wall";
}

// Guards against: the swept test firing from behind: a particle that starts behind the thin
// wall's slab and moves on away from it never touches it.
TEST(Extremes, Task6_BehindAThinWallNoCollision) {
    const Plane wall{Vec3(-1, 0, 0), -2.5, 0.02};
    Vec3 x(2.6, 0, 0), v(-0.05, 0, 0);
    EXPECT_FALSE(collidePlane(wall, Contact{}, Vec3(2.7, 0, 0), x, v))
        << "behind the slab (x > 2.52) at both ends of the step: no collision";
    Vec3 y(2.51, 0, 0), w(1, 0, 0);
    EXPECT_TRUE(collidePlane(wall, Contact{}, Vec3(2.505, 0, 0), y, w))
        << "inside the slab: a collision";
}

// Guards against: large steps breaking the contact: a ball dropped from 2 m at dt = 0.1 s (it
// falls 1 m in the second step) must stay above the floor and come to rest on it.
TEST(Extremes, Task6_LargeStepsStillRest) {
    for (const IntegratorInfo& info : kIntegrators) {
        World w;
        w.system.mass = {1.0};
        w.system.gravity = Vec3(0, -kGravity, 0);
        w.start = {{Vec3(0, 2, 0)}, {Vec3(0.0)}};
        w.planes = {{Vec3(0, 1, 0), 0.0}};
        w.contact = {0.5, restingSpeedFor(0.1)};
        State s = w.start;
        double low = 1;
        for (int k = 0; k < 200; ++k) {
            advance(w, info.method, s, 0.1);
            low = std::min(low, s.x[0].y);
        }
        EXPECT_GE(low, 0.0) << info.name << ": below the floor at dt = 0.1 s";
        EXPECT_LE(s.x[0].y, 1e-9) << info.name << ": after 20 s the ball must rest on the floor";
    }
}

// Guards against: a particle at the sphere's very centre (no normal): it goes out straight up.
TEST(Extremes, Task6_AtTheSphereCentre) {
    Vec3 x(1, 2, 3), v(0, -1, 0);
    EXPECT_TRUE(collideSphere({Vec3(1, 2, 3), 0.5}, Contact{0.5, 0}, x, v));
    EXPECT_TRUE(near(x, Vec3(1, 2.5, 3)) && near(v, Vec3(0, 0.5, 0)))
        << "at the centre the normal is (0, 1, 0): got x " << str(x) << ", v " << str(v);
}

// Hidden variants of lab 35-dynamics (instructor only: left out of the student release). Other
// keys, frequencies, orbits and a rope with other settings than the visible tests use, so a
// submission that special-cases the visible cases loses these points.
#include "../support.h"

using namespace dynamics;
using namespace dyntest;

TEST(Hidden, Task1_OtherKeys) {
    const std::vector<double> times = {-1, 0.2, 0.3, 2.5, 2.75, 6};
    const std::vector<Vec3> p = {{0, 1, 0}, {2, 0, 1}, {2.5, 0.5, 1}, {1, 3, 0}, {0, 2, 2}, {3, 3, 3}};
    std::vector<KeyPose> keys;
    for (std::size_t i = 0; i < times.size(); ++i)
        keys.push_back({times[i], p[i], glm::angleAxis(0.3 * double(i), Vec3(1, 0, 0))});
    for (std::size_t j = 0; j < keys.size(); ++j)
        EXPECT_TRUE(near(keyPose(keys, times[j]).position, p[j], 1e-13))
            << "a hidden variant: key " << j;
    for (std::size_t j = 1; j + 1 < keys.size(); ++j) {
        const Vec3 want = (p[j + 1] - p[j - 1]) / (times[j + 1] - times[j - 1]);
        auto at = [&](double t) { return keyPose(keys, t).position; };
        const Vec3 after = velocityAfter(at, times[j]), before = velocityBefore(at, times[j]);
        EXPECT_TRUE(near(after, want, 1e-4) && near(before, want, 1e-4))
            << "a hidden variant: the velocity at key " << j;
    }
}

TEST(Hidden, Task3_OtherFrequency) {
    const State s0{{Vec3(0, 0.5, 0)}, {Vec3(1, 0, 0)}};
    const State s = integrate(Integrator::ExplicitEuler, harmonic(3.0), s0, 0.002, 20000);
    EXPECT_NEAR(harmonicEnergy(3.0, s) / harmonicEnergy(3.0, s0) / std::pow(1 + 36e-6, 20000), 1,
                1e-6)
        << "a hidden variant: explicit Euler's energy grows by (1 + omega^2 dt^2) a step";
    const DriftRecord d = drift(Integrator::SymplecticEuler, harmonic(3.0), s0, 0.002, 50000,
                                [](const State& q) { return harmonicEnergy(3.0, q); });
    EXPECT_LE(d.late, 0.007) << "a hidden variant: symplectic Euler's energy stays within omega dt";
}

TEST(Hidden, Task4_OtherOrbit) {
    const World w = keplerWorld(0.3);
    const DriftRecord d = drift(Integrator::Verlet, kepler, w.start, 2 * M_PI / 400, 100000,
                                [](const State& q) { return keplerEnergy(q); });
    EXPECT_LE(d.late, 1e-3) << "a hidden variant: Verlet's energy on the e = 0.3 orbit";
    EXPECT_LE(d.late, 1.5 * d.early + 1e-12) << "a hidden variant: and no drift";
}

TEST(Hidden, Task5_OtherOrbit) {
    const World w = keplerWorld(0.7);
    State s = w.start;
    const double dt = 2 * M_PI / 4000;
    for (int k = 0; k < 4000; ++k)
        rk4(kepler, s, dt);
    EXPECT_TRUE(near(s.x[0], keplerX(0.7, 2 * M_PI), 1e-7))
        << "a hidden variant: RK4 on the e = 0.7 orbit after one period";
}

TEST(Hidden, Task6_BouncyRopePicture) {
    const World rope = ropeScene(0.8, 300);
    cg::testing::expectMatchesReferenceIn(
        CG_LAB_HIDDEN_REF_DIR, "rope_bouncy",
        ropePicture(rope, ropeFrames(rope, Integrator::SymplecticEuler, 300)).render(kPixelsPerMm),
        "a hidden variant: the rope with restitution 0.8 at 300 steps a second, symplectic Euler",
        cg::testing::labThresholds());
}

// Lab 35-dynamics (given): the lab's scenes, and what the driver, the study and the tests do
// with them: advance a world one step (your integrator, then your collisions), measure its
// energy, and read a key-poses file. The scenes are particles and springs (§35.6): a spring
// on a pinned anchor, a planet round a sun, a rope dropped over a ball onto the floor, and a
// ball bouncing to rest against a thin wall.
#pragma once
#include "dynamics.h"
#include "cg/error.h"

#include <cmath>
#include <fstream>
#include <glm/geometric.hpp>
#include <glm/gtc/quaternion.hpp> // glm::angleAxis
#include <sstream>
#include <string>
#include <vector>

namespace dynamics {

constexpr double kInf = std::numeric_limits<double>::infinity();

// A system, where it starts, and what it collides with.
struct World {
    System system;
    State start;
    std::vector<Plane> planes;
    std::vector<Sphere> spheres;
    Contact contact;
};

// One step of the world: the integrator on the system's accelerations, then each particle's
// collisions with every plane and sphere, from where it was at the start of the step.
inline void advance(const World& world, Integrator method, State& state, double dt) {
    const Accelerations accel = [&](const State& s, std::vector<Vec3>& a) {
        accelerations(world.system, s, a);
    };
    const std::vector<Vec3> before = state.x;
    step(method, accel, state, dt);
    for (std::size_t particle = 0; particle < state.x.size(); ++particle) {
        Vec3 &x = state.x[particle], &v = state.v[particle];
        for (const Plane& p : world.planes)
            collidePlane(p, world.contact, before[particle], x, v);
        for (const Sphere& s : world.spheres)
            collideSphere(s, world.contact, x, v);
    }
}

// The total energy (J): kinetic, plus the potentials of gravity (-m g . x), of the springs
// (k (L - L0)^2 / 2) and of the attraction (-GM m / |x|). Pinned particles have none of the
// first two: they do not move. Damping and drag take energy out; nothing else should.
inline double energy(const System& system, const State& state) {
    double e = 0;
    for (std::size_t i = 0; i < system.mass.size(); ++i) {
        const double m = system.mass[i];
        if (std::isinf(m)) continue;
        e += 0.5 * m * glm::dot(state.v[i], state.v[i]) - m * glm::dot(system.gravity, state.x[i]);
        if (system.attraction != 0) e -= system.attraction * m / glm::length(state.x[i]);
    }
    for (const Spring& spring : system.springs) {
        const double stretch =
            glm::distance(state.x[spring.a], state.x[spring.b]) - spring.restLength;
        e += 0.5 * spring.stiffness * stretch * stretch;
    }
    return e;
}

// ---------------------------------------------------------------- the scenes

// The harmonic oscillator: particle 1 (1 kg) on a spring (k = 1 N/m, rest length 1 m) to a
// pinned anchor at the origin, let go from rest 1.5 m out along x. omega = sqrt(k / m) = 1/s:
// x(t) = 1 + 0.5 cos t, v(t) = -0.5 sin t, energy 1/8 J.
inline World oscillatorWorld(double stiffness = 1, double damping = 0) {
    World w;
    w.system.mass = {kInf, 1.0};
    w.system.springs = {{0, 1, 1.0, stiffness, damping}};
    w.start.x = {Vec3(0.0), Vec3(1.5, 0, 0)};
    w.start.v = {Vec3(0.0), Vec3(0.0)};
    return w;
}

// A planet round a sun at the origin (GM = 1 m^3/s^2) on the ellipse of semi-major axis 1 m and
// eccentricity e, started at its perihelion (1 - e, 0, 0) with the speed sqrt((1 + e) / (1 - e))
// along y: period 2 pi s, energy -1/2 J for its 1 kg.
inline World keplerWorld(double eccentricity = 0.5) {
    World w;
    w.system.mass = {1.0};
    w.system.attraction = 1.0;
    w.start.x = {Vec3(1 - eccentricity, 0, 0)};
    w.start.v = {Vec3(0, std::sqrt((1 + eccentricity) / (1 - eccentricity)), 0)};
    return w;
}

constexpr double kGravity = 9.81; // m/s^2

// The largest normal speed gravity adds in a step (two steps of it, for the Euler step, which
// moves with the old velocity): the resting contact's threshold, with a margin.
inline double restingSpeedFor(double dt) {
    return 3 * kGravity * dt;
}


// The rope: 16 beads of 50 g, 1.5 m long, held by stretch springs between neighbours and
// weaker bending springs to the bead after next; the first bead is pinned (infinite mass) at
// (-0.8, 1.5) and the rope, let go level, swings down in slow air onto a ball and the floor.
// The contact's `restingSpeed` is set by ropeScene (picture.h) from the time step.
inline World ropeWorld(double restitution = 0.3) {
    World w;
    const int beads = 16;
    const double spacing = 1.5 / (beads - 1);
    w.system.gravity = Vec3(0, -kGravity, 0);
    w.system.drag = 0.01;
    for (int i = 0; i < beads; ++i) {
        w.system.mass.push_back(i == 0 ? kInf : 0.05);
        w.start.x.push_back(Vec3(-0.8 + spacing * i, 1.5, 0));
        w.start.v.push_back(Vec3(0.0));
    }
    for (std::size_t i = 0; i + 1 < std::size_t(beads); ++i)
        w.system.springs.push_back({i, i + 1, spacing, 400, 0.2});
    for (std::size_t i = 0; i + 2 < std::size_t(beads); ++i)
        w.system.springs.push_back({i, i + 2, 2 * spacing, 40, 0.02});
    w.planes = {{Vec3(0, 1, 0), 0.0}};
    w.spheres = {{Vec3(-0.1, 0.45, 0), 0.35}};
    w.contact.restitution = restitution;
    return w;
}

// The bounce: particle 0, a ball thrown to the right from 1.2 m at 2.5 m/s, bounces on the
// floor until it rests on it; particle 1, fired at 150 m/s at 0.8 m, meets a wall 2 cm thick
// at x = 2.5 m, which at 1/100 s a step it crosses in less than one step. Resting contact below
// 3 g dt.
inline World bounceWorld(double restitution = 0.7, double dt = 0.01) {
    World w;
    w.system.gravity = Vec3(0, -kGravity, 0);
    w.system.drag = 0.02;
    w.system.mass = {0.1, 0.1};
    w.start.x = {Vec3(0.2, 1.2, 0), Vec3(0.2, 0.8, 0)};
    w.start.v = {Vec3(2.5, 0, 0), Vec3(150, 0, 0)};
    w.planes = {{Vec3(0, 1, 0), 0.0}, {Vec3(-1, 0, 0), -2.5, 0.02}};
    w.contact.restitution = restitution;
    w.contact.restingSpeed = restingSpeedFor(dt);
    return w;
}

// ---------------------------------------------------------------- key-poses files

// One key a line, "time x y z angle axis_x axis_y axis_z": seconds, metres, the orientation as
// a turn of `angle` degrees about the axis (any length but 0); '#' starts a comment. Times must
// increase; at least 2 keys. A bad line is a cg::InputError naming the file and the line.
inline std::vector<KeyPose> readKeyPoses(const std::string& path) {
    std::ifstream in(path);
    if (!in) throw cg::InputError(path + ": cannot open the key-poses file");
    std::vector<KeyPose> keys;
    std::string line;
    for (int number = 1; std::getline(in, line); ++number) {
        line = line.substr(0, line.find('#'));
        std::istringstream words(line);
        std::vector<double> v;
        std::string word;
        while (words >> word) {
            v.push_back(cg::finiteNumber(word, path, number));
        }
        if (v.empty()) continue;
        if (v.size() != 8)
            throw cg::InputError(path, number,
                                 "expected 8 numbers (time x y z angle axis_x axis_y axis_z), "
                                 "found " + std::to_string(v.size()));
        const Vec3 axis(v[5], v[6], v[7]);
        if (glm::length(axis) == 0)
            throw cg::InputError(path, number, "the rotation axis is (0, 0, 0)");
        if (!keys.empty() && !(v[0] > keys.back().time)) {
            std::ostringstream when;
            when << "the time " << v[0] << " s does not come after the last key's, "
                 << keys.back().time << " s";
            throw cg::InputError(path, number, when.str());
        }
        keys.push_back({v[0], Vec3(v[1], v[2], v[3]),
                        glm::angleAxis(glm::radians(v[4]), glm::normalize(axis))});
    }
    if (keys.size() < 2)
        throw cg::InputError(path + ": " + std::to_string(keys.size()) +
                             " key pose(s); interpolation needs at least 2");
    return keys;
}

} // namespace dynamics

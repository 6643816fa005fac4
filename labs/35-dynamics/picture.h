// Lab 35-dynamics (given): the pictures the driver writes, the window shows and the image tests
// compare, all on 160 x 120 mm of graph paper seen from the front (x right, y up; z is not
// drawn). Each runs a scene of scenes.h through your functions and draws what came out: the
// path of key poses with the object's frame along it, one integrator's orbit and spring, the
// rope's frames, the bouncing ball and the wall.
#pragma once
#include "cg/canvas.h"
#include "dynamics.h"
#include "scenes.h"

#include <array>
#include <cmath>
#include <functional>
#include <glm/gtc/quaternion.hpp> // quat * vec3 turns the vector
#include <string>
#include <vector>

namespace dynamics {

constexpr float kPaperWidthMm = 160, kPaperHeightMm = 120;
constexpr float kPixelsPerMm = 4; // 640 x 480 pixels

// The integrators by the name --integrator takes and the picture each draws.
struct IntegratorInfo {
    Integrator method;
    const char* name;    // --integrator NAME, and the study's column
    const char* picture; // its orbit and spring
    const char* task;    // the task that writes it
};
constexpr std::array<IntegratorInfo, 4> kIntegrators = {{
    {Integrator::ExplicitEuler, "euler", "euler.png", "35.3"},
    {Integrator::SymplecticEuler, "symplectic-euler", "symplectic_euler.png", "35.3"},
    {Integrator::Verlet, "verlet", "verlet.png", "35.4"},
    {Integrator::Rk4, "rk4", "rk4.png", "35.5"},
}};

// The integrator pictures' steps: 60 a period of the orbit for 3 periods; the spring at
// dt = 0.15 s (omega dt = 0.15) for 42 steps, one period.
constexpr int kOrbitStepsPerPeriod = 60, kOrbitPeriods = 3;
constexpr double kSpringDt = 0.15;
constexpr int kSpringSteps = 42;
// The rope: 1.5 s at 600 steps a second, drawn every 0.25 s. The bounce: 4 s at 100 a second.
constexpr double kRopeSeconds = 1.5, kRopeFrameSeconds = 0.25;
constexpr int kRopeStepsPerSecond = 600;
constexpr double kBounceSeconds = 4, kBounceDt = 0.01;

namespace detail {
const glm::vec3 kGrey(0.6f), kDark(0.15f), kRed(0.85f, 0.1f, 0.1f), kGreen(0.05f, 0.55f, 0.15f),
    kBlue(0.05f, 0.25f, 0.85f), kOrange(0.9f, 0.45f, 0.0f);

// Where a point of the world lands on the paper: x and y scaled, z dropped.
struct View {
    glm::vec2 originMm; // where the world's origin is
    float mmPerMetre;
    glm::vec2 operator()(Vec3 p) const {
        return originMm + mmPerMetre * glm::vec2(float(p.x), float(p.y));
    }
};

inline cg::Canvas paper() {
    cg::Canvas c(kPaperWidthMm, kPaperHeightMm);
    c.grid(5.0f, 2);
    return c;
}

// A closed curve from n + 1 samples of f(angle) over a turn.
template <typename F> std::vector<glm::vec2> loop(const View& view, int n, F f) {
    std::vector<glm::vec2> line;
    for (int k = 0; k < n; ++k)
        line.push_back(view(f(2 * M_PI * k / n)));
    return line;
}
} // namespace detail

// Runs a world for `steps` steps, calling onStep(k, state) after step k (and once with k = 0
// before the first).
inline State run(const World& world, Integrator method, double dt, int steps,
                 const std::function<void(int, const State&)>& onStep = {}) {
    State s = world.start;
    if (onStep) onStep(0, s);
    for (int k = 1; k <= steps; ++k) {
        advance(world, method, s, dt);
        if (onStep) onStep(k, s);
    }
    return s;
}

// ---------------------------------------------------------------- key poses (Task 35.1)

// The path through the keys, sampled every 1/40 s; the keys as dots; and every 0.25 s the
// object's frame: its x axis turned by the orientation in red (8 mm), its y axis in green
// (5 mm), as seen from the front.
inline cg::Canvas keyPosesPicture(const std::vector<KeyPose>& keys) {
    using namespace detail;
    cg::Canvas c = paper();
    const View view{{10, 25}, 40};
    const double t0 = keys.front().time, t1 = keys.back().time;
    std::vector<glm::vec2> path;
    const int samples = int(std::ceil((t1 - t0) * 40));
    for (int k = 0; k <= samples; ++k)
        path.push_back(view(keyPose(keys, t0 + (t1 - t0) * k / samples).position));
    c.polygon(path, false, false, kBlue);
    const int frames = int(std::floor((t1 - t0) / 0.25));
    for (int k = 0; k <= frames; ++k) {
        const Pose p = keyPose(keys, t0 + 0.25 * k);
        const glm::vec2 at = view(p.position);
        const Vec3 ax = p.orientation * Vec3(1, 0, 0);
        const Vec3 ay = p.orientation * Vec3(0, 1, 0);
        c.segment(at, at + 8.0f * glm::vec2(float(ax.x), float(ax.y)), kRed, 0.5f);
        c.segment(at, at + 5.0f * glm::vec2(float(ay.x), float(ay.y)), kGreen, 0.5f);
    }
    for (const KeyPose& k : keys)
        c.dot(view(k.position), 1.2f, glm::vec3(0.0f));
    return c;
}

// ---------------------------------------------------------------- one integrator (35.3-35.5)

// Left: the orbit of keplerWorld(0.5) for kOrbitPeriods periods at kOrbitStepsPerPeriod steps
// a period, over the exact ellipse in grey, the sun in orange. Right: the spring of
// oscillatorWorld() in its phase plane (stretch x - 1 across, velocity up) over the exact
// circle of radius 0.5 in grey.
inline cg::Canvas integratorPicture(Integrator method) {
    using namespace detail;
    cg::Canvas c = paper();
    const View orbit{{55, 60}, 30};
    c.polygon(loop(orbit, 240,
                   [](double a) {
                       // The ellipse about its focus at the origin: r = a (1 - e^2) / (1 + e cos)
                       const double r = 0.75 / (1 + 0.5 * std::cos(a));
                       return Vec3(r * std::cos(a), r * std::sin(a), 0);
                   }),
              true, false, kGrey);
    const World kepler = keplerWorld(0.5);
    std::vector<glm::vec2> path;
    run(kepler, method, 2 * M_PI / kOrbitStepsPerPeriod, kOrbitStepsPerPeriod * kOrbitPeriods,
        [&](int, const State& s) { path.push_back(orbit(s.x[0])); });
    c.polygon(path, false, false, kBlue);
    c.dot(orbit(Vec3(0.0)), 1.5f, kOrange);

    const View phase{{120, 60}, 40};
    c.polygon(loop(phase, 240,
                   [](double a) { return Vec3(0.5 * std::cos(a), 0.5 * std::sin(a), 0); }),
              true, false, kGrey);
    const World spring = oscillatorWorld();
    std::vector<glm::vec2> portrait;
    run(spring, method, kSpringDt, kSpringSteps, [&](int, const State& s) {
        portrait.push_back(phase(Vec3(s.x[1].x - 1, s.v[1].x, 0)));
    });
    c.polygon(portrait, false, false, kRed);
    for (const glm::vec2& p : portrait)
        c.dot(p, 0.5f, kRed);
    return c;
}

// ---------------------------------------------------------------- the rope (Task 35.6)

// The floor, the ball, and the rope at each of `frames` (older ones lighter), the last in
// black with its beads.
inline cg::Canvas ropePicture(const World& world, const std::vector<State>& frames) {
    using namespace detail;
    cg::Canvas c = paper();
    const View view{{80, 8}, 55};
    c.segment(view(Vec3(-1.3, 0, 0)), view(Vec3(1.3, 0, 0)), kDark, 0.6f);
    for (const Sphere& s : world.spheres)
        c.polygon(loop(view, 120,
                       [&](double a) {
                           return s.centre + s.radius * Vec3(std::cos(a), std::sin(a), 0);
                       }),
                  true, false, kDark);
    for (std::size_t f = 0; f < frames.size(); ++f) {
        const bool last = f + 1 == frames.size();
        const float shade = last ? 0.0f : 0.75f - 0.5f * float(f) / float(frames.size());
        std::vector<glm::vec2> line;
        for (const Vec3& x : frames[f].x)
            line.push_back(view(x));
        c.polygon(line, false, false, last ? glm::vec3(0.0f) : glm::vec3(shade, shade, 1.0f));
        if (last)
            for (const glm::vec2& p : line)
                c.dot(p, 0.7f, glm::vec3(0.0f));
    }
    return c;
}

// The rope's run: the state every kRopeFrameSeconds, then the last; onFrame(frames so far,
// the current state) every `every` steps, for the window.
inline std::vector<State> ropeFrames(
    const World& world, Integrator method, int stepsPerSecond,
    const std::function<void(const std::vector<State>&, const State&)>& onFrame = {},
    int every = 10) {
    const int steps = int(std::lround(kRopeSeconds * stepsPerSecond));
    const int frameSteps = std::max(1, int(std::lround(kRopeFrameSeconds * stepsPerSecond)));
    std::vector<State> frames;
    const State last = run(world, method, 1.0 / stepsPerSecond, steps, [&](int k, const State& s) {
        if (k % frameSteps == 0 && k < steps) frames.push_back(s);
        if (onFrame && k % every == 0 && k < steps) onFrame(frames, s);
    });
    frames.push_back(last);
    return frames;
}

// The rope as the driver and the tests set it up: resting contact below 3 g dt.
inline World ropeScene(double restitution, int stepsPerSecond) {
    World w = ropeWorld(restitution);
    w.contact.restingSpeed = restingSpeedFor(1.0 / stepsPerSecond);
    return w;
}

// ---------------------------------------------------------------- the bounce (Task 35.6)

// The floor and the wall; the ball's positions every step in blue (it comes to rest on the
// floor); the fast particle's steps in red, each a segment from where it was to where it went.
inline cg::Canvas bouncePicture(const World& world, Integrator method) {
    using namespace detail;
    cg::Canvas c = paper();
    const View view{{8, 30}, 55};
    c.segment(view(Vec3(-0.1, 0, 0)), view(Vec3(2.75, 0, 0)), kDark, 0.6f);
    const Plane& wall = world.planes[1];
    const double face = -wall.offset, back = face + wall.thickness;
    c.polygon({view(Vec3(face, 0, 0)), view(Vec3(back, 0, 0)), view(Vec3(back, 1.5, 0)),
               view(Vec3(face, 1.5, 0))},
              true, true, kDark);
    std::vector<glm::vec2> ball, fast;
    run(world, method, kBounceDt, int(std::lround(kBounceSeconds / kBounceDt)),
        [&](int, const State& s) {
            ball.push_back(view(s.x[0]));
            fast.push_back(view(s.x[1]));
        });
    for (const glm::vec2& p : ball)
        c.dot(p, 0.45f, kBlue);
    c.polygon(fast, false, false, kRed);
    return c;
}

} // namespace dynamics

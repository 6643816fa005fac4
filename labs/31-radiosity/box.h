// Lab 31-radiosity: the scene (given: read it, don't edit it). Lab 32's Cornell box
// (labs/32-path-tracer/data/scene.json) without its two blocks, so that every patch sees every
// other one whole: the floor, ceiling and back wall white (0.73), the left wall red, the right
// green, and its lamp, a 0.5 m square emitting lab 32's radiance (17, 12, 4) W/(m^2 sr), set
// into the ceiling (lab 32 hangs it 1 cm below) so that nothing shadows anything. The box is
// x in [-1, 1], y in [0, 2], z in [-1, 1]; lab 32's camera looks in through the open front.
#pragma once
#include "radiosity.h"
#include <string>
#include <vector>

namespace lab31 {

enum class Wall { Lamp, Floor, Ceiling, Back, Left, Right, Front };
const char* wallName(Wall wall);

struct BoxOptions {
    int subdivisions = 4;  // n: each wall n x n patches; each of the ceiling's 8 cells around the
                           // lamp m x m, m = (n + 1) / 2; the lamp one patch
    bool closed = false;   // a white front wall too: then every row of F sums to 1
    double grey = -1.0;    // >= 0: every wall reflects this in every channel (lab 32's colours
                           // otherwise)
};

struct Box {
    std::vector<Patch> patches; // the lamp is patches[0]
    std::vector<Wall> walls;    // the wall of each patch
};

// Throws cg::InputError for subdivisions outside 1..64 or grey at or above 1.
Box cornellBox(const BoxOptions& options = {});

// Which patch of `wall` holds `point` (a point in the wall's plane): for the study's probes and
// the tests' Monte Carlo estimator. -1 if none does (outside the wall, or the lamp's hole in
// the ceiling: ask for Wall::Lamp there).
int patchAt(const Box& box, Wall wall, const glm::dvec3& point);

// The radiance lab 32's lamp emits, W/(m^2 sr), and so its exitance E = pi L (W/m^2).
constexpr double kLampRadiance[3] = {17.0, 12.0, 4.0};

} // namespace lab31

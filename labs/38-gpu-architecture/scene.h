// Lab 38's scene (given; read, do not edit): triangles already on the screen, each at one depth
// with one colour, and the point lights that shade them. A text file, one item a line:
//
//   size 160 120                                     the screen, pixels (once, first)
//   triangle x0 y0  x1 y1  x2 y2  depth  r g b       corners in pixels (any fraction; stored to
//                                                    the nearest 1/256), depth, albedo in [0, 1]
//   light x y height  r g b                          a point light above pixel (x, y), height > 0
//
// `#` starts a comment. Every mistake is an error naming the file and the line.
#pragma once
#include "gpu.h"

#include <string>
#include <vector>

namespace gpu {

struct Scene {
    int width = 0, height = 0; // pixels
    std::vector<ScreenTriangle> triangles;
    std::vector<Light> lights;
};

constexpr int kMaxScreen = 4096;       // pixels, either side
constexpr double kMaxCoordinate = 1e5; // pixels: |x|, |y| of a corner (keeps w in 64 bits)

// Reads a scene file; throws cg::InputError naming the file and line.
Scene loadScene(const std::string& path);
// The same from text, `name` standing for the file in messages.
Scene parseScene(const std::string& text, const std::string& name);

// A corner in pixels to fixed point, the nearest 1/256 pixel.
FixedPoint toFixedPoint(double x, double y);

} // namespace gpu

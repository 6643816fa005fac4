// Lab 31-radiosity: the picture (given: read it, don't edit it). The box seen through lab 32's
// camera, each pixel the radiance B / pi of the patch it sees: flat, one colour per patch, or
// smooth, B interpolated bilinearly across each patch from values at its corners (each corner
// the mean of the patches of its wall that meet there), the usual way to show a radiosity
// solution without its patchwork.
#pragma once
#include "box.h"
#include "cg/camera.h"
#include "cg/image.h"
#include <vector>

namespace lab31 {

// Lab 32's camera: at (0, 1, 3.6) looking at (0, 1, 0), 39 degrees vertically.
cg::Camera boxCamera();

enum class Shading { Flat, Smooth };

// Linear RGB radiance, W/(m^2 sr); saveImage encodes it as sRGB, the lamp clipped to white.
// Patches facing away from the camera (a closed box's front wall, or any wall seen from
// outside) are left out. Throws cg::InputError if radiosity does not have one value per patch.
cg::Image renderBox(const Box& box, const std::vector<glm::dvec3>& radiosity, int width,
                    int height, Shading shading = Shading::Flat,
                    const cg::Camera& camera = boxCamera());

// Lab 32's camera turned about the box's centre (0, 1, 0): yaw about the vertical, pitch up or
// down, in degrees, at the same distance (the window's "look around").
cg::Camera orbitCamera(double yawDegrees, double pitchDegrees);

// Task 31.2's point-to-patch form factor from every point the camera sees to the lamp (the
// lamp itself black), over the largest such value in the picture (so the brightest point is
// white): the shape of the lamp's direct light, before any patch is solved for.
cg::Image renderLampView(const Box& box, int width, int height);

} // namespace lab31

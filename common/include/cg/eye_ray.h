// Eye rays (library cg_eyeray): the ray from a cg::Camera through a point of the image, found by
// GLM's glm::unProject, back through the camera's own matrices. For the labs after 15 that cast
// rays (implicit surfaces, the path tracer) and the mesh pictures; lab 15's students write their
// own eye rays (Task 15.1) and do not link this.
#pragma once
#include "cg/camera.h"

#include <glm/vec3.hpp>

namespace cg {

struct EyeRay {
    glm::dvec3 origin;    // perspective: the eye; orthographic: on the plane through the eye
    glm::dvec3 direction; // unit length, into the scene
};

// The ray through image point (x, y) of a width x height image: (0, 0) is the image's top-left
// corner, y grows downwards, and pixel (i, j) has its centre at (i + 0.5, j + 0.5). Points
// outside the image are allowed (a lens or a jitter may reach past its edge).
EyeRay eyeRayThrough(const Camera& camera, int width, int height, double x, double y);

} // namespace cg

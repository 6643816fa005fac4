// cg/eye_ray.h: eye rays by GLM's unProject, at worked points of a worked camera.
#include "cg/eye_ray.h"

#include <gtest/gtest.h>

#include <cmath>
#include <glm/geometric.hpp>

namespace {

void expectNear(const glm::dvec3& got, const glm::dvec3& want, const char* what) {
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(got[k], want[k], 1e-12) << what << ", axis " << k;
}

// An eye at (0, 0, 5) looking at the origin with a 90-degree field of view: the view window at
// distance 1 is 2 high, so a square image's corners are the directions (+-1, +-1, -1).
TEST(EyeRay, PerspectiveCentreAndCorners) {
    cg::Camera camera;
    camera.verticalFovDegrees = 90.0;
    const double s = 1.0 / std::sqrt(3.0);
    const cg::EyeRay centre = cg::eyeRayThrough(camera, 4, 4, 2.0, 2.0);
    expectNear(centre.origin, {0.0, 0.0, 5.0}, "origin is the eye");
    expectNear(centre.direction, {0.0, 0.0, -1.0}, "the image centre looks at the target");
    expectNear(cg::eyeRayThrough(camera, 4, 4, 0.0, 0.0).direction, {-s, s, -s},
               "top-left corner: y grows downwards");
    expectNear(cg::eyeRayThrough(camera, 4, 4, 4.0, 4.0).direction, {s, -s, -s},
               "bottom-right corner");
    // A 2:1 image is twice as wide: its right edge's middle is the direction (2, 0, -1).
    expectNear(cg::eyeRayThrough(camera, 8, 4, 8.0, 2.0).direction,
               glm::normalize(glm::dvec3(2.0, 0.0, -1.0)), "aspect ratio widens the window");
}

// Orthographic: every ray is the view direction, from the plane through the eye.
TEST(EyeRay, OrthographicRaysAreParallel) {
    cg::Camera camera;
    camera.projection = cg::Camera::Projection::Orthographic;
    camera.orthoHeight = 4.0;
    const cg::EyeRay corner = cg::eyeRayThrough(camera, 4, 4, 0.0, 0.0);
    expectNear(corner.direction, {0.0, 0.0, -1.0}, "orthographic direction");
    expectNear(corner.origin, {-2.0, 2.0, 5.0}, "top-left corner of a window 4 high");
}

} // namespace

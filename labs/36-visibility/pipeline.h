// Lab 36-visibility (given): the pipeline around your functions. A scene's triangles go from
// world space to clip space by the camera's matrices, through your culling and clipping, to
// the screen, and into your rasterizer; the z-fighting measurement and the scene file are
// here too. Read it; you do not edit it.
#pragma once
#include "visibility.h"

#include "cg/camera.h"
#include "cg/image.h"

#include <string>

namespace visibility {

inline const glm::vec3 kBackground{1.0f, 1.0f, 1.0f};

// The lab's camera for a scene: from (0, 0.6, 4) towards the origin, 45 degrees, and its near
// and far planes.
cg::Camera sceneCamera(double zNear = 0.5, double zFar = 20.0);

// The unit direction a camera looks along: its own -z axis in world space.
glm::dvec3 viewDirection(const cg::Camera& camera);

// What the culling did to a scene, triangle by triangle.
struct CullCounts {
    int input = 0;       // triangles given
    int backfacing = 0;  // dropped by facesAway (when backface culling is on)
    int outside = 0;     // dropped by outsideFrustum (when frustum culling is on)
    int clippedAway = 0; // reached clipToFrustum and nothing was left
    int clipped = 0;     // of those drawn, how many clipToFrustum changed
    int screen = 0;      // screen triangles out (each clipped polygon a fan)
};

struct Culling {
    bool backface = true;
    bool frustum = true;
};

// The scene's triangles on the screen: culled (Task 36.4), clipped (Task 36.5), divided by w
// and mapped to pixels and window depth.
std::vector<ScreenTriangle> toScreen(const Triangles& scene, const cg::Camera& camera, int width,
                                     int height, Culling culling = {},
                                     CullCounts* counts = nullptr);

// Draws the scene with the depth buffer (Task 36.2) in the order given, n x n samples a pixel.
SampleBuffer renderDepthBuffer(const Triangles& scene, const cg::Camera& camera, int width,
                               int height, int n, Encoding e, Culling culling = {});

// Draws the triangles in the order given with no depth test (the list-priority algorithms).
SampleBuffer renderInOrder(const Triangles& ordered, const cg::Camera& camera, int width,
                           int height, int n, Culling culling = {});

// The picture of a buffer: resolve (Task 36.3) as an image.
cg::Image picture(const SampleBuffer& buffer);

// The z-fighting scene: two trapezoids that cover the same screen rectangle, the far one the
// near one scaled by (1 + gap) about the eye, so that at every pixel the far surface is
// `gap` (relative) behind the near one along the same ray. Eye at the origin looking down -z,
// near plane 1, far plane `ratio`, distances from 0.02 to 0.5 of the far plane across the
// rectangle. The far one (id 1, red) is drawn first, then the near one (id 0, green).
inline constexpr double kZFightGap = 1e-3;
struct ZFightScene {
    cg::Camera camera;
    Triangles triangles; // far trapezoid first (2 triangles), then the near one
};
ZFightScene zFightScene(double ratio, double gap = kZFightGap);

// The fraction of samples covered by the two surfaces where the farther one won.
double zFightingFraction(const SampleBuffer& buffer);

// Reads a scene file: one triangle a line, "ax ay az bx by bz cx cy cz r g b" (world units,
// counter-clockwise from the front, linear RGB in [0, 1]); '#' starts a comment. Throws
// cg::InputError naming the file and line.
Triangles readScene(const std::string& path);

} // namespace visibility

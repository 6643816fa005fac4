// Lab 15: a ray caster and a rasterizer (Chapter 15). Your file: tasks 15.1-15.8.
// The ray caster (§15.4): eye rays, ray-triangle intersection, shading, shadow rays.
// The rasterizer (§15.6): edge functions with a fill rule, clipping, the depth buffer,
// perspective-correct interpolation. renderer.cpp calls these; read it, do not edit it.
#include "raycast_raster.h"

#include <cg/todo.h>

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <glm/mat4x4.hpp>
#include <numbers>

namespace lab15 {

// Task 15.1: eye rays (§15.4.1). Map (x, y) to the view window at distance 1 in front of the
// camera (camera space: looking down -z, y up, so image y is flipped), then to world space.
Ray<double> eyeRay(const cg::Camera& camera, int width, int height, double x, double y) {
    CG_TODO("Task 15.1: the eye ray through image point (x, y)");
}

// Task 15.2: ray-triangle (§15.4.3) made watertight, beyond the book: Woop, Benthin, Wald 2013.
// Shear and translate so the ray runs from the origin along +z; the triangle's 2D edge
// functions at the origin then decide the hit, evaluated the same way for a shared edge from
// either triangle, so no ray slips between two triangles.
template <typename Real>
std::optional<TriangleHit<Real>> intersectTriangle(const Ray<Real>& ray,
                                                   const glm::vec<3, Real>& p0,
                                                   const glm::vec<3, Real>& p1,
                                                   const glm::vec<3, Real>& p2) {
    CG_TODO("Task 15.2: watertight ray-triangle intersection");
}
template std::optional<TriangleHit<float>> intersectTriangle(const Ray<float>&,
                                                             const glm::vec3&, const glm::vec3&,
                                                             const glm::vec3&);
template std::optional<TriangleHit<double>> intersectTriangle(const Ray<double>&,
                                                              const glm::dvec3&,
                                                              const glm::dvec3&,
                                                              const glm::dvec3&);

// Task 15.3: a point light's contribution (§15.4.5-15.4.7). Irradiance from a point source of
// power Phi at distance r is Phi / (4 pi r^2) times cos(theta_i), zero when the light is below
// the surface; the BSDF is Lambertian (rho_d / pi) plus normalized Blinn-Phong
// (rho_s (s + 8) / (8 pi) cos(theta_h)^s).
glm::vec3 shadePointLight(const cg::PointLight& light, const cg::Material& material,
                          const glm::dvec3& point, const glm::dvec3& normal,
                          const glm::dvec3& toEye) {
    CG_TODO("Task 15.3: Lambertian + Blinn-Phong radiance from one point light");
}

// Task 15.4: the shadow-ray origin (§15.4.8). The hit point carries a rounding error that
// grows with its distance from the origin, so the offset along the normal does too; 1e-9 of
// the largest coordinate is about 2^22 units in the last place of a double, far above that
// error and far below any feature of a scene.
glm::dvec3 shadowRayOrigin(const glm::dvec3& point, const glm::dvec3& normal) {
    CG_TODO("Task 15.4: a shadow-ray origin offset off the surface");
}

// Task 15.5: edge functions on a fixed-point grid (Pineda 1988; not in the book): exact, so
// two triangles sharing an edge compute exactly opposite values along it.
int64_t edgeFunction(FixedPoint a, FixedPoint b, FixedPoint p) {
    CG_TODO("Task 15.5: the edge function of a -> b at p");
}

// Task 15.5: with y down and edge functions positive inside, a top edge runs exactly
// horizontally to the right, and a left edge runs upwards.
bool isTopLeft(FixedPoint a, FixedPoint b) {
    CG_TODO("Task 15.5: the top-left fill rule");
}

// Task 15.6: clipping against one plane in homogeneous coordinates (§15.6.3). Each edge that
// crosses the plane is cut where the signed distance d = dot(plane, position) is zero; the
// weights are cut at the same parameter, which is linear in clip space.
std::vector<ClipVertex> clipToPlane(const std::vector<ClipVertex>& polygon,
                                    const glm::dvec4& plane) {
    CG_TODO("Task 15.6: clip a polygon against one plane");
}

// Task 15.7: the rasterizer's loops, swapped (§15.6.1), with the depth test: first over every
// pixel of the image, then over the bounding box only (§15.6.2). Edge functions step by
// constants along a row, so the bounding box's inner loop is three integer additions and a
// depth comparison.
void rasterizeTriangle(const std::array<ScreenVertex, 3>& triangle, int32_t id,
                       FrameBuffers& buffers, PixelLoop loop) {
    CG_TODO("Task 15.7: edge functions and the depth test, over every pixel or the bounding box");
}

// Task 15.8: perspective-correct interpolation (§15.6.4). Screen-space barycentrics are exact
// for z / w but not for attributes; attributes divided by w interpolate linearly, so
// interpolate weights / w and 1 / w, then divide.
glm::dvec3 perspectiveCorrectWeights(const std::array<ScreenVertex, 3>& t, const glm::dvec2& p) {
    CG_TODO("Task 15.8: perspective-correct weights at p");
}

} // namespace lab15

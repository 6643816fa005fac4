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
    const double h = camera.viewWindowHeight(); // at distance 1
    const double w = h * width / height;
    const glm::dvec3 onWindow{(x / width - 0.5) * w, (0.5 - y / height) * h, -1.0};
    const glm::dmat4 toWorld = camera.cameraToWorld();
    return {camera.position, glm::dvec3(toWorld * glm::dvec4(onWindow, 0.0))};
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
    using V = glm::vec<3, Real>;
    const V& d = ray.direction;
    // The axis of d's largest magnitude becomes z; swapping x and y keeps the winding.
    int kz = 0;
    if (std::abs(d.y) > std::abs(d[kz])) kz = 1;
    if (std::abs(d.z) > std::abs(d[kz])) kz = 2;
    if (d[kz] == Real(0)) return std::nullopt; // a zero direction
    int kx = (kz + 1) % 3, ky = (kx + 1) % 3;
    if (d[kz] < 0) std::swap(kx, ky);
    const Real sx = d[kx] / d[kz], sy = d[ky] / d[kz], sz = Real(1) / d[kz];

    const V a = p0 - ray.origin, b = p1 - ray.origin, c = p2 - ray.origin;
    const Real ax = a[kx] - sx * a[kz], ay = a[ky] - sy * a[kz];
    const Real bx = b[kx] - sx * b[kz], by = b[ky] - sy * b[kz];
    const Real cx = c[kx] - sx * c[kz], cy = c[ky] - sy * c[kz];

    // Edge functions at the origin, one per edge, computed identically for both triangles.
    Real u = cx * by - cy * bx; // edge p1 -> p2, weight of p0
    Real v = ax * cy - ay * cx; // edge p2 -> p0, weight of p1
    Real w = bx * ay - by * ax; // edge p0 -> p1, weight of p2
    if (u == 0 || v == 0 || w == 0) { // on an edge to working precision: decide in long double
        using L = long double;
        u = Real(L(cx) * L(by) - L(cy) * L(bx));
        v = Real(L(ax) * L(cy) - L(ay) * L(cx));
        w = Real(L(bx) * L(ay) - L(by) * L(ax));
    }
    if ((u < 0 || v < 0 || w < 0) && (u > 0 || v > 0 || w > 0)) return std::nullopt; // outside
    const Real det = u + v + w;
    if (det == 0) return std::nullopt; // seen edge-on, or zero area

    const Real az = sz * a[kz], bz = sz * b[kz], cz = sz * c[kz];
    const Real t = (u * az + v * bz + w * cz) / det;
    if (!(t > 0)) return std::nullopt; // behind the origin (or NaN)
    return TriangleHit<Real>{t, v / det, w / det};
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
    const glm::dvec3 offset = light.position - point;
    const double r2 = glm::dot(offset, offset);
    const glm::dvec3 toLight = offset / std::sqrt(r2);
    const double cosIn = glm::dot(normal, toLight);
    if (cosIn <= 0.0) return glm::vec3(0.0f); // the light is behind the surface
    const double pi = std::numbers::pi;
    const glm::dvec3 E = glm::dvec3(light.powerWatts) * (cosIn / (4.0 * pi * r2));
    const glm::dvec3 halfway = glm::normalize(toLight + toEye);
    const double cosH = std::max(0.0, glm::dot(normal, halfway));
    const double s = material.shininess;
    const glm::dvec3 f = glm::dvec3(material.diffuse) / pi +
                         glm::dvec3(material.glossy) * ((s + 8.0) / (8.0 * pi) * std::pow(cosH, s));
    return glm::vec3(f * E);
}

// Task 15.4: the shadow-ray origin (§15.4.8). The hit point carries a rounding error that
// grows with its distance from the origin, so the offset along the normal does too; 1e-9 of
// the largest coordinate is about 2^22 units in the last place of a double, far above that
// error and far below any feature of a scene.
glm::dvec3 shadowRayOrigin(const glm::dvec3& point, const glm::dvec3& normal) {
    const double scale =
        std::max({std::abs(point.x), std::abs(point.y), std::abs(point.z), 1e-3});
    return point + normal * (1e-9 * scale);
}

// Task 15.5: edge functions on a fixed-point grid (Pineda 1988; not in the book): exact, so
// two triangles sharing an edge compute exactly opposite values along it.
int64_t edgeFunction(FixedPoint a, FixedPoint b, FixedPoint p) {
    return (b.x - a.x) * (p.y - a.y) - (b.y - a.y) * (p.x - a.x);
}

// Task 15.5: with y down and edge functions positive inside, a top edge runs exactly
// horizontally to the right, and a left edge runs upwards.
bool isTopLeft(FixedPoint a, FixedPoint b) {
    const int64_t dx = b.x - a.x, dy = b.y - a.y;
    return (dy == 0 && dx > 0) || dy < 0;
}

// Task 15.6: clipping against one plane in homogeneous coordinates (§15.6.3). Each edge that
// crosses the plane is cut where the signed distance d = dot(plane, position) is zero; the
// weights are cut at the same parameter, which is linear in clip space.
std::vector<ClipVertex> clipToPlane(const std::vector<ClipVertex>& polygon,
                                    const glm::dvec4& plane) {
    std::vector<ClipVertex> out;
    const size_t n = polygon.size();
    for (size_t i = 0; i < n; ++i) {
        const ClipVertex& a = polygon[i];
        const ClipVertex& b = polygon[(i + 1) % n];
        const double da = glm::dot(plane, a.position), db = glm::dot(plane, b.position);
        if (da >= 0.0) out.push_back(a);
        if ((da >= 0.0) != (db >= 0.0)) { // the edge crosses the plane
            const double t = da / (da - db);
            out.push_back({a.position + t * (b.position - a.position),
                           a.weights + t * (b.weights - a.weights)});
        }
    }
    return out;
}

// Task 15.7: the rasterizer's loops, swapped (§15.6.1), with the depth test: first over every
// pixel of the image, then over the bounding box only (§15.6.2). Edge functions step by
// constants along a row, so the bounding box's inner loop is three integer additions and a
// depth comparison.
void rasterizeTriangle(const std::array<ScreenVertex, 3>& triangle, int32_t id,
                       FrameBuffers& buffers, PixelLoop loop) {
    FixedPoint v[3] = {toFixedPoint(triangle[0].position), toFixedPoint(triangle[1].position),
                       toFixedPoint(triangle[2].position)};
    double z[3] = {triangle[0].depth, triangle[1].depth, triangle[2].depth};
    int64_t area = edgeFunction(v[0], v[1], v[2]);
    if (area == 0) return; // zero area covers nothing
    if (area < 0) {        // make the edge functions positive inside
        std::swap(v[1], v[2]);
        std::swap(z[1], z[2]);
        area = -area;
    }
    const int64_t one = int64_t(1) << kSubpixelBits, half = one / 2;
    // Edge k runs from v[e[k][0]] to v[e[k][1]], opposite vertex k.
    const int e[3][2] = {{1, 2}, {2, 0}, {0, 1}};
    if (loop == PixelLoop::EveryPixel) { // the rule as stated, at each centre (i + 1/2, j + 1/2)
        for (int y = 0; y < buffers.height; ++y)
            for (int x = 0; x < buffers.width; ++x) {
                const FixedPoint c{int64_t(x) * one + half, int64_t(y) * one + half};
                bool inside = true;
                double zSum = 0.0; // the edge functions are the weights, times the area
                for (int k = 0; k < 3; ++k) {
                    const FixedPoint a = v[e[k][0]], b = v[e[k][1]];
                    const int64_t w = edgeFunction(a, b, c);
                    inside = inside && (w > 0 || (w == 0 && isTopLeft(a, b)));
                    zSum += double(w) * z[k];
                }
                if (!inside) continue;
                const size_t pixel = size_t(y) * size_t(buffers.width) + size_t(x);
                const float depth = float(zSum / double(area));
                if (depth < buffers.depth[pixel]) {
                    buffers.depth[pixel] = depth;
                    buffers.triangle[pixel] = id;
                }
            }
        return;
    }
    // Bounding box of pixel indices whose centres (i + 1/2) can lie inside, clamped to the image.
    auto lo = [&](int64_t a, int64_t b, int64_t c) { return std::min({a, b, c}); };
    auto hi = [&](int64_t a, int64_t b, int64_t c) { return std::max({a, b, c}); };
    const int x0 = int(std::max<int64_t>(0, (lo(v[0].x, v[1].x, v[2].x) - half + one - 1) >> kSubpixelBits));
    const int y0 = int(std::max<int64_t>(0, (lo(v[0].y, v[1].y, v[2].y) - half + one - 1) >> kSubpixelBits));
    const int x1 = int(std::min<int64_t>(buffers.width - 1, (hi(v[0].x, v[1].x, v[2].x) - half) >> kSubpixelBits));
    const int y1 = int(std::min<int64_t>(buffers.height - 1, (hi(v[0].y, v[1].y, v[2].y) - half) >> kSubpixelBits));
    if (x0 > x1 || y0 > y1) return;

    // The fill rule's bias moves the zero of an edge that is not top-left inside.
    int64_t rowStart[3], stepX[3], stepY[3];
    const FixedPoint start{int64_t(x0) * one + half, int64_t(y0) * one + half};
    for (int k = 0; k < 3; ++k) {
        const FixedPoint a = v[e[k][0]], b = v[e[k][1]];
        rowStart[k] = edgeFunction(a, b, start) - (isTopLeft(a, b) ? 0 : 1);
        stepX[k] = -(b.y - a.y) * one;
        stepY[k] = (b.x - a.x) * one;
    }
    // Depth is affine in screen space: z = z0 + dz/dx x + dz/dy y, from the weights at start.
    const double inv = 1.0 / double(area);
    const double zStart = (double(rowStart[0] + !isTopLeft(v[1], v[2])) * z[0] +
                           double(rowStart[1] + !isTopLeft(v[2], v[0])) * z[1] +
                           double(rowStart[2] + !isTopLeft(v[0], v[1])) * z[2]) * inv;
    const double dzdx = (double(stepX[0]) * z[0] + double(stepX[1]) * z[1] + double(stepX[2]) * z[2]) * inv;
    const double dzdy = (double(stepY[0]) * z[0] + double(stepY[1]) * z[1] + double(stepY[2]) * z[2]) * inv;

    for (int y = y0; y <= y1; ++y) {
        int64_t w0 = rowStart[0], w1 = rowStart[1], w2 = rowStart[2];
        const double zRow = zStart + (y - y0) * dzdy;
        const size_t row = size_t(y) * size_t(buffers.width);
        for (int x = x0; x <= x1; ++x) {
            if ((w0 | w1 | w2) >= 0) { // all three >= 0: inside by the fill rule
                const float depth = float(zRow + (x - x0) * dzdx);
                if (depth < buffers.depth[row + x]) {
                    buffers.depth[row + x] = depth;
                    buffers.triangle[row + x] = id;
                }
            }
            w0 += stepX[0];
            w1 += stepX[1];
            w2 += stepX[2];
        }
        for (int k = 0; k < 3; ++k) rowStart[k] += stepY[k];
    }
}

// Task 15.8: perspective-correct interpolation (§15.6.4). Screen-space barycentrics are exact
// for z / w but not for attributes; attributes divided by w interpolate linearly, so
// interpolate weights / w and 1 / w, then divide.
glm::dvec3 perspectiveCorrectWeights(const std::array<ScreenVertex, 3>& t, const glm::dvec2& p) {
    auto edge = [](glm::dvec2 a, glm::dvec2 b, glm::dvec2 q) {
        return (b.x - a.x) * (q.y - a.y) - (b.y - a.y) * (q.x - a.x);
    };
    const double area = edge(t[0].position, t[1].position, t[2].position);
    const double l0 = edge(t[1].position, t[2].position, p) / area;
    const double l1 = edge(t[2].position, t[0].position, p) / area;
    const double l2 = 1.0 - l0 - l1;
    const glm::dvec3 overW = l0 * t[0].invW * t[0].weights + l1 * t[1].invW * t[1].weights +
                             l2 * t[2].invW * t[2].weights;
    const double invW = l0 * t[0].invW + l1 * t[1].invW + l2 * t[2].invW;
    return overW / invW;
}

} // namespace lab15

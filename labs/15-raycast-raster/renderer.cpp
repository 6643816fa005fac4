#include "renderer.h"

#include <cg/progress.h>
#include <glm/geometric.hpp>
#include <glm/mat4x4.hpp>

namespace lab15 {
namespace {

constexpr int kTile = 16; // pixels; tiles never depend on the thread count

glm::dvec3 at(const cg::Triangle& t, const glm::dvec3& w) {
    return w.x * t.p[0] + w.y * t.p[1] + w.z * t.p[2];
}

glm::dvec3 faceNormal(const cg::Triangle& t) {
    return glm::normalize(glm::cross(t.p[1] - t.p[0], t.p[2] - t.p[0]));
}

} // namespace

int tileCount(const RenderOptions& o) {
    return ((o.width + kTile - 1) / kTile) * ((o.height + kTile - 1) / kTile);
}

std::optional<SceneHit> closestHit(const cg::Scene& scene, const Ray<double>& ray) {
    std::optional<SceneHit> best;
    for (size_t i = 0; i < scene.triangles.size(); ++i) {
        const cg::Triangle& tri = scene.triangles[i];
        if (auto h = intersectTriangle(ray, tri.p[0], tri.p[1], tri.p[2]))
            if (!best || h->t < best->t)
                best = SceneHit{int(i), h->t, {1.0 - h->b1 - h->b2, h->b1, h->b2}};
    }
    return best;
}

bool occluded(const cg::Scene& scene, const glm::dvec3& from, const glm::dvec3& to) {
    const Ray<double> ray{from, to - from}; // t = 1 at the light
    for (const cg::Triangle& tri : scene.triangles)
        if (auto h = intersectTriangle(ray, tri.p[0], tri.p[1], tri.p[2]))
            if (h->t < 1.0)
                return true;
    return false;
}

glm::vec3 shadePoint(const cg::Scene& scene, int triangle, const glm::dvec3& weights,
                     const glm::dvec3& eye, bool shadows) {
    const cg::Triangle& tri = scene.triangles[size_t(triangle)];
    const cg::Material& material = scene.materials[size_t(tri.material)];
    const glm::dvec3 point = at(tri, weights);
    const glm::dvec3 toEye = glm::normalize(eye - point);
    // Two-sided: both normals turned to the side the eye sees.
    glm::dvec3 geometric = faceNormal(tri);
    if (glm::dot(geometric, toEye) < 0.0)
        geometric = -geometric;
    glm::dvec3 shading = glm::normalize(weights.x * tri.n[0] + weights.y * tri.n[1] +
                                        weights.z * tri.n[2]);
    if (glm::dot(shading, geometric) < 0.0)
        shading = -shading;
    glm::vec3 radiance(0.0f);
    for (const cg::PointLight& light : scene.lights) {
        if (glm::dot(light.position - point, geometric) <= 0.0)
            continue; // the light is behind the face
        if (shadows && occluded(scene, shadowRayOrigin(point, geometric), light.position))
            continue;
        radiance += shadePointLight(light, material, point, shading, toEye);
    }
    return radiance;
}

cg::Image renderRaycast(const cg::Scene& scene, const RenderOptions& o) {
    cg::Image image(o.width, o.height, 3, 0.0f);
    cg::Progress progress("ray casting", tileCount(o), o.quiet);
    cg::parallelTiles(o.width, o.height, kTile, [&](const cg::Tile& tile) {
        for (int y = tile.y0; y < tile.y1; ++y)
            for (int x = tile.x0; x < tile.x1; ++x) {
                const Ray<double> ray = eyeRay(scene.camera, o.width, o.height, x + 0.5, y + 0.5);
                const auto hit = closestHit(scene, ray);
                image.setRgb(x, y, hit ? shadePoint(scene, hit->triangle, hit->weights,
                                                    scene.camera.position, o.shadows)
                                       : scene.background);
            }
        if (o.tileDone)
            o.tileDone(image, tile);
    }, &progress);
    return image;
}

std::vector<ScreenTriangle> projectToScreen(const cg::Scene& scene, int width, int height) {
    const glm::dmat4 toClip =
        scene.camera.cameraToClip(double(width) / height) * scene.camera.worldToCamera();
    // The near plane, then a guard band |x|, |y| <= 64 w: 64 times the view window.
    const double g = 64.0;
    const glm::dvec4 planes[] = {{0, 0, 1, 1}, {-1, 0, 0, g}, {1, 0, 0, g},
                                 {0, -1, 0, g}, {0, 1, 0, g}};
    std::vector<ScreenTriangle> out;
    for (size_t i = 0; i < scene.triangles.size(); ++i) {
        const cg::Triangle& tri = scene.triangles[i];
        std::vector<ClipVertex> polygon;
        for (int k = 0; k < 3; ++k)
            polygon.push_back({toClip * glm::dvec4(tri.p[k], 1.0),
                               glm::dvec3(k == 0, k == 1, k == 2)});
        for (const glm::dvec4& plane : planes)
            if (!polygon.empty())
                polygon = clipToPlane(polygon, plane);
        if (polygon.size() < 3)
            continue;
        std::vector<ScreenVertex> screen;
        for (const ClipVertex& c : polygon) {
            const double invW = 1.0 / c.position.w;
            const glm::dvec3 ndc = glm::dvec3(c.position) * invW;
            screen.push_back({{(ndc.x + 1.0) * 0.5 * width, (1.0 - ndc.y) * 0.5 * height},
                              ndc.z, invW, c.weights}); // y flipped here, once
        }
        for (size_t k = 1; k + 1 < screen.size(); ++k)
            out.push_back({{screen[0], screen[k], screen[k + 1]}, int(i)});
    }
    return out;
}

void rasterizeAll(const std::vector<ScreenTriangle>& triangles, FrameBuffers& buffers,
                  PixelLoop loop) {
    for (size_t i = 0; i < triangles.size(); ++i)
        rasterizeTriangle(triangles[i].vertices, int32_t(i), buffers, loop);
}

cg::Image renderRaster(const cg::Scene& scene, const RenderOptions& o) {
    const std::vector<ScreenTriangle> triangles = projectToScreen(scene, o.width, o.height);
    FrameBuffers buffers(o.width, o.height);
    rasterizeAll(triangles, buffers);
    // Shading afterwards, once per pixel (deferred): the same shadePoint as the ray caster.
    cg::Image image(o.width, o.height, 3, 0.0f);
    cg::Progress progress("rasterizing", tileCount(o), o.quiet);
    cg::parallelTiles(o.width, o.height, kTile, [&](const cg::Tile& tile) {
        for (int y = tile.y0; y < tile.y1; ++y)
            for (int x = tile.x0; x < tile.x1; ++x) {
                const int32_t id = buffers.triangle[size_t(y) * size_t(o.width) + size_t(x)];
                if (id < 0) {
                    image.setRgb(x, y, scene.background);
                    continue;
                }
                const ScreenTriangle& st = triangles[size_t(id)];
                const glm::dvec3 w = perspectiveCorrectWeights(st.vertices, {x + 0.5, y + 0.5});
                image.setRgb(x, y, shadePoint(scene, st.sceneTriangle, w,
                                              scene.camera.position, o.shadows));
            }
        if (o.tileDone)
            o.tileDone(image, tile);
    }, &progress);
    return image;
}

} // namespace lab15

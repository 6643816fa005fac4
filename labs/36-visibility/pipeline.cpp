// Lab 36-visibility (given): the pipeline around your functions (pipeline.h).
#include "pipeline.h"

#include "cg/error.h"

#include <glm/mat4x4.hpp>
#include <glm/trigonometric.hpp>

#include <cmath>
#include <fstream>
#include <sstream>

namespace visibility {

SampleBuffer clearedBuffer(int width, int height, int n, Encoding e, glm::vec3 background) {
    SampleBuffer b;
    b.width = width;
    b.height = height;
    b.n = n;
    b.encoding = e;
    const std::size_t samples = std::size_t(width) * std::size_t(height) * std::size_t(n * n);
    b.depth.assign(samples, clearDepth(e));
    b.colour.assign(samples, background);
    b.id.assign(samples, -1);
    return b;
}

cg::Camera sceneCamera(double zNear, double zFar) {
    cg::Camera c;
    c.position = {0.0, 0.6, 4.0};
    c.target = {0.0, 0.0, 0.0};
    c.verticalFovDegrees = 45.0;
    c.zNear = zNear;
    c.zFar = zFar;
    return c;
}

glm::dvec3 viewDirection(const cg::Camera& camera) {
    return -glm::dvec3(camera.cameraToWorld()[2]);
}

std::vector<ScreenTriangle> toScreen(const Triangles& scene, const cg::Camera& camera, int width,
                                     int height, Culling culling, CullCounts* counts) {
    CullCounts local;
    CullCounts& k = counts ? *counts : local;
    k = CullCounts{};
    const glm::dmat4 toClip = camera.cameraToClip(double(width) / height) * camera.worldToCamera();
    std::vector<ScreenTriangle> out;
    for (const Triangle& t : scene) {
        ++k.input;
        if (culling.backface && facesAway(t, camera.position)) {
            ++k.backfacing;
            continue;
        }
        const std::array<glm::dvec4, 3> clip = {toClip * glm::dvec4(t.a, 1.0),
                                                toClip * glm::dvec4(t.b, 1.0),
                                                toClip * glm::dvec4(t.c, 1.0)};
        if (culling.frustum && outsideFrustum(clip)) {
            ++k.outside;
            continue;
        }
        const std::vector<glm::dvec4> polygon = clipToFrustum(clip);
        if (polygon.size() < 3) {
            ++k.clippedAway;
            continue;
        }
        if (polygon.size() != 3 || polygon[0] != clip[0] || polygon[1] != clip[1] ||
            polygon[2] != clip[2])
            ++k.clipped;
        // Divided by w (positive inside the frustum), then NDC [-1, 1] to pixels (y down) and
        // to window depth [0, 1].
        std::vector<glm::dvec3> screen;
        for (const glm::dvec4& q : polygon) {
            const glm::dvec3 ndc = glm::dvec3(q) / q.w;
            screen.push_back(
                {(ndc.x + 1) * 0.5 * width, (1 - ndc.y) * 0.5 * height, (ndc.z + 1) * 0.5});
        }
        for (std::size_t i = 1; i + 1 < screen.size(); ++i) // a fan from the first corner
            out.push_back({{screen[0], screen[i], screen[i + 1]}, t.colour, t.id});
    }
    k.screen = int(out.size());
    return out;
}

SampleBuffer renderDepthBuffer(const Triangles& scene, const cg::Camera& camera, int width,
                               int height, int n, Encoding e, Culling culling) {
    SampleBuffer b = clearedBuffer(width, height, n, e, kBackground);
    rasterize(toScreen(scene, camera, width, height, culling), b, true);
    return b;
}

SampleBuffer renderInOrder(const Triangles& ordered, const cg::Camera& camera, int width,
                           int height, int n, Culling culling) {
    SampleBuffer b = clearedBuffer(width, height, n, Encoding::Float32, kBackground);
    rasterize(toScreen(ordered, camera, width, height, culling), b, false);
    return b;
}

cg::Image picture(const SampleBuffer& buffer) {
    const std::vector<glm::vec3> pixels = resolve(buffer);
    cg::Image image(buffer.width, buffer.height);
    for (int y = 0; y < buffer.height; ++y)
        for (int x = 0; x < buffer.width; ++x)
            image.setRgb(x, y, pixels[std::size_t(y) * std::size_t(buffer.width) + std::size_t(x)]);
    return image;
}

ZFightScene zFightScene(double ratio, double gap) {
    ZFightScene s;
    s.camera.position = {0.0, 0.0, 0.0};
    s.camera.target = {0.0, 0.0, -1.0};
    s.camera.verticalFovDegrees = 45.0;
    s.camera.zNear = 1.0;
    s.camera.zFar = ratio;
    // Corners at x / distance = +-a and y / distance = +-a: a rectangle on the screen, the
    // bottom edge 0.02 of the far plane away and the top 0.5 (two parallel edges: a plane).
    const double a = 0.9 * std::tan(glm::radians(45.0) / 2), d0 = 0.02 * ratio, d1 = 0.5 * ratio;
    const glm::dvec3 p0(-a * d0, -a * d0, -d0), p1(a * d0, -a * d0, -d0), p2(a * d1, a * d1, -d1),
        p3(-a * d1, a * d1, -d1);
    const double s1 = 1 + gap;
    const glm::vec3 red(0.85f, 0.15f, 0.1f), green(0.1f, 0.6f, 0.2f);
    s.triangles = {{s1 * p0, s1 * p1, s1 * p2, red, 1},
                   {s1 * p0, s1 * p2, s1 * p3, red, 1},
                   {p0, p1, p2, green, 0},
                   {p0, p2, p3, green, 0}};
    return s;
}

double zFightingFraction(const SampleBuffer& buffer) {
    std::size_t far = 0, covered = 0;
    for (int id : buffer.id) {
        covered += (id == 0 || id == 1);
        far += (id == 1);
    }
    return covered ? double(far) / double(covered) : 0.0;
}

Triangles readScene(const std::string& path) {
    std::ifstream in(path);
    if (!in) throw cg::InputError(path + ": cannot open the scene file");
    Triangles scene;
    std::string text;
    for (int line = 1; std::getline(in, text); ++line) {
        if (const auto hash = text.find('#'); hash != std::string::npos) text.erase(hash);
        std::istringstream words(text);
        std::vector<std::string> w;
        for (std::string word; words >> word;)
            w.push_back(word);
        if (w.empty()) continue;
        if (w.size() != 12)
            throw cg::InputError(path, line,
                                 "expected 12 numbers (three corners x y z, then r g b), found " +
                                     std::to_string(w.size()) + " words");
        double v[12];
        for (int i = 0; i < 12; ++i)
            v[i] = cg::finiteNumber(w[std::size_t(i)], path, line, "",
                                    i < 9 ? "a corner's x y z" : "r g b");
        for (int i = 9; i < 12; ++i)
            if (v[i] < 0 || v[i] > 1)
                throw cg::InputError(path, line,
                                     "colour " + w[std::size_t(i)] + " is outside [0, 1] (r g b)");
        Triangle t{{v[0], v[1], v[2]},
                   {v[3], v[4], v[5]},
                   {v[6], v[7], v[8]},
                   glm::vec3(float(v[9]), float(v[10]), float(v[11])),
                   int(scene.size())};
        scene.push_back(t);
    }
    if (scene.empty()) throw cg::InputError(path + ": no triangles in the scene file");
    return scene;
}

} // namespace visibility

// Lab 01-first-light (given): the scene, its two pictures, the lamp's spectrum, 8-bit codes.
#include "table.h"

#include "cg/eye_ray.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace light {

cg::Camera TableScene::camera() const {
    cg::Camera c;
    c.position = {0.0, 1.2, 1.6}; // m: 2 m from the point under the lamp
    c.target = {0.0, 0.0, -0.3};
    c.verticalFovDegrees = 60;
    return c;
}

double whiteRadiance(const TableScene& scene) {
    const double h = std::max(scene.lampHeightM, kMinDistanceM);
    return scene.lampPowerW / (4 * std::numbers::pi * h * h) / std::numbers::pi;
}

namespace {

// Where pixel (x, y)'s eye ray meets the table (y = 0) inside its square; false if it misses.
bool tablePoint(const TableScene& scene, const cg::Camera& camera, int width, int height, int x,
                int y, glm::dvec3& pointM) {
    const cg::EyeRay ray = cg::eyeRayThrough(camera, width, height, x + 0.5, y + 0.5);
    if (ray.direction.y >= 0) return false;
    const double t = -ray.origin.y / ray.direction.y;
    pointM = ray.origin + t * ray.direction;
    pointM.y = 0;
    return std::fabs(pointM.x) <= scene.tableHalfSizeM &&
           std::fabs(pointM.z) <= scene.tableHalfSizeM;
}

template <typename Shade>
cg::Image render(const TableScene& scene, int width, int height, Shade shade) {
    const cg::Camera camera = scene.camera();
    cg::Image image(width, height);
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) {
            glm::dvec3 p;
            const double v = tablePoint(scene, camera, width, height, x, y, p) ? shade(p) : 0.0;
            image.setRgb(x, y, glm::vec3(float(v)));
        }
    return image;
}

const glm::dvec3 kUp{0.0, 1.0, 0.0}; // the table's normal

} // namespace

cg::Image renderPhysical(const TableScene& scene, int width, int height) {
    const double white = whiteRadiance(scene);
    return render(scene, width, height, [&](const glm::dvec3& p) {
        return lambertianRadiance(irradiance(scene.lampPowerW, scene.lampM(), p, kUp),
                                  scene.albedo) /
               white;
    });
}

cg::Image renderConventional(const TableScene& scene, int width, int height) {
    // Scaled so that both pictures agree under the lamp: there the physical value is the albedo.
    const glm::dvec3 under{0.0, 0.0, 0.0};
    const double atUnder = conventionalShade(scene.attenuation, scene.lampM(), under, kUp, 1.0);
    return render(scene, width, height, [&](const glm::dvec3& p) {
        return conventionalShade(scene.attenuation, scene.lampM(), p, kUp, scene.albedo) / atUnder;
    });
}

cg::Spectrum lampSpectrum(double powerW) {
    cg::Spectrum a = cg::cieA(cg::wavelengthGrid(360, 830, 1));
    const double scale = powerW / cg::integrate(a);
    for (double& v : a.values)
        v *= scale;
    return a;
}

namespace {
double through(double value, cg::Image (*f)(const cg::Image&)) {
    cg::Image one(1, 1, 3, float(value));
    return f(one).data[0];
}
} // namespace

int linearCode8(double value) {
    return int(std::lround(255 * std::clamp(value, 0.0, 1.0)));
}
int srgbCode8(double value) {
    return int(std::lround(
        255 * std::clamp(through(std::clamp(value, 0.0, 1.0), cg::encodeSrgb), 0.0, 1.0)));
}
double linearDecode8(int code) {
    return std::clamp(code, 0, 255) / 255.0;
}
double srgbDecode8(int code) {
    return through(std::clamp(code, 0, 255) / 255.0, cg::decodeSrgb);
}

} // namespace light

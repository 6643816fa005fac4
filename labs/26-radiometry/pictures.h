// Lab 26-radiometry: the pictures, made through your functions (given: read it, don't edit it).
// The driver writes them and the Images tests compare them with the references, so both make
// exactly these.
#pragma once
#include "cg/canvas.h"
#include "cg/image.h"
#include "cg/rng.h"
#include "cg/stats.h"
#include "radiometry.h"
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

namespace rad {

constexpr float kPicturePixelsPerMm = 4.0f;

// The receiving plane's square [-2h, 2h]^2 seen from above, one pixel per point of it; a
// pixel's grey is the irradiance there over pi L (the fraction of the whole hemisphere's
// irradiance that the disk gives: 1 under an infinite light), so 0 is black and 1 white.
inline glm::dvec3 receiverPoint(const DiskLight& light, int x, int y, int size) {
    const double half = 2.0 * light.heightM; // m
    return {-half + 2.0 * half * (x + 0.5) / size, half - 2.0 * half * (y + 0.5) / size, 0.0};
}

// The closed form of Task 26.2 at every pixel.
inline cg::Image analyticIrradianceMap(const DiskLight& light, int size) {
    cg::Image image(size, size);
    for (int y = 0; y < size; ++y)
        for (int x = 0; x < size; ++x) {
            const glm::dvec3 p = receiverPoint(light, x, y, size);
            const double e = diskIrradiance(light, std::hypot(p.x, p.y)); // W/m^2
            image.setRgb(x, y, glm::vec3(float(e / (M_PI * light.radiance))));
        }
    return image;
}

// Task 26.3's estimate by area at every pixel, spp samples each from the pixel's own random
// numbers: the mean and the variance of that mean, both over pi L.
inline cg::ImageEstimate monteCarloIrradianceMap(const DiskLight& light, int size, int spp,
                                                 uint64_t seed) {
    cg::ImageEstimate out{cg::Image(size, size), cg::Image(size, size)};
    const double scale = 1.0 / (M_PI * light.radiance);
    for (int y = 0; y < size; ++y)
        for (int x = 0; x < size; ++x) {
            cg::Rng rng = cg::Rng::forPixel(uint32_t(x), uint32_t(y), 0, seed);
            const cg::RunningStats s =
                estimateIrradianceArea(light, receiverPoint(light, x, y, size), spp, rng);
            out.mean.setRgb(x, y, glm::vec3(float(s.mean() * scale)));
            out.variance.setRgb(x, y, glm::vec3(float(s.varianceOfMean() * scale * scale)));
        }
    return out;
}

// The two maps side by side, 4 pixels of white between them.
inline cg::Image sideBySide(const cg::Image& left, const cg::Image& right) {
    cg::Image out(left.width + 4 + right.width, std::max(left.height, right.height), 3, 1.0f);
    for (int y = 0; y < left.height; ++y)
        for (int x = 0; x < left.width; ++x)
            out.setRgb(x, y, left.rgb(x, y));
    for (int y = 0; y < right.height; ++y)
        for (int x = 0; x < right.width; ++x)
            out.setRgb(left.width + 4 + x, y, right.rgb(x, y));
    return out;
}

// Left: the unpolarized reflectance against the angle of incidence, 0 to 90 degrees, from air
// (1.0) into glass (1.5) and from glass into air, Fresnel (dark) and Schlick (light) over each
// other; the glass-to-air curves reach 1 at the critical angle, 41.8 degrees. Right: Schlick
// minus Fresnel, the approximation's error, on a scale of -0.05 to 0.05.
inline cg::Canvas fresnelPicture() {
    const float w = 70.0f, h = 50.0f, margin = 9.0f;
    cg::Canvas c(3 * margin + 2 * w, 2 * margin + h + 4.0f);
    // Linear values: (0.6, 0, 0) shows as a plain red once encoded in sRGB, where (0.55, 0.08, 0)
    // showed as orange.
    const glm::vec3 dark[2] = {{0.0f, 0.19f, 0.45f}, {0.6f, 0.0f, 0.0f}};
    const glm::vec3 light[2] = {{0.45f, 0.65f, 0.95f}, {0.95f, 0.3f, 0.3f}};
    const double eta[2][2] = {{1.0, 1.5}, {1.5, 1.0}};
    const char* titles[2] = {"R: Fresnel (dark), Schlick (light)", "Schlick - Fresnel (+-0.05)"};
    for (int panel = 0; panel < 2; ++panel) {
        const glm::vec2 origin(margin + panel * (w + margin), margin);
        const double lo = panel == 0 ? 0.0 : -0.05, hi = panel == 0 ? 1.0 : 0.05;
        auto at = [&](double degrees, double v) {
            const double clamped = std::clamp(v, lo, hi);
            return origin + glm::vec2(float(degrees / 90.0) * w, float((clamped - lo) / (hi - lo)) * h);
        };
        c.segment(at(0, lo), at(90, lo));
        c.segment(at(0, lo), at(0, hi));
        if (panel == 1) c.segment(at(0, 0), at(90, 0), glm::vec3(0.6f), 0.2f);
        for (int m = 0; m < 2; ++m) {
            std::vector<glm::vec2> fresnelCurve, schlickCurve, errorCurve;
            for (int k = 0; k <= 360; ++k) {
                const double degrees = 90.0 * k / 360;
                const double cosine = std::cos(degrees * M_PI / 180.0);
                const double f = fresnelUnpolarized(cosine, eta[m][0], eta[m][1]);
                const double s = schlick(cosine, eta[m][0], eta[m][1]);
                fresnelCurve.push_back(at(degrees, f));
                schlickCurve.push_back(at(degrees, s));
                errorCurve.push_back(at(degrees, s - f));
            }
            if (panel == 0) {
                c.polygon(schlickCurve, false, false, light[m]);
                c.polygon(fresnelCurve, false, false, dark[m]);
            } else {
                c.polygon(errorCurve, false, false, dark[m]);
            }
        }
        c.label(at(0, hi) + glm::vec2(1.0f, 1.5f), titles[panel], 3.2f);
        c.label(at(0, lo) + glm::vec2(-1.0f, -5.0f), "0", 2.8f);
        c.label(at(90, lo) + glm::vec2(-5.0f, -5.0f), "90", 2.8f);
        c.label(at(45, lo) + glm::vec2(-12.0f, -5.0f), "incidence, degrees", 2.8f);
    }
    c.label(glm::vec2(margin + 2, 2 * margin + h - 12), "air to glass (blue)", 2.8f, dark[0]);
    c.label(glm::vec2(margin + 2, 2 * margin + h - 16), "glass to air (red)", 2.8f, dark[1]);
    return c;
}

} // namespace rad

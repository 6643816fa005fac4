// Scenes and statistics shared by lab 32's tests.
#pragma once
#include "path_tracer.h"

#include <algorithm>
#include <cg/scene.h>
#include <cg/stats.h>
#include <cg/testing.h>
#include <cmath>
#include <cstdlib>
#include <string>
#include <vector>

namespace lab32::testing {

// Every seed of these tests, moved by CG_CALIBRATION_SEED (tools/labs calibrate): the
// instructor's check that the thresholds hold at other seeds too, and catch every mutant there.
inline uint64_t seeded(uint64_t seed) {
    static const uint64_t shift = [] {
        const char* v = std::getenv("CG_CALIBRATION_SEED");
        return v ? std::strtoull(v, nullptr, 10) : 0ull;
    }();
    return seed + 1000003ull * shift;
}

inline cg::Scene cornellBox() {
    return cg::loadScene(std::string(CG_LAB_DATA_DIR) + "/scene.json", labSceneFeatures());
}

// The white furnace (Task 32.6 of the handout): the inside of a closed cube whose every wall
// reflects a fraction `albedo` diffusely and emits radiance `emission`. Radiance is the same
// everywhere and in every direction, L = Le + a L, so L = Le / (1 - a) at every pixel.
inline cg::Scene furnace(glm::vec3 albedo, glm::vec3 emission) {
    cg::Scene s;
    s.materials.push_back(cg::Material{"wall", albedo, glm::vec3(0.0f), 1.0f, emission});
    s.triangles = cg::loadObj(std::string(CG_LAB_DATA_DIR) + "/inside-cube.obj", 0);
    s.camera.position = {0.2, -0.1, 0.3};
    s.camera.target = {-0.5, 0.2, -1.0};
    s.camera.verticalFovDegrees = 70;
    return s;
}

// One channel's mean over all pixels, with its variance (pixels are independent estimates;
// the channels of one pixel are not, as they come from the same paths, so each channel is
// tested on its own).
struct ImageMean {
    double mean = 0.0, variance = 0.0;
    double z(double exact) const { return (mean - exact) / std::sqrt(variance); }
};
inline ImageMean imageMean(const cg::ImageEstimate& e, int channel) {
    ImageMean m;
    const double n = double(e.mean.width) * e.mean.height;
    for (size_t i = size_t(channel); i < e.mean.data.size(); i += 3) {
        m.mean += e.mean.data[i];
        m.variance += e.variance.data[i];
    }
    m.mean /= n;
    m.variance /= n * n;
    return m;
}

// The pixels at least one pixel away from any that sees the lamp (reference radiance above 1
// in some channel): where the lamp's edge crosses a pixel, that pixel's noise comes from its
// area alone, large and alike for every estimator.
inline std::vector<bool> awayFromLamp(const cg::Image& ref) {
    std::vector<bool> away(size_t(ref.width) * ref.height, true);
    for (int y = 0; y < ref.height; ++y)
        for (int x = 0; x < ref.width; ++x) {
            const float* p = ref.pixel(x, y);
            if (std::max({p[0], p[1], p[2]}) <= 1.0f) continue;
            for (int dy = -1; dy <= 1; ++dy)
                for (int dx = -1; dx <= 1; ++dx) {
                    const int u = x + dx, v = y + dy;
                    if (u >= 0 && v >= 0 && u < ref.width && v < ref.height)
                        away[size_t(v) * ref.width + u] = false;
                }
        }
    return away;
}

inline cg::ImageEstimate renderScene(const cg::Scene& scene, int size, int spp, uint64_t seed,
                                     Strategy strategy = {}) {
    const Tracer tracer(scene);
    RenderOptions o;
    o.width = o.height = size;
    o.spp = spp;
    o.seed = seeded(seed);
    o.strategy = strategy;
    o.quiet = true;
    return render(tracer, o);
}

// The Cornell box test: 32 x 32 pixels, 32 paths each, against a converged reference of 8192.
inline cg::testing::StatisticalCheck cornellCheck(uint64_t seed = 1) {
    cg::testing::StatisticalCheck c;
    c.spp = 32;
    c.referenceSpp = 8192;
    c.seed = seed; // renderScene moves it (seeded)
    c.tileSize = 8;
    c.zBound = 5.0;
    return c;
}

} // namespace lab32::testing

// Lab 29-light-transport: the pictures, rendered through your tracer (given: read it, don't
// edit it). The driver writes them and the Images tests compare them with converged
// references, so both render exactly these.
#pragma once
#include "cg/camera.h"
#include "cg/eye_ray.h"
#include "cg/image.h"
#include "cg/parallel.h"
#include "cg/progress.h"
#include "cg/rng.h"
#include "cg/stats.h"
#include "light_transport.h"
#include <functional>
#include <string>
#include <vector>

namespace lt {

// The eye, inside the sphere: low on the -y side, looking across at the far wall and up at
// the cap, with a wide lens (100 degrees) so that the cap's rim and the wall below it show.
inline cg::Camera pictureCamera(const SphereScene& s) {
    cg::Camera c;
    c.position = s.radiusM * glm::dvec3(0.0, -0.6, -0.2);
    c.target = s.radiusM * glm::dvec3(0.0, 1.0, 0.35);
    c.up = {0.0, 0.0, 1.0};
    c.verticalFovDegrees = 100.0;
    return c;
}

// The pictures show radiance times this, so that the scenes' brightest walls stay below 1
// (white) in a PNG; the EXR files and the tests use the same scale.
constexpr double kExposure = 0.5;

// What one panel shows of each path: all its light, or the light of one class of paths.
struct PanelSpec {
    TraceOptions options;
    HeckbertMatcher only; // empty: every path's whole radiance (pathRadiance)
};

// Called with the picture so far and a tile just finished in it (for --window's viewer).
using TileDone = std::function<void(const cg::Image& mean, const cg::Tile& tile)>;

// A size x size render of the sphere through pictureCamera: per pixel, spp paths through
// random points of the pixel (two numbers from the pixel's own generator, then the path's),
// the mean of their radiance and the variance of that mean, times kExposure.
inline cg::ImageEstimate renderPanel(const SphereScene& s, const PanelSpec& panel, int size,
                                     int spp, uint64_t seed, cg::Progress* progress = nullptr,
                                     const TileDone& tileDone = nullptr) {
    const cg::Camera camera = pictureCamera(s);
    cg::ImageEstimate out{cg::Image(size, size), cg::Image(size, size)};
    cg::parallelTiles(
        size, size, 16,
        [&](const cg::Tile& t) {
            Path path; // one per tile: its vertices' storage is reused by every path
            for (int y = t.y0; y < t.y1; ++y)
                for (int x = t.x0; x < t.x1; ++x) {
                    cg::RunningStats stats;
                    for (int k = 0; k < spp; ++k) {
                        cg::Rng rng = cg::Rng::forPixel(uint32_t(x), uint32_t(y), uint32_t(k), seed);
                        const double jx = rng.uniformDouble(), jy = rng.uniformDouble();
                        const cg::EyeRay ray =
                            cg::eyeRayThrough(camera, size, size, x + jx, y + jy);
                        tracePath(s, ray.origin, ray.direction, rng, panel.options, path);
                        stats.add(kExposure *
                                  (panel.only ? radianceOfClass(path, panel.only) : pathRadiance(path)));
                    }
                    out.mean.setRgb(x, y, glm::vec3(float(stats.mean())));
                    out.variance.setRgb(x, y, glm::vec3(float(stats.varianceOfMean())));
                }
            if (tileDone) tileDone(out.mean, t);
        },
        progress);
    return out;
}

// Panels side by side, in order, with no gap (each panel's edge is the sphere's wall).
inline cg::ImageEstimate strip(const std::vector<cg::ImageEstimate>& panels) {
    const int w = panels.front().mean.width, h = panels.front().mean.height;
    cg::ImageEstimate out{cg::Image(w * int(panels.size()), h),
                          cg::Image(w * int(panels.size()), h)};
    for (size_t p = 0; p < panels.size(); ++p)
        for (int y = 0; y < h; ++y)
            for (int x = 0; x < w; ++x) {
                out.mean.setRgb(int(p) * w + x, y, panels[p].mean.rgb(x, y));
                out.variance.setRgb(int(p) * w + x, y, panels[p].variance.rgb(x, y));
            }
    return out;
}

// series.png, the series bounce by bounce (§29.7): a Lambertian sphere (rho_d = 0.7) with a
// cap above z = 0.6 R, rendered with at most 0, 1, 2 and 4 bounces (no roulette), then with no
// limit (Russian roulette). The first panel is the emission alone; each later one adds a
// bounce's light, rho^k times the mean emission, evenly over the whole wall.
inline SphereScene seriesScene() {
    SphereScene s;
    s.capZ = 0.6;
    s.diffuseAlbedo = 0.7;
    return s;
}
inline const std::vector<int> kSeriesBounces = {0, 1, 2, 4, -1};

// The number of tiles seriesPicture hands to tileDone.
inline long seriesTiles(int size) {
    return long(kSeriesBounces.size()) * ((size + 15) / 16) * ((size + 15) / 16);
}

// tileDone, if given, sees the whole strip so far and each finished tile's place in it.
inline cg::ImageEstimate seriesPicture(const SphereScene& s, int size, int spp, uint64_t seed,
                                       bool quiet = true, const TileDone& tileDone = nullptr) {
    cg::Progress progress("series.png", seriesTiles(size), quiet);
    cg::Image shown(size * int(kSeriesBounces.size()), size);
    std::vector<cg::ImageEstimate> panels;
    for (size_t k = 0; k < kSeriesBounces.size(); ++k) {
        PanelSpec p;
        p.options.maxBounces = kSeriesBounces[k];
        p.options.roulette = kSeriesBounces[k] < 0;
        const int offset = int(k) * size;
        TileDone intoStrip = nullptr;
        if (tileDone)
            intoStrip = [&](const cg::Image& panel, const cg::Tile& t) {
                for (int y = t.y0; y < t.y1; ++y) // tiles are disjoint: no two threads meet here
                    for (int x = t.x0; x < t.x1; ++x)
                        shown.setRgb(offset + x, y, panel.rgb(x, y));
                tileDone(shown, cg::Tile{offset + t.x0, t.y0, offset + t.x1, t.y1});
            };
        panels.push_back(renderPanel(s, p, size, spp, seed, &progress, intoStrip));
    }
    return strip(panels);
}

// classes.png, light sorted by Heckbert's classes (§29.8): a wall that is part mirror
// (rho_d = 0.45, rho_s = 0.35), with roulette. Panels: all the light, L(D|S)*E; the cap seen
// directly and in the mirror, LS*E; light that scattered only diffusely, LD+E; and light that
// met the mirror somewhere after leaving the cap, L(D|S)*S(D|S)*E... except the eye's own view
// of the cap (the classes overlap: that is what the panels show).
inline SphereScene classesScene() {
    SphereScene s;
    s.capZ = 0.6;
    s.diffuseAlbedo = 0.45;
    s.specularAlbedo = 0.35;
    return s;
}
inline const std::vector<std::string> kClassPatterns = {"L(D|S)*E", "LS*E", "LD+E",
                                                        "L(D|S)*S(D|S)*E"};

inline cg::ImageEstimate classesPicture(const SphereScene& s,
                                        const std::vector<std::string>& patterns, int size,
                                        int spp, uint64_t seed, bool quiet = true) {
    cg::Progress progress("classes.png",
                          long(patterns.size()) * ((size + 15) / 16) * ((size + 15) / 16), quiet);
    std::vector<cg::ImageEstimate> panels;
    for (const std::string& pattern : patterns) {
        PanelSpec p;
        p.only = compileHeckbert(pattern);
        panels.push_back(renderPanel(s, p, size, spp, seed, &progress));
    }
    return strip(panels);
}

} // namespace lt

// The binned renderer around your functions (given). See render.h.
#include "render.h"

#include <algorithm>
#include <cg/parallel.h>
#include <cmath>
#include <numbers>

namespace gpu {

// The shading model of gpu.h: a Lambertian surface whose normal faces the viewer (+z), at
// depth `depth` below the image plane (one pixel of height per unit of depth times 64), lit by
// point lights with inverse-square falloff, and a faint ambient term so unlit parts show.
glm::vec3 shadeSample(const glm::vec3& albedo, int x, int y, float depth,
                      const std::vector<Light>& lights) {
    const glm::vec3 p(float(x) + 0.5f, float(y) + 0.5f, -64.0f * depth);
    glm::vec3 sum(0.05f); // ambient
    for (const Light& light : lights) {
        const glm::vec3 d = light.position - p;
        const float r2 = d.x * d.x + d.y * d.y + d.z * d.z;
        const float cosine = std::max(0.0f, d.z / std::sqrt(r2));
        sum += light.intensity * (cosine / r2);
    }
    return albedo * sum * float(1.0 / std::numbers::pi);
}

std::vector<TriangleSetup> setupAll(const std::vector<ScreenTriangle>& triangles) {
    std::vector<TriangleSetup> setups;
    setups.reserve(triangles.size());
    for (const ScreenTriangle& t : triangles)
        setups.push_back(setupTriangle(t));
    return setups;
}

BinnedFrame rasterizeBinned(const std::vector<TriangleSetup>& setups, int width, int height,
                            int tileSize) {
    BinnedFrame f;
    f.buffers = FrameBuffers(width, height);
    f.bins = binTriangles(setups, width, height, tileSize);
    const long tiles = long(f.bins.tiles.size());
    std::vector<QuadStats> perTile(static_cast<size_t>(tiles));
    // Each tile writes only its own pixels: the threads never share one.
    cg::parallelFor(0, tiles, [&](long t) {
        rasterizeTile(f.bins, int(t), setups, f.buffers, perTile[size_t(t)]);
    });
    for (const QuadStats& s : perTile)
        f.stats += s;
    for (const auto& list : f.bins.tiles)
        f.binEntries += int64_t(list.size());
    return f;
}

namespace {

// Forward shading's hook: shade each fragment as it passes the depth test.
struct ForwardShader : FragmentSink {
    const Scene& scene;
    cg::Image& image;
    int64_t shaded = 0;
    ForwardShader(const Scene& s, cg::Image& i) : scene(s), image(i) {}
    void fragment(int x, int y, int32_t triangle) override {
        const ScreenTriangle& t = scene.triangles[size_t(triangle)];
        image.setRgb(x, y, shadeSample(t.albedo, x, y, t.depth, scene.lights));
        ++shaded;
    }
};

} // namespace

ShadedFrame renderForward(const Scene& scene, int tileSize) {
    ShadedFrame out;
    out.image = cg::Image(scene.width, scene.height, 3, kBackground);
    const std::vector<TriangleSetup> setups = setupAll(scene.triangles);
    const Bins bins = binTriangles(setups, scene.width, scene.height, tileSize);
    FrameBuffers buffers(scene.width, scene.height);
    ForwardShader shader(scene, out.image);
    for (int t = 0; t < int(bins.tiles.size()); ++t)
        rasterizeTile(bins, t, setups, buffers, out.stats, &shader);
    out.shaded = shader.shaded;
    return out;
}

ShadedFrame renderDeferred(const Scene& scene, int tileSize) {
    ShadedFrame out;
    const BinnedFrame f =
        rasterizeBinned(setupAll(scene.triangles), scene.width, scene.height, tileSize);
    out.stats = f.stats;
    GBuffer g;
    g.width = scene.width, g.height = scene.height;
    g.triangle = f.buffers.triangle;
    g.depth = f.buffers.depth;
    g.albedo.assign(g.triangle.size(), glm::vec3(0.0f));
    for (size_t p = 0; p < g.triangle.size(); ++p)
        if (g.triangle[p] >= 0) g.albedo[p] = scene.triangles[size_t(g.triangle[p])].albedo;
    const std::vector<glm::vec3> rgb =
        shadeDeferred(g, scene.lights, glm::vec3(kBackground), out.shaded);
    out.image = cg::Image(scene.width, scene.height, 3);
    for (int y = 0; y < scene.height; ++y)
        for (int x = 0; x < scene.width; ++x)
            out.image.setRgb(x, y, rgb[size_t(y) * size_t(scene.width) + size_t(x)]);
    return out;
}

namespace {

// A colour of its own for each triangle: hues spread by the golden ratio.
glm::vec3 idColour(int32_t id) {
    const double h = std::fmod(0.1 + 0.618033988749895 * id, 1.0) * 6.0;
    const double f = h - std::floor(h);
    const float v = 0.85f, lo = 0.2f, up = float(lo + (v - lo) * f), down = float(v - (v - lo) * f);
    switch (int(h)) {
    case 0:
        return {v, up, lo};
    case 1:
        return {down, v, lo};
    case 2:
        return {lo, v, up};
    case 3:
        return {lo, down, v};
    case 4:
        return {up, lo, v};
    default:
        return {v, lo, down};
    }
}

} // namespace

cg::Image idPicture(const BinnedFrame& frame) {
    const FrameBuffers& b = frame.buffers;
    cg::Image image(b.width, b.height, 3);
    const int size = frame.bins.tileSize;
    for (int y = 0; y < b.height; ++y)
        for (int x = 0; x < b.width; ++x) {
            const int32_t id = b.triangle[size_t(y) * size_t(b.width) + size_t(x)];
            glm::vec3 c = id < 0 ? glm::vec3(0.0f) : idColour(id);
            if (x % size == 0 || y % size == 0) c = 0.5f * c + glm::vec3(0.25f); // the grid
            image.setRgb(x, y, c);
        }
    return image;
}

cg::Image binPicture(const BinnedFrame& frame) {
    const Bins& bins = frame.bins;
    cg::Image image(bins.width, bins.height, 3);
    size_t most = 1;
    for (const auto& list : bins.tiles)
        most = std::max(most, list.size());
    for (int y = 0; y < bins.height; ++y)
        for (int x = 0; x < bins.width; ++x) {
            const size_t t =
                size_t(y / bins.tileSize) * size_t(bins.tilesX) + size_t(x / bins.tileSize);
            const float level = float(bins.tiles[t].size()) / float(most);
            image.setRgb(x, y, glm::vec3(level));
        }
    return image;
}

int64_t binnedMemoryBytes(const BinnedFrame& frame, int threads) {
    const int64_t tile = int64_t(frame.bins.tileSize) * frame.bins.tileSize;
    return 4 * frame.binEntries + 16 * int64_t(frame.bins.tiles.size()) +
           8 * tile * std::max(1, threads);
}

} // namespace gpu

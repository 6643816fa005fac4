// Lab 38's measurements and its --study (given). See study.h.
#include "study.h"

#include <algorithm>
#include <cg/parallel.h>
#include <cg/plot.h>
#include <cg/rng.h>
#include <cg/timing.h>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <numbers>

namespace fs = std::filesystem;

namespace gpu {

namespace {

// Pixels of a width x height screen in the order the binned rasterizer visits them: tiles in
// rows, quads in rows inside a tile, the four lanes of a quad (top-left, top-right,
// bottom-left, bottom-right). Pixels outside the screen are left out.
template <typename F> void inShadingOrder(int width, int height, int tileSize, F visit) {
    for (int ty = 0; ty < height; ty += tileSize)
        for (int tx = 0; tx < width; tx += tileSize)
            for (int qy = ty; qy < std::min(ty + tileSize, height); qy += 2)
                for (int qx = tx; qx < std::min(tx + tileSize, width); qx += 2)
                    for (int lane = 0; lane < 4; ++lane) {
                        const int x = qx + (lane & 1), y = qy + (lane >> 1);
                        if (x < width && y < height) visit(x, y);
                    }
}

} // namespace

std::vector<std::array<int, 2>> texelWalk(int screen, int texture, double degrees, int tileSize) {
    const double a = degrees * std::numbers::pi / 180.0, c = std::cos(a), s = std::sin(a);
    const double mid = 0.5 * screen;
    std::vector<std::array<int, 2>> walk;
    walk.reserve(size_t(screen) * size_t(screen));
    inShadingOrder(screen, screen, tileSize, [&](int x, int y) {
        const double px = x + 0.5 - mid, py = y + 0.5 - mid;
        const double u = c * px - s * py + mid, v = s * px + c * py + mid;
        auto wrap = [&](double t) {
            const int i = int(std::floor(t)) % texture;
            return i < 0 ? i + texture : i;
        };
        walk.push_back({wrap(u), wrap(v)});
    });
    return walk;
}

double hitRate(Layout layout, const std::vector<std::array<int, 2>>& walk, int texture,
               const CacheConfig& config) {
    Cache cache(config);
    for (const auto& t : walk)
        cache.access(4 * uint64_t(texelIndex(layout, t[0], t[1], texture, texture)));
    return cache.hitRate();
}

Scene randomScene(int width, int height, int count, double area, uint64_t seed) {
    Scene scene;
    scene.width = width, scene.height = height;
    cg::Rng rng(seed);
    const double r = std::sqrt(area / (0.75 * std::sqrt(3.0))); // circumradius, equilateral
    for (int i = 0; i < count; ++i) {
        const double cx = r + rng.uniformDouble() * std::max(0.0, width - 2 * r);
        const double cy = r + rng.uniformDouble() * std::max(0.0, height - 2 * r);
        const double angle = 2.0 * std::numbers::pi * rng.uniformDouble();
        ScreenTriangle t;
        for (int k = 0; k < 3; ++k) {
            const double b = angle + k * 2.0 * std::numbers::pi / 3.0;
            t.v[size_t(k)] = toFixedPoint(cx + r * std::cos(b), cy + r * std::sin(b));
        }
        t.depth = float(rng.uniformDouble());
        t.albedo = {rng.uniform(), rng.uniform(), rng.uniform()};
        scene.triangles.push_back(t);
    }
    scene.lights.push_back({{0.3f * width, 0.3f * height, 0.5f * height}, glm::vec3(2e4f)});
    return scene;
}

std::vector<bool> checkerBranch(int width, int height, int cell, int tileSize) {
    std::vector<bool> takes;
    inShadingOrder(width, height, tileSize,
                   [&](int x, int y) { takes.push_back(((x / cell) + (y / cell)) % 2 == 0); });
    return takes;
}

void runStudies(const std::string& outDir, bool quiet) {
    const fs::path out(outDir);
    fs::create_directories(out);
    // 1. Tile size against time and memory, one thread (a tile's work is the same on more).
    {
        const Scene scene = randomScene(512, 384, 3000, 300.0, 38);
        const std::vector<TriangleSetup> setups = setupAll(scene.triangles);
        const cg::ThreadLimit one(1);
        cg::CsvTable csv(
            {"tile_pixels", "seconds", "memory_bytes", "bin_entries", "quads", "helper_fraction"});
        std::vector<double> sizes, ms, kib;
        for (int tile : {4, 8, 16, 32, 64, 128, 256, 512}) {
            BinnedFrame f;
            const double s = cg::medianSeconds(
                5, [&] { f = rasterizeBinned(setups, scene.width, scene.height, tile); });
            const int64_t bytes = binnedMemoryBytes(f, 1);
            csv.addRow({cg::CsvTable::number(tile), cg::CsvTable::number(s),
                        cg::CsvTable::number(double(bytes)),
                        cg::CsvTable::number(double(f.binEntries)),
                        cg::CsvTable::number(double(f.stats.quads)),
                        cg::CsvTable::number(double(f.stats.helpers) / double(4 * f.stats.quads))});
            sizes.push_back(tile), ms.push_back(1e3 * s), kib.push_back(double(bytes) / 1024.0);
            if (!quiet)
                std::printf("tile %3d: %.2f ms, %.1f KiB (bins and one tile's buffers)\n", tile,
                            1e3 * s, double(bytes) / 1024.0);
        }
        csv.save((out / "study.csv").string());
        cg::LogLogPlot plot("Tile side against time and memory (3000 triangles, 1 thread)",
                            "tile side, pixels", "milliseconds; KiB");
        plot.add("time, ms (median of 5)", sizes, ms);
        plot.add("memory, KiB", sizes, kib);
        plot.setLegendCorner(cg::Corner::TopRight);
        plot.savePng((out / "study.png").string());
    }
    // 2. Layout against hit rate: a turned texture through caches of 1 to 64 KiB.
    {
        const int texture = 256;
        cg::CsvTable csv({"layout", "degrees", "cache_bytes", "ways", "hit_rate"});
        cg::LogLogPlot plot("Texture misses: a texture turned 30 degrees, 4-way, 64-byte lines",
                            "cache size, bytes", "miss rate");
        const char* names[] = {"linear", "tiled 4x4", "Morton"};
        for (int l = 0; l < 3; ++l) {
            std::vector<double> xs, miss;
            for (double degrees : {0.0, 30.0, 90.0}) {
                const auto walk = texelWalk(256, texture, degrees, 16);
                for (int kb : {1, 2, 4, 8, 16, 32, 64}) {
                    const CacheConfig c{64, kb * 1024 / 64, 4};
                    const double h = hitRate(Layout(l), walk, texture, c);
                    csv.addRow({names[l], cg::CsvTable::number(degrees),
                                cg::CsvTable::number(kb * 1024.0), "4", cg::CsvTable::number(h)});
                    if (degrees == 30.0) xs.push_back(kb * 1024.0), miss.push_back(1.0 - h);
                }
            }
            plot.add(names[l], xs, miss);
        }
        plot.setLegendCorner(cg::Corner::BottomLeft);
        csv.save((out / "study_cache.csv").string());
        plot.savePng((out / "study_cache.png").string());
    }
    // 3. Divergence: the checker's cell against the SIMD width.
    {
        cg::CsvTable csv({"cell_pixels", "simd_width", "active_fraction"});
        for (int cell : {1, 2, 4, 8, 16, 32})
            for (int width : {4, 8, 16, 32}) {
                const DivergenceStats d =
                    runBranch(checkerBranch(256, 256, cell, 16), width, 20, 20);
                csv.addRow({cg::CsvTable::number(cell), cg::CsvTable::number(width),
                            cg::CsvTable::number(d.activeFraction())});
            }
        csv.save((out / "study_divergence.csv").string());
    }
    if (!quiet)
        std::printf("wrote %s, %s, %s, %s, %s\n", (out / "study.csv").c_str(),
                    (out / "study.png").c_str(), (out / "study_cache.csv").c_str(),
                    (out / "study_cache.png").c_str(), (out / "study_divergence.csv").c_str());
}

} // namespace gpu

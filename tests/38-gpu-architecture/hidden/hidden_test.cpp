// Lab 38-gpu-architecture: hidden variants (graded, left out of the student release): other
// scenes held to lab 15's rasterizer (hidden/lab15/*.ids, made by lab 15's solution).
#include "../support.h"

using namespace gpu;
using namespace gputest;

namespace {
void expectHiddenLab15(const std::string& stem, std::vector<int> tiles) {
    const Scene s = loadScene(testsPath("hidden/scenes/" + stem + ".txt"));
    const Ids lab15 = readIds(testsPath("hidden/lab15/" + stem + ".ids"));
    for (int tile : tiles)
        EXPECT_TRUE(sameIds(lab15, binnedIds(s, tile),
                            stem + " in " + std::to_string(tile) + "-pixel tiles"));
}
} // namespace

TEST(Hidden, Task3_RandomSceneMatchesLab15) {
    expectHiddenLab15("random-80x60", {2, 10, 16, 64});
}

TEST(Hidden, Task3_FanMatchesLab15) {
    expectHiddenLab15("fan-41x31", {4, 8});
}

// A 4-way cache of 2 KiB on the turned texture: the tiled and Morton layouts beat linear.
TEST(Hidden, Task5_TurnedTextureHitRates) {
    const auto walk = texelWalk(128, 128, 30.0, 16);
    const CacheConfig c{64, 32, 4};
    const double linear = hitRate(Layout::Linear, walk, 128, c);
    EXPECT_GT(hitRate(Layout::Tiled, walk, 128, c), linear);
    EXPECT_GT(hitRate(Layout::Morton, walk, 128, c), linear);
}

// Lab 38-gpu-architecture: the scene's pictures. The triangle each pixel shows is held to lab
// 15's rasterizer exactly (lab15/scene.ids, made by lab 15's solution: lab15/README.md); the
// pictures are held to references from lab 38's solution (tools/labs refs).
#include "support.h"

using namespace gpu;
using namespace gputest;

namespace {
const Scene& scene() {
    static const Scene s = loadScene(dataScene());
    return s;
}
} // namespace

// The graded claim: the binned rasterizer in quads makes lab 15's picture, pixel for pixel.
TEST(Images, Task3_SceneMatchesLab15) {
    const Ids lab15 = readIds(testsPath("lab15/scene.ids"));
    EXPECT_TRUE(sameIds(lab15, binnedIds(scene(), 16), "the scene in 16-pixel tiles"));
}

// Binning changes where the work goes, never the picture: every tile size gives lab 15's.
TEST(Images, Task3_EveryTileSizeMatchesLab15) {
    const Ids lab15 = readIds(testsPath("lab15/scene.ids"));
    for (int tile : {2, 6, 32, 150, 512})
        EXPECT_TRUE(sameIds(lab15, binnedIds(scene(), tile),
                            "the scene in " + std::to_string(tile) + "-pixel tiles"));
}

TEST(Images, Task3_IdPicture) {
    const BinnedFrame f =
        rasterizeBinned(setupAll(scene().triangles), scene().width, scene().height, 16);
    cg::testing::expectMatchesReference(
        "ids", idPicture(f),
        "the triangles each pixel shows: check 38.1's top-left rule and 38.3's depth test");
}

TEST(Images, Task2_BinPicture) {
    BinnedFrame f;
    f.bins = binTriangles(setupAll(scene().triangles), scene().width, scene().height, 16);
    cg::testing::expectMatchesReference(
        "bins", binPicture(f),
        "how many triangles each tile holds: a tile's count is every triangle whose clamped "
        "pixel box touches it (38.2, §38.8.2)");
}

// Deferred and forward shading make the same picture; deferred shades each covered pixel
// once, forward every fragment that passed the depth test when it was drawn (more).
TEST(Images, Task7_DeferredMatchesForward) {
    const ShadedFrame d = renderDeferred(scene(), 16), f = renderForward(scene(), 16);
    EXPECT_TRUE(d.image.data == f.image.data)
        << "deferred shading must give exactly forward shading's picture: shade each pixel "
           "from its own G-buffer entry (§38.8.1)";
    int64_t covered = 0;
    for (int32_t id : readIds(testsPath("lab15/scene.ids")).id)
        covered += id >= 0;
    EXPECT_EQ(d.shaded, covered) << "deferred shading runs the lights once per covered pixel";
    EXPECT_GT(f.shaded, d.shaded) << "forward shading also shades the fragments later hidden";
}

TEST(Images, Task7_Shaded) {
    cg::testing::expectMatchesReference(
        "shaded", renderDeferred(scene(), 16).image,
        "the deferred picture: each covered pixel shaded from its own G-buffer entry (§38.8.1)");
}

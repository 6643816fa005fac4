// The viewer window (cg/viewer.h) and the explorer (cg/explorer.h). Two CTest tests run this
// program (tests/common/CMakeLists.txt): ViewerNoDisplay.* with DISPLAY unset, ViewerWindow.*
// under xvfb-run -a.
#include "cg/error.h"
#include "cg/explorer.h"
#include "cg/gl_live.h"
#include "cg/image.h"
#include "cg/parallel.h"
#include "cg/testing.h"
#include "cg/viewer.h"

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <glm/common.hpp>
#include <gtest/gtest.h>
#include <optional>
#include <stdexcept>
#include <thread>

namespace fs = std::filesystem;

namespace {

// Sets (or, with nullptr, unsets) an environment variable for one test, then puts it back.
// Tests set them before the viewer starts any thread.
class ScopedEnv {
public:
    ScopedEnv(const char* name, const char* value) : name_(name) {
        if (const char* old = std::getenv(name)) old_ = old;
        if (value) setenv(name, value, 1);
        else unsetenv(name);
    }
    ~ScopedEnv() {
        if (old_) setenv(name_.c_str(), old_->c_str(), 1);
        else unsetenv(name_.c_str());
    }

private:
    std::string name_;
    std::optional<std::string> old_;
};

// Linear values: red grows to the right, green downwards, so a flip or a transpose shows.
cg::Image gradient(int width, int height) {
    cg::Image image(width, height, 3);
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x)
            image.setRgb(x, y, glm::vec3(float(x) / (width - 1), float(y) / (height - 1), 0.25f));
    return image;
}

// Hands `image` to the window in its four quarters, a little apart, as a worker would.
void renderInQuarters(const cg::Image& image, cg::ViewerSink& sink) {
    const int w = image.width, h = image.height;
    sink.setTileCount(4);
    for (const cg::Tile& t : {cg::Tile{0, 0, w / 2, h / 2}, cg::Tile{w / 2, 0, w, h / 2},
                              cg::Tile{0, h / 2, w / 2, h}, cg::Tile{w / 2, h / 2, w, h}}) {
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
        sink.tileDone(image, t);
    }
}

// The window tests are registered through xvfb-run: no display here is a broken set-up, and
// the test fails rather than skips.
bool haveDisplay() {
    const char* d = std::getenv("DISPLAY");
    return d && *d;
}
constexpr const char* kNeedDisplay = "DISPLAY is unset: run this test through ctest "
                                     "(it is registered under xvfb-run -a)";

const std::string kNoDisplayMessage = "--window: cannot open a window (no display; DISPLAY is "
                                      "unset). Run without --window, or under xvfb-run -a.";

} // namespace

// A lab run with --window over ssh or in CI gets one line and exit 1, not a crash, and no
// render runs for a window that never opened.
TEST(ViewerNoDisplay, ThrowsInputErrorAndDoesNotRender) {
    ScopedEnv display("DISPLAY", nullptr), wayland("WAYLAND_DISPLAY", nullptr);
    bool rendered = false;
    try {
        cg::showWhileRendering("no display", 64, 48, [&](cg::ViewerSink&) { rendered = true; });
        FAIL() << "showWhileRendering returned without a display";
    } catch (const cg::InputError& e) {
        EXPECT_EQ(std::string(e.what()), kNoDisplayMessage);
    }
    EXPECT_FALSE(rendered);
}

TEST(ViewerNoDisplay, BadCloseAfterFramesIsAnInputError) {
    ScopedEnv frames("CG_VIEWER_CLOSE_AFTER_FRAMES", "three");
    EXPECT_THROW(cg::showWhileRendering("t", 8, 8, [](cg::ViewerSink&) {}), cg::InputError);
}

// The window shows exactly the image, sRGB-encoded: the screenshot of its last frame (overlay
// hidden, so every pixel is the image's) matches cg::encodeSrgb within 2/255 everywhere.
TEST(ViewerWindow, ShowsTheRenderedImageSrgbEncoded) {
    ASSERT_TRUE(haveDisplay()) << kNeedDisplay;
    const std::string shot = cg::testing::artifactDir() + "/viewer_gradient.png";
    fs::remove(shot);
    ScopedEnv close("CG_VIEWER_CLOSE_AFTER_FRAMES", "3"), save("CG_VIEWER_SCREENSHOT", shot.c_str()),
        hide("CG_VIEWER_HIDE_OVERLAY", "1");
    const cg::Image image = gradient(64, 48);
    std::thread::id renderThread;
    cg::showWhileRendering("gradient", 64, 48, [&](cg::ViewerSink& sink) {
        renderThread = std::this_thread::get_id();
        renderInQuarters(image, sink);
    });
    EXPECT_NE(renderThread, std::this_thread::get_id()) << "render must run on a worker";

    ASSERT_TRUE(fs::exists(shot)) << "no screenshot at " << shot;
    const cg::Image seen = cg::encodeSrgb(cg::loadImage(shot));
    ASSERT_EQ(seen.width, 64);
    ASSERT_EQ(seen.height, 48);
    const cg::Image expected = cg::encodeSrgb(image);
    float worst = 0;
    int worstX = 0, worstY = 0;
    for (int y = 0; y < 48; ++y)
        for (int x = 0; x < 64; ++x) {
            const glm::vec3 d = glm::abs(seen.rgb(x, y) - expected.rgb(x, y));
            const float e = std::max({d.r, d.g, d.b});
            if (e > worst) worst = e, worstX = x, worstY = y;
        }
    EXPECT_LE(worst * 255, 2.0f) << "at (" << worstX << ", " << worstY << ")";
    // The corners by name, so a flipped picture reads as such in the failure.
    EXPECT_NEAR(seen.rgb(63, 0).r, 1.0f, 2.0f / 255) << "top right must be red";
    EXPECT_NEAR(seen.rgb(0, 47).g, 1.0f, 2.0f / 255) << "bottom left must be green";
}

// With the overlay on (the default), it covers the top-left corner and leaves the rest alone.
TEST(ViewerWindow, OverlayCoversTheTopLeftCornerOnly) {
    ASSERT_TRUE(haveDisplay()) << kNeedDisplay;
    const std::string shot = cg::testing::artifactDir() + "/viewer_overlay.png";
    fs::remove(shot);
    // ImGui lays out an auto-sized window on its first frame and draws it from the second.
    ScopedEnv close("CG_VIEWER_CLOSE_AFTER_FRAMES", "5"), save("CG_VIEWER_SCREENSHOT", shot.c_str()),
        hide("CG_VIEWER_HIDE_OVERLAY", nullptr);
    const cg::Image grey(320, 240, 3, 0.5f); // sRGB code 188
    cg::showWhileRendering("overlay", 320, 240, [&](cg::ViewerSink& sink) {
        sink.tileDone(grey, cg::Tile{0, 0, 320, 240});
    });
    ASSERT_TRUE(fs::exists(shot)) << "no screenshot at " << shot;
    const cg::Image seen = cg::encodeSrgb(cg::loadImage(shot));
    ASSERT_EQ(seen.width, 320);
    const float grey8 = cg::encodeSrgb(grey).rgb(0, 0).r;
    EXPECT_NEAR(seen.rgb(310, 230).r, grey8, 2.0f / 255) << "the bottom right is the image";
    int covered = 0; // pixels of the corner 100 x 30 (the overlay's title bar and first line)
    for (int y = 10; y < 40; ++y)
        for (int x = 10; x < 110; ++x)
            covered += std::abs(seen.rgb(x, y).r - grey8) > 10.0f / 255;
    EXPECT_GT(covered, 100 * 30 / 2) << "the overlay is not drawn over the top-left corner";
}

// What render throws reaches the caller unchanged (so cg::runMain gives its exit code), and
// the window closes by itself: no CG_VIEWER_CLOSE_AFTER_FRAMES here.
TEST(ViewerWindow, RethrowsWhatRenderThrowsAndClosesByItself) {
    ASSERT_TRUE(haveDisplay()) << kNeedDisplay;
    ScopedEnv close("CG_VIEWER_CLOSE_AFTER_FRAMES", nullptr), save("CG_VIEWER_SCREENSHOT", nullptr);
    const cg::Image image = gradient(64, 48);
    const auto start = std::chrono::steady_clock::now();
    try {
        cg::showWhileRendering("throws", 64, 48, [&](cg::ViewerSink& sink) {
            sink.tileDone(image, cg::Tile{0, 0, 32, 24});
            throw cg::InputError("scene.json", 3, "unknown key \"colour\"");
        });
        FAIL() << "the exception was swallowed";
    } catch (const cg::InputError& e) {
        EXPECT_EQ(std::string(e.what()), "scene.json:3: unknown key \"colour\"");
        EXPECT_EQ(e.line(), 3); // its type and fields survive, not only its message
    }
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    EXPECT_LT(seconds, 10.0) << "the window should close as soon as render throws";
}

// Handing over a tile of an image of another size is the caller's bug, reported as such.
TEST(ViewerWindow, TileOfAnImageOfAnotherSizeIsRethrown) {
    ASSERT_TRUE(haveDisplay()) << kNeedDisplay;
    ScopedEnv close("CG_VIEWER_CLOSE_AFTER_FRAMES", nullptr), save("CG_VIEWER_SCREENSHOT", nullptr);
    const cg::Image small = gradient(16, 16);
    EXPECT_THROW(cg::showWhileRendering("wrong size", 64, 48, [&](cg::ViewerSink& sink) {
        sink.tileDone(small, cg::Tile{0, 0, 16, 16});
    }), std::invalid_argument);
}

// ---------------------------------------------------------------- the explorer (cg/explorer.h)

TEST(ViewerNoDisplay, ExplorerThrowsInputError) {
    ScopedEnv display("DISPLAY", nullptr), wayland("WAYLAND_DISPLAY", nullptr);
    try {
        cg::runExplorer("no display", [] { return gradient(16, 16); }, [] { return false; });
        FAIL() << "runExplorer returned without a display";
    } catch (const cg::InputError& e) {
        EXPECT_EQ(std::string(e.what()), kNoDisplayMessage);
    }
}

// Overlay hidden: the last frame is exactly the picture, sRGB-encoded.
TEST(ViewerWindow, ExplorerShowsThePicture) {
    ASSERT_TRUE(haveDisplay()) << kNeedDisplay;
    const std::string shot = cg::testing::artifactDir() + "/explorer_gradient.png";
    fs::remove(shot);
    ScopedEnv close("CG_VIEWER_CLOSE_AFTER_FRAMES", "3"), save("CG_VIEWER_SCREENSHOT", shot.c_str()),
        hide("CG_VIEWER_HIDE_OVERLAY", "1");
    int made = 0;
    cg::runExplorer("gradient", [&] { return ++made, gradient(64, 48); }, [] { return true; });
    EXPECT_EQ(made, 1) << "with the overlay hidden there are no controls, so no change";
    ASSERT_TRUE(fs::exists(shot)) << "no screenshot at " << shot;
    const cg::Image seen = cg::encodeSrgb(cg::loadImage(shot));
    ASSERT_EQ(seen.width, 64);
    ASSERT_EQ(seen.height, 48);
    const cg::Image expected = cg::encodeSrgb(gradient(64, 48));
    for (int y = 0; y < 48; y += 7)
        for (int x = 0; x < 64; x += 9)
            EXPECT_NEAR(seen.rgb(x, y).r, expected.rgb(x, y).r, 2.0f / 255) << x << ", " << y;
}

// A control that reports a change makes the picture again, and the window shows the new one;
// a picture of another size, or a throwing one, closes the window and reaches the caller.
TEST(ViewerWindow, ExplorerMakesThePictureAgainOnAChange) {
    ASSERT_TRUE(haveDisplay()) << kNeedDisplay;
    const std::string shot = cg::testing::artifactDir() + "/explorer_changed.png";
    fs::remove(shot);
    ScopedEnv close("CG_VIEWER_CLOSE_AFTER_FRAMES", "4"), save("CG_VIEWER_SCREENSHOT", shot.c_str()),
        hide("CG_VIEWER_HIDE_OVERLAY", nullptr);
    float level = 0.2f;
    int made = 0, calls = 0;
    auto flat = [&] {
        ++made;
        cg::Image image(400, 300, 3); // larger than the overlay, which covers the top left
        for (int y = 0; y < 300; ++y)
            for (int x = 0; x < 400; ++x) image.setRgb(x, y, glm::vec3(level));
        return image;
    };
    cg::runExplorer("flat", flat, [&] {
        if (++calls == 1) level = 0.6f; // as a slider would
        return calls == 1;
    });
    EXPECT_EQ(made, 2) << "one picture at the start, one after the change";
    ASSERT_TRUE(fs::exists(shot));
    const cg::Image seen = cg::loadImage(shot);
    EXPECT_NEAR(seen.rgb(390, 290).r, 0.6f, 0.01f) << "the bottom-right corner shows the new level";

    ScopedEnv longer("CG_VIEWER_CLOSE_AFTER_FRAMES", "20"), none("CG_VIEWER_SCREENSHOT", nullptr);
    int size = 8;
    EXPECT_THROW(cg::runExplorer(
                     "resized", [&] { return gradient(size, size); },
                     [&] { return ++size > 9; }),
                 std::invalid_argument);
    EXPECT_THROW(cg::runExplorer(
                     "throws", [] { return gradient(8, 8); },
                     [] () -> bool { throw std::runtime_error("the lab's control failed"); }),
                 std::runtime_error);
}

// cg::gl::showImage (cg/gl_live.h), which lab 21's window draws its CPU-made frames with: the
// picture lands in the render target as it is, row 0 at the top, and a picture of another size
// is stretched over the whole target. Headless (EGL), so it needs no display.
TEST(ViewerNoDisplay, ShowImageCopiesAPictureTopRowFirst) {
    const std::unique_ptr<cg::gl::Context> context = cg::gl::Context::headless();
    cg::Image picture(3, 2);
    for (int y = 0; y < 2; ++y)
        for (int x = 0; x < 3; ++x)
            picture.setRgb(x, y, glm::vec3(0.125f * float(x + 1), 0.25f * float(y + 1), 0.5f));
    const cg::gl::RenderTarget same(3, 2, true);
    cg::gl::showImage(picture, same);
    const cg::Image got = same.read();
    for (int y = 0; y < 2; ++y)
        for (int x = 0; x < 3; ++x)
            EXPECT_EQ(got.rgb(x, y), picture.rgb(x, y)) << "pixel (" << x << ", " << y << ")";
    const cg::gl::RenderTarget twice(6, 4, true);
    cg::gl::showImage(picture, twice);
    const cg::Image big = twice.read();
    for (int y = 0; y < 4; ++y)
        for (int x = 0; x < 6; ++x)
            EXPECT_EQ(big.rgb(x, y), picture.rgb(x / 2, y / 2)) << "pixel (" << x << ", " << y << ")";
}

// Lab 17-compositing: the pictures (given). Every layer is painted by your paintLayer and
// composited by your functions; what is made here directly is only what no task is about: the
// backdrops, the alpha ramp, the MIP pyramid's base, and the frames the panels sit in.
#include "pictures.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

namespace comp {
namespace {

constexpr int kGap = 4;                        // pixels between panels
const glm::vec3 kFrame(0.015f, 0.015f, 0.02f); // linear, the colour between panels

// An RGB picture of `columns` x `rows` panels of w x h pixels, gaps around them.
cg::Image panels(int columns, int rows, int w, int h) {
    cg::Image out(columns * w + (columns + 1) * kGap, rows * h + (rows + 1) * kGap, 3);
    for (int y = 0; y < out.height; ++y)
        for (int x = 0; x < out.width; ++x)
            out.setRgb(x, y, kFrame);
    return out;
}

// Puts an opaque image (RGB or RGBA, alpha ignored) at panel (column, row).
void place(cg::Image& out, const cg::Image& panel, int column, int row) {
    const int x0 = kGap + column * (panel.width + kGap), y0 = kGap + row * (panel.height + kGap);
    for (int y = 0; y < panel.height; ++y)
        for (int x = 0; x < panel.width; ++x)
            out.setRgb(x0 + x, y0 + y, panel.rgb(x, y));
}

// An opaque premultiplied layer of one colour (alpha 1, so premultiplied and straight agree).
cg::Image solid(int width, int height, glm::vec3 colour) {
    return mapPixels(cg::Image(width, height, 4), [&](Rgba) { return Rgba(colour, 1.0f); });
}

// A layer stored as Task 17.5's images are: straight colour, sRGB-encoded, linear alpha.
cg::Image asStoredInPng(const cg::Image& premultipliedLinear) {
    return cg::encodeSrgb(mapPixels(premultipliedLinear, unpremultiply));
}

} // namespace

cg::Image checkerboard(int width, int height, int square) {
    cg::Image out(width, height, 4);
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) {
            const float grey = ((x / square + y / square) % 2) ? 0.22f : 0.55f;
            setPixel(out, x, y, Rgba(grey, grey, grey, 1.0f));
        }
    return out;
}

cg::Image onCheckerboard(const cg::Image& layer) {
    return overImages(layer, checkerboard(layer.width, layer.height));
}

cg::Image operatorsPicture(const OperatorScene& s) {
    const cg::Image a =
        paintLayer(disc(s.centreA, s.radiusA), s.colourA, s.opacityA, s.size, s.size, kSubsamples);
    const cg::Image b =
        paintLayer(box(s.minB, s.maxB), s.colourB, s.opacityB, s.size, s.size, kSubsamples);
    cg::Image out = panels(3, 2, s.size, s.size);
    const Op order[6] = {Op::Over, Op::In, Op::Out, Op::Atop, Op::Xor, Op::Plus};
    for (int k = 0; k < 6; ++k)
        place(out, onCheckerboard(compositeImages(order[k], a, b)), k % 3, k / 3);
    return out;
}

cg::Image stackPicture() {
    const int w = 256, h = 160;
    // The backdrop: opaque, from a dark blue sky at the top to a warm ground at the bottom.
    cg::Image picture(w, h, 4);
    for (int y = 0; y < h; ++y) {
        const float t = (y + 0.5f) / h;
        const glm::vec3 c =
            (1 - t) * glm::vec3(0.02f, 0.04f, 0.16f) + t * glm::vec3(0.5f, 0.2f, 0.05f);
        for (int x = 0; x < w; ++x)
            setPixel(picture, x, y, Rgba(c, 1.0f));
    }
    struct Layer {
        Region region;
        glm::vec3 colour;
        float opacity;
    };
    const std::vector<Layer> stack = {
        {disc({84, 78}, 52), {0.05f, 0.45f, 0.40f}, 1.0f},
        {ring({84, 78}, 40, 46.5), {0.95f, 0.75f, 0.10f}, 1.0f},
        {box({120.3, 24.6}, {236.7, 96.2}), {0.85f, 0.10f, 0.45f}, 0.5f},
        {disc({176, 112}, 30), {0.90f, 0.90f, 0.95f}, 0.7f},
        {both(disc({176, 112}, 22), halfPlane({176, 112}, {1.0, -0.6})),
         {0.02f, 0.02f, 0.05f},
         0.85f},
        {ring({60, 128}, 6, 20.5), {0.70f, 0.95f, 0.30f}, 0.6f},
    };
    for (const Layer& l : stack)
        picture = overImages(paintLayer(l.region, l.colour, l.opacity, w, h, kSubsamples), picture);
    cg::Image out = panels(1, 1, w, h);
    place(out, picture, 0, 0);
    return out;
}

cg::Image seamPicture() {
    const int size = 128;
    const glm::dvec2 centre(64.2, 63.7);
    const Region whole = disc(centre, 52);
    // The cut: a line through the centre at a slope that no subsample lies on.
    const Region cut = halfPlane(centre, {1.0, 0.4142});
    const glm::vec3 ink(0.01f, 0.03f, 0.12f);
    const cg::Image white = solid(size, size, glm::vec3(1.0f));
    const cg::Image halves = overImages(
        paintLayer(both(whole, cut), ink, 1.0f, size, size, kSubsamples),
        overImages(paintLayer(both(whole, outside(cut)), ink, 1.0f, size, size, kSubsamples),
                   white));
    const cg::Image one = overImages(paintLayer(whole, ink, 1.0f, size, size, kSubsamples), white);
    cg::Image out = panels(2, 1, size, size);
    place(out, halves, 0, 0);
    place(out, one, 1, 0);
    return out;
}

cg::Image linearVsEncodedPicture() {
    const int s = 80;
    const glm::dvec2 mid(s / 2.0 - 0.3, s / 2.0 + 0.2);
    // Each pair: a (a layer to put in front) and b (opaque), both as a PNG would store them.
    std::vector<std::pair<cg::Image, cg::Image>> pairs;
    pairs.push_back({asStoredInPng(paintLayer(disc(mid, 27), {1, 0, 0}, 1, s, s, kSubsamples)),
                     asStoredInPng(solid(s, s, {0, 1, 0}))});
    Region rings = ring(mid, 8, 9.2);
    for (double r = 14; r < 40; r += 6)
        rings = either(rings, ring(mid, r, r + 1.2));
    pairs.push_back({asStoredInPng(paintLayer(rings, {1, 1, 1}, 1, s, s, kSubsamples)),
                     asStoredInPng(solid(s, s, {0, 0, 0}))});
    cg::Image ramp(s, s, 4, 1.0f); // straight white, alpha from 0 at the left to 1 at the right
    for (size_t i = 0; i < ramp.data.size(); i += 4)
        ramp.data[i + 3] = (float((i / 4) % size_t(s)) + 0.5f) / float(s);
    pairs.push_back({ramp, asStoredInPng(solid(s, s, {0, 0, 0}))});
    pairs.push_back({asStoredInPng(paintLayer(disc(mid, 30), {0, 0, 1}, 0.5f, s, s, kSubsamples)),
                     asStoredInPng(solid(s, s, {1, 1, 0}))});
    cg::Image out = panels(int(pairs.size()), 2, s, s);
    for (size_t k = 0; k < pairs.size(); ++k) {
        const auto& [a, b] = pairs[k];
        // b is opaque, so each result is opaque: its decoded colour is the picture.
        place(out, cg::decodeSrgb(overInLinearLight(a, b)), int(k), 0);
        place(out, cg::decodeSrgb(overOnEncodedValues(a, b)), int(k), 1);
    }
    return out;
}

cg::Image mipBase(int width, int height) {
    cg::Image base(width, height, 4);
    const glm::dvec2 centre(width / 2.0, height / 2.0);
    const double radius = 0.46 * std::min(width, height);
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) {
            const glm::dvec2 p(x + 0.5, y + 0.5);
            const double r = glm::distance(p, centre) / radius;
            // Rings whose frequency grows with the radius: a chirp that aliases near the rim.
            const double t = 0.5 + 0.5 * std::cos(40.0 * r * r);
            const glm::vec3 c = float(t) * glm::vec3(0.95f, 0.55f, 0.08f) +
                                float(1 - t) * glm::vec3(0.05f, 0.15f, 0.55f);
            // Alpha falls from 1 to 0 over the pixel at the rim (an analytic edge).
            const float a = float(std::clamp((1.0 - r) * radius + 0.5, 0.0, 1.0));
            setPixel(base, x, y, Rgba(c * a, a));
        }
    return base;
}

cg::Image mipPicture(int width, int height) {
    const std::vector<cg::Image> levels = mipPyramid(mipBase(width, height));
    cg::Image out = panels(int(levels.size()), 1, width, height);
    for (size_t k = 0; k < levels.size(); ++k) {
        const cg::Image& level = levels[k];
        if (level.width < 1 || level.height < 1 || level.channels != 4)
            throw std::runtime_error("mipPyramid: level " + std::to_string(k) + " is " +
                                     std::to_string(level.width) + "x" +
                                     std::to_string(level.height) + " pixels of " +
                                     std::to_string(level.channels) + " channels");
        cg::Image big(width, height, 4); // each pixel of the level a block of the base's size
        for (int y = 0; y < height; ++y) {
            const int row = std::min(level.height - 1, y * level.height / height);
            for (int x = 0; x < width; ++x)
                setPixel(big, x, y,
                         pixelAt(level, std::min(level.width - 1, x * level.width / width), row));
        }
        place(out, onCheckerboard(big), int(k), 0);
    }
    return out;
}

} // namespace comp

// Lab 28-color (given): the pictures the driver writes and the image tests compare, drawn
// through your functions: the chromaticity diagram with sRGB's gamut on it, and ramps between
// pairs of colours interpolated in each space. Images hold linear sRGB; saving a PNG encodes
// them (cg/image.h).
#pragma once
#include "cg/image.h"
#include "color.h"
#include <algorithm>
#include <array>
#include <cmath>
#include <string>
#include <vector>

namespace color {

// The diagram covers x in [0, 0.8] and y in [0, 0.9], square pixels.
constexpr double kDiagramX = 0.8, kDiagramY = 0.9;
constexpr int kDiagramWidth = 200; // pixels; the height is 9/8 of it
inline int diagramHeight(int width) {
    return int(std::lround(width * kDiagramY / kDiagramX));
}

namespace detail {

// A 1-pixel line from a to b (pixel coordinates), sampled every quarter pixel.
inline void line(cg::Image& image, glm::dvec2 a, glm::dvec2 b, glm::vec3 colour) {
    const int steps = std::max(1, int(std::ceil(4 * glm::length(b - a))));
    for (int k = 0; k <= steps; ++k) {
        const glm::dvec2 p = a + (b - a) * (double(k) / steps);
        const int x = int(std::floor(p.x)), y = int(std::floor(p.y));
        if (x >= 0 && y >= 0 && x < image.width && y < image.height) image.setRgb(x, y, colour);
    }
}

// A ring of radius r pixels around c.
inline void ring(cg::Image& image, glm::dvec2 c, double r, glm::vec3 colour) {
    for (int k = 0; k < 64; ++k) {
        const double a0 = 2 * M_PI * k / 64, a1 = 2 * M_PI * (k + 1) / 64;
        line(image, c + r * glm::dvec2(std::cos(a0), std::sin(a0)),
             c + r * glm::dvec2(std::cos(a1), std::sin(a1)), colour);
    }
}

// Whether p is inside the closed polygon (even-odd rule: a ray to the right crosses it an odd
// number of times).
inline bool inside(const std::vector<glm::dvec2>& polygon, glm::dvec2 p) {
    bool in = false;
    for (std::size_t i = 0, j = polygon.size() - 1; i < polygon.size(); j = i++) {
        const glm::dvec2 a = polygon[i], b = polygon[j];
        if ((a.y > p.y) != (b.y > p.y) && p.x < a.x + (p.y - a.y) * (b.x - a.x) / (b.y - a.y))
            in = !in;
    }
    return in;
}

} // namespace detail

// The spectrum locus: the chromaticity (your Task 28.2) of monochromatic light at every nm of
// the 1931 observer's table from 360 to 830 nm. Joined end to end by the line of purples, it
// encloses every colour there is.
inline std::vector<glm::dvec2> spectrumLocus() {
    const cg::ColourMatchingFunctions& t = cg::cie1931();
    std::vector<glm::dvec2> locus;
    for (std::size_t i = 0; i < t.xBar.values.size(); ++i) {
        const Chromaticity c =
            chromaticity(XYZ(t.xBar.values[i], t.yBar.values[i], t.zBar.values[i]));
        locus.emplace_back(c.x, c.y);
    }
    return locus;
}

// The chromaticity diagram, `width` pixels wide: inside the locus each chromaticity as the
// brightest colour of it the screen can show (Tasks 28.2, 28.3, and your desaturateToGamut of
// Task 28.5 for the chromaticities outside sRGB's triangle); outside the locus, grey. On top, the
// locus in black, sRGB's triangle in white, D65 as a black dot, and a ring at each of `marks`.
inline cg::Image chromaticityDiagram(int width = kDiagramWidth,
                                     const std::vector<Chromaticity>& marks = {}) {
    const int height = diagramHeight(width);
    const double scale = width / kDiagramX; // pixels per unit of x or y
    auto toPixel = [&](double x, double y) { return glm::dvec2(x * scale, height - y * scale); };
    const std::vector<glm::dvec2> locus = spectrumLocus();
    cg::Image image(width, height, 3, 0.0f);
    for (int py = 0; py < height; ++py)
        for (int px = 0; px < width; ++px) {
            const Chromaticity xy{(px + 0.5) / scale, (height - py - 0.5) / scale};
            glm::vec3 c(0.35f);
            if (detail::inside(locus, {xy.x, xy.y})) {
                // As bright as the screen allows: scaled until the largest channel is 1, then
                // into the gamut (negative channels), then scaled up again.
                RGB rgb = xyzToLinearSrgb(fromChromaticity(xy, 1.0));
                for (int pass = 0; pass < 2; ++pass) {
                    const double top = std::max({rgb.r, rgb.g, rgb.b});
                    if (top > 0) rgb /= top;
                    if (pass == 0) rgb = desaturateToGamut(rgb);
                }
                c = glm::vec3(rgb);
            }
            image.setRgb(px, py, c);
        }
    for (std::size_t i = 0; i < locus.size(); ++i) {
        const glm::dvec2 a = locus[i], b = locus[(i + 1) % locus.size()];
        detail::line(image, toPixel(a.x, a.y), toPixel(b.x, b.y), glm::vec3(0.0f));
    }
    const Chromaticity gamut[3] = {kSrgbRed, kSrgbGreen, kSrgbBlue};
    for (int i = 0; i < 3; ++i) {
        const Chromaticity a = gamut[i], b = gamut[(i + 1) % 3];
        detail::line(image, toPixel(a.x, a.y), toPixel(b.x, b.y), glm::vec3(1.0f));
    }
    const glm::dvec2 w = toPixel(kD65White.x, kD65White.y);
    for (double r = 0.5; r <= 2.0; r += 0.5)
        detail::ring(image, w, r, glm::vec3(0.0f));
    for (const Chromaticity& m : marks)
        detail::ring(image, toPixel(m.x, m.y), 4.0, glm::vec3(0.0f));
    return image;
}

// The ramps: each row from one colour to another (linear sRGB), one picture per space.
struct RampPair {
    RGB from, to;
};
constexpr std::array<RampPair, 4> kRampPairs = {{
    {{0, 0, 0}, {1, 1, 1}},     // black to white: where is the middle grey?
    {{1, 0, 0}, {0, 0, 1}},     // red to blue: through magenta, or through green?
    {{1, 1, 0}, {0, 0, 1}},     // yellow to blue, complementary: through grey
    {{1, 0.2, 0}, {0.3, 0, 1}}, // orange to violet: HSV's short way crosses red
}};
constexpr int kRampWidth = 256, kRampRow = 24; // pixels

struct SpaceInfo {
    Space space;
    const char* picture; // the file the driver writes
    const char* what;
};
constexpr std::array<SpaceInfo, 4> kSpaces = {{
    {Space::LinearRgb, "ramps_linear.png", "linear sRGB"},
    {Space::EncodedSrgb, "ramps_srgb.png", "encoded sRGB"},
    {Space::Lab, "ramps_lab.png", "CIE L*a*b*"},
    {Space::Hsv, "ramps_hsv.png", "HSV"},
}};

// The four ramps in one space (your Task 28.8), one row each, each pixel the colour at its
// centre's t, clamped into the gamut (Lab's straight line can leave it).
inline cg::Image ramps(Space space) {
    cg::Image image(kRampWidth, kRampRow * int(kRampPairs.size()), 3, 0.0f);
    for (std::size_t row = 0; row < kRampPairs.size(); ++row)
        for (int px = 0; px < kRampWidth; ++px) {
            const double t = (px + 0.5) / kRampWidth;
            const RGB c = interpolate(kRampPairs[row].from, kRampPairs[row].to, t, space);
            const glm::vec3 shown(glm::clamp(c, 0.0, 1.0));
            for (int py = 0; py < kRampRow - 2; ++py) // a 2-pixel black gap under each row
                image.setRgb(px, int(row) * kRampRow + py, shown);
        }
    return image;
}

} // namespace color

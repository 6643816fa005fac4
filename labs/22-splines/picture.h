// Lab 22-splines (given): the pictures the driver writes, the window shows and the image tests
// compare. Each is the control polygon in grey with its points in black, and one kind of curve
// over it, on the test bed's graph paper (cg/testbed.h). The scene is the control polygon and
// nothing else (§1.4): every curve is computed from it when it is drawn.
#pragma once
#include "cg/canvas.h"
#include "splines.h"
#include <array>
#include <string>
#include <vector>

namespace splines {

constexpr float kPaperWidthMm = 160, kPaperHeightMm = 120; // the test bed's paper
constexpr float kPixelsPerMm = 4;                          // 640 x 480 pixels
constexpr int kSamplesPerSegment = 24;                     // a polyline of 24 chords a segment
constexpr int kBezierSamples = 240;                        // chords along the whole Bézier curve

// The kinds of picture, by the name --curve takes and the file the driver writes.
enum class Curve { CatmullRom, Parameterizations, Bezier, BSpline, Subdivision };
struct CurveInfo {
    Curve curve;
    const char* name;    // --curve NAME
    const char* picture; // the file the driver writes
    const char* what;    // for the window's menu
};
constexpr std::array<CurveInfo, 5> kCurves = {{
    {Curve::CatmullRom, "catmull-rom", "catmull_rom.png", "Catmull-Rom"},
    {Curve::Parameterizations, "parameterizations", "parameterizations.png",
     "uniform, centripetal, chordal"}, // red, green, blue
    {Curve::Bezier, "bezier", "bezier.png", "Bezier"},
    {Curve::BSpline, "bspline", "bspline.png", "B-spline"},
    {Curve::Subdivision, "subdivision", "subdivision.png", "subdivision"},
}};

namespace detail {
const glm::vec3 kGrey(0.55f), kRed(0.85f, 0.1f, 0.1f), kGreen(0.05f, 0.55f, 0.15f),
    kBlue(0.05f, 0.25f, 0.85f);

// Every segment of a piecewise curve, sampled, as one polyline.
template <typename SegmentFn>
void drawPiecewise(cg::Canvas& canvas, std::size_t points, bool closed, glm::vec3 colour,
                   SegmentFn segment) {
    const std::size_t segments = segmentCount(points, closed);
    if (segments == 0) return;
    std::vector<glm::vec2> line;
    line.reserve(segments * kSamplesPerSegment + 1);
    for (std::size_t i = 0; i < segments; ++i)
        for (int k = 0; k < kSamplesPerSegment; ++k)
            line.emplace_back(segment(i, double(k) / kSamplesPerSegment));
    line.emplace_back(segment(segments - 1, 1.0));
    canvas.polygon(line, false, false, colour);
}
} // namespace detail

// What to draw: the control polygon, then the curve of the kind asked for (through your
// functions), then the points on top. `steps` is for Curve::Subdivision.
inline void drawSplines(cg::Canvas& canvas, const Points& points, Curve curve, bool closed,
                        int steps) {
    using namespace detail;
    const std::size_t n = points.size();
    const bool loop = closed && curve != Curve::Bezier; // a Bézier curve has two ends
    for (std::size_t i = 0; n >= 2 && i < (loop ? n : n - 1); ++i)
        canvas.segment(glm::vec2(points[i]), glm::vec2(points[(i + 1) % n]), kGrey, 0.25f);
    switch (curve) {
    case Curve::CatmullRom:
        drawPiecewise(canvas, n, closed, kRed, [&](std::size_t i, double t) {
            return catmullRomUniform(points, closed, i, t);
        });
        break;
    case Curve::Parameterizations:
        drawPiecewise(canvas, n, closed, kRed, [&](std::size_t i, double t) {
            return catmullRomUniform(points, closed, i, t);
        });
        drawPiecewise(canvas, n, closed, kGreen, [&](std::size_t i, double t) {
            return catmullRom(points, closed, 0.5, i, t);
        });
        drawPiecewise(canvas, n, closed, kBlue, [&](std::size_t i, double t) {
            return catmullRom(points, closed, 1.0, i, t);
        });
        break;
    case Curve::Bezier:
        if (n >= 2) {
            std::vector<glm::vec2> line;
            for (int k = 0; k <= kBezierSamples; ++k)
                line.emplace_back(deCasteljau(points, double(k) / kBezierSamples));
            canvas.polygon(line, false, false, kBlue);
        }
        break;
    case Curve::BSpline:
        drawPiecewise(canvas, n, closed, kBlue,
                      [&](std::size_t i, double t) { return bspline(points, closed, i, t); });
        break;
    case Curve::Subdivision: {
        const Points fine = subdivide(points, closed, steps);
        if (fine.size() >= 2) {
            std::vector<glm::vec2> line(fine.begin(), fine.end());
            canvas.polygon(line, closed, false, kBlue);
        }
        break;
    }
    }
    for (const Point& p : points)
        canvas.dot(glm::vec2(p), 1.0f, glm::vec3(0.0f));
}

} // namespace splines

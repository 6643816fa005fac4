#include "cg/canvas.h"
#include "cg/error.h"
#include "cairo_image.h"
#include <OpenImageIO/color.h>
#include <cairo-svg.h>
#include <cairo.h>
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <memory>
#include <stdexcept>

namespace cg {
namespace fs = std::filesystem;

namespace {

void requireFinite(glm::vec2 p, const char* what) {
    if (!std::isfinite(p.x) || !std::isfinite(p.y))
        throw std::domain_error(std::string("Canvas::") + what +
                                ": a non-finite point (NaN or infinity) reached the canvas");
}

// Sutherland-Hodgman against one edge of the rectangle; keeps the polygon's order.
std::vector<glm::vec2> clipPolygonEdge(const std::vector<glm::vec2>& in, int axis, float bound,
                                       bool keepBelow) {
    std::vector<glm::vec2> out;
    auto inside = [&](glm::vec2 p) { return keepBelow ? p[axis] <= bound : p[axis] >= bound; };
    for (size_t i = 0; i < in.size(); ++i) {
        glm::vec2 p = in[i], q = in[(i + 1) % in.size()];
        bool pin = inside(p), qin = inside(q);
        if (pin) out.push_back(p);
        if (pin != qin) {
            float t = (bound - p[axis]) / (q[axis] - p[axis]);
            out.push_back(p + t * (q - p));
        }
    }
    return out;
}

} // namespace

bool clipSegmentToRect(glm::vec2& a, glm::vec2& b, glm::vec2 lo, glm::vec2 hi) {
    // Liang-Barsky: a + t (b - a), t in [t0, t1], shrunk by each of the four half-planes.
    // Computed in double so that coordinates of 1e9 keep their meaning.
    double t0 = 0, t1 = 1;
    const double dx = double(b.x) - a.x, dy = double(b.y) - a.y;
    const double p[4] = {-dx, dx, -dy, dy};
    const double q[4] = {double(a.x) - lo.x, double(hi.x) - a.x, double(a.y) - lo.y,
                         double(hi.y) - a.y};
    for (int i = 0; i < 4; ++i) {
        if (p[i] == 0) {
            if (q[i] < 0) return false; // parallel to this edge and outside it
            continue;
        }
        const double t = q[i] / p[i];
        if (p[i] < 0) t0 = std::max(t0, t);
        else t1 = std::min(t1, t);
        if (t0 > t1) return false;
    }
    const glm::dvec2 A(a), D(dx, dy);
    glm::dvec2 na = A + t0 * D, nb = A + t1 * D;
    a = glm::vec2(na);
    b = glm::vec2(nb);
    return true;
}

Canvas::Canvas(float w, float h) : width_(w), height_(h) {
    if (!(w > 0 && h > 0 && std::isfinite(w) && std::isfinite(h)))
        throw std::invalid_argument("Canvas: width and height must be positive millimetres");
}

void Canvas::grid(float spacingMm, int majorEvery) {
    if (!(spacingMm > 0)) throw std::invalid_argument("Canvas::grid: spacing must be > 0");
    gridSpacing_ = spacingMm;
    gridMajor_ = std::max(1, majorEvery);
}

void Canvas::axes() { axes_ = true; }

void Canvas::dot(glm::vec2 c, float r, glm::vec3 colour) {
    requireFinite(c, "dot");
    dots_.push_back({c, r, colour});
}

void Canvas::segment(glm::vec2 a, glm::vec2 b, glm::vec3 colour, float w) {
    requireFinite(a, "segment");
    requireFinite(b, "segment");
    segments_.push_back({a, b, colour, w});
}

void Canvas::polygon(const std::vector<glm::vec2>& pts, bool closed, bool filled,
                     glm::vec3 colour) {
    for (auto p : pts) requireFinite(p, "polygon");
    polygons_.push_back({pts, closed, filled, colour, 0.35f});
}

void Canvas::label(glm::vec2 at, const std::string& text, float size, glm::vec3 colour) {
    requireFinite(at, "label");
    labels_.push_back({at, text, size, colour});
}

namespace {

// Draws everything in millimetres with y up; `scale` is device units per mm.
void drawAll(cairo_t* cr, const Canvas& cv, float gridSpacing, int gridMajor, bool axes,
             double scale, double deviceHeight) {
    const float W = cv.widthMm(), H = cv.heightMm();
    // Shapes are clipped a little outside the page: Cairo's fixed-point coordinates overflow
    // near 2^23 device units, and a segment from 1e9 mm away must still be drawn correctly.
    const glm::vec2 lo(-1.0f), hi(W + 1.0f, H + 1.0f);
    auto dev = [&](glm::vec2 p) { return glm::dvec2(p.x * scale, deviceHeight - p.y * scale); };
    auto line = [&](glm::vec2 a, glm::vec2 b, glm::vec3 colour, double widthMm) {
        if (!clipSegmentToRect(a, b, lo, hi)) return;
        glm::dvec2 A = dev(a), B = dev(b);
        detail::setSourceLinear(cr, colour);
        cairo_set_line_width(cr, widthMm * scale);
        cairo_move_to(cr, A.x, A.y);
        cairo_line_to(cr, B.x, B.y);
        cairo_stroke(cr);
    };

    cairo_set_source_rgb(cr, 1, 1, 1);
    cairo_paint(cr);
    cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
    cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
    if (gridSpacing > 0) {
        const glm::vec3 minor(0.60f, 0.75f, 0.90f), major(0.30f, 0.50f, 0.80f);
        int i = 0;
        for (float x = 0; x <= W + 1e-3f; x = (++i) * gridSpacing)
            line({x, 0}, {x, H}, i % gridMajor ? minor : major, 0.1);
        i = 0;
        for (float y = 0; y <= H + 1e-3f; y = (++i) * gridSpacing)
            line({0, y}, {W, y}, i % gridMajor ? minor : major, 0.1);
    }
    if (axes) {
        line({0, 0}, {W, 0}, glm::vec3(0.2f), 0.3);
        line({0, 0}, {0, H}, glm::vec3(0.2f), 0.3);
    }
    for (const auto& p : cv.polygons()) {
        if (p.points.size() < 2) continue;
        if (p.filled) {
            std::vector<glm::vec2> pts = p.points;
            pts = clipPolygonEdge(pts, 0, lo.x, false);
            pts = clipPolygonEdge(pts, 0, hi.x, true);
            pts = clipPolygonEdge(pts, 1, lo.y, false);
            pts = clipPolygonEdge(pts, 1, hi.y, true);
            if (pts.size() < 3) continue;
            detail::setSourceLinear(cr, p.colour);
            glm::dvec2 s = dev(pts[0]);
            cairo_move_to(cr, s.x, s.y);
            for (size_t i = 1; i < pts.size(); ++i) {
                glm::dvec2 d = dev(pts[i]);
                cairo_line_to(cr, d.x, d.y);
            }
            cairo_close_path(cr);
            cairo_fill(cr);
        } else {
            const size_t n = p.points.size();
            for (size_t i = 0; i + 1 < n + (p.closed ? 1 : 0); ++i)
                line(p.points[i], p.points[(i + 1) % n], p.colour, p.widthMm);
        }
    }
    for (const auto& s : cv.segments()) line(s.a, s.b, s.colour, s.widthMm);
    for (const auto& d : cv.dots()) {
        if (d.centre.x < lo.x || d.centre.y < lo.y || d.centre.x > hi.x || d.centre.y > hi.y)
            continue;
        glm::dvec2 c = dev(d.centre);
        detail::setSourceLinear(cr, d.colour);
        cairo_arc(cr, c.x, c.y, d.radiusMm * scale, 0, 2 * M_PI);
        cairo_fill(cr);
    }
    for (const auto& l : cv.labels()) {
        if (l.at.x < lo.x || l.at.y < lo.y || l.at.x > hi.x || l.at.y > hi.y) continue;
        glm::dvec2 c = dev(l.at);
        detail::setSourceLinear(cr, l.colour);
        cairo_select_font_face(cr, "DejaVu Sans", CAIRO_FONT_SLANT_NORMAL,
                               CAIRO_FONT_WEIGHT_NORMAL);
        cairo_set_font_size(cr, l.sizeMm * scale);
        cairo_move_to(cr, c.x, c.y);
        cairo_show_text(cr, l.text.c_str());
    }
}

fs::path partialPath(const fs::path& target) {
    return target.parent_path() /
           ("." + target.stem().string() + ".partial" + target.extension().string());
}

void prepare(const fs::path& target) {
    if (target.has_parent_path()) fs::create_directories(target.parent_path());
}

} // namespace

void detail::setSourceLinear(cairo_t* cr, glm::vec3 c) {
    cairo_set_source_rgb(cr, OIIO::linear_to_sRGB(c.r), OIIO::linear_to_sRGB(c.g),
                         OIIO::linear_to_sRGB(c.b));
}

Image detail::imageFromCairoRgb24(cairo_surface_t* surface, cairo_t* cr) {
    cairo_surface_flush(surface);
    if (cairo_status(cr) != CAIRO_STATUS_SUCCESS)
        throw std::runtime_error(std::string("Cairo: ") + cairo_status_to_string(cairo_status(cr)));
    // RGB24 pixels are 32-bit words 0x00RRGGBB holding sRGB-encoded bytes.
    const int w = cairo_image_surface_get_width(surface), h = cairo_image_surface_get_height(surface);
    Image encoded(w, h, 3);
    const unsigned char* base = cairo_image_surface_get_data(surface);
    const int stride = cairo_image_surface_get_stride(surface);
    for (int y = 0; y < h; ++y) {
        const uint32_t* row = reinterpret_cast<const uint32_t*>(base + size_t(y) * stride);
        for (int x = 0; x < w; ++x) {
            const uint32_t v = row[x];
            encoded.setRgb(x, y, glm::vec3((v >> 16) & 255, (v >> 8) & 255, v & 255) / 255.0f);
        }
    }
    return decodeSrgb(encoded);
}

Image Canvas::render(float pixelsPerMm) const {
    if (!(pixelsPerMm > 0)) throw std::invalid_argument("Canvas::render: pixelsPerMm must be > 0");
    const int w = int(std::ceil(width_ * pixelsPerMm - 1e-3f));
    const int h = int(std::ceil(height_ * pixelsPerMm - 1e-3f));
    std::unique_ptr<cairo_surface_t, decltype(&cairo_surface_destroy)> surface(
        cairo_image_surface_create(CAIRO_FORMAT_RGB24, w, h), cairo_surface_destroy);
    std::unique_ptr<cairo_t, decltype(&cairo_destroy)> cr(cairo_create(surface.get()),
                                                           cairo_destroy);
    drawAll(cr.get(), *this, gridSpacing_, gridMajor_, axes_, pixelsPerMm, h);
    return detail::imageFromCairoRgb24(surface.get(), cr.get());
}

void Canvas::savePng(const std::string& path, float pixelsPerMm) const {
    saveImage(render(pixelsPerMm), path);
}

void Canvas::saveSvg(const std::string& path) const {
    const fs::path target(path);
    prepare(target);
    const fs::path tmp = partialPath(target);
    const double ptPerMm = 72.0 / 25.4;
    cairo_surface_t* surface =
        cairo_svg_surface_create(tmp.c_str(), width_ * ptPerMm, height_ * ptPerMm);
    cairo_t* cr = cairo_create(surface);
    drawAll(cr, *this, gridSpacing_, gridMajor_, axes_, ptPerMm, height_ * ptPerMm);
    cairo_status_t status = cairo_status(cr);
    cairo_destroy(cr);
    cairo_surface_finish(surface);
    if (status == CAIRO_STATUS_SUCCESS) status = cairo_surface_status(surface);
    cairo_surface_destroy(surface);
    if (status != CAIRO_STATUS_SUCCESS) {
        std::error_code ec;
        fs::remove(tmp, ec);
        throw InputError(path + ": cannot write SVG: " + cairo_status_to_string(status));
    }
    fs::rename(tmp, target);
}

} // namespace cg

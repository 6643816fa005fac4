#include "cg/plot.h"
#include "cairo_image.h"
#include "cg/error.h"
#include <algorithm>
#include <cairo.h>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <memory>
#include <stdexcept>

namespace cg {
namespace fs = std::filesystem;

namespace {

// Okabe and Ito's colour-blind-safe palette (blue, vermillion, bluish green, reddish purple,
// orange, sky blue, yellow, black), given here as linear RGB.
const glm::vec3 kPalette[] = {
    {0.000f, 0.188f, 0.445f}, {0.701f, 0.109f, 0.000f}, {0.000f, 0.314f, 0.196f},
    {0.597f, 0.202f, 0.376f}, {0.913f, 0.376f, 0.000f}, {0.242f, 0.539f, 0.807f},
    {0.855f, 0.807f, 0.046f}, {0.000f, 0.000f, 0.000f},
};

bool plottable(double x, double y) {
    return std::isfinite(x) && std::isfinite(y) && x > 0 && y > 0;
}

double pow10(int k) {
    return std::pow(10.0, k);
}

Decades enclosingDecades(const std::vector<PlotSeries>& all, bool alongX) {
    double lo = INFINITY, hi = -INFINITY;
    for (const PlotSeries& s : all)
        for (size_t i = 0; i < s.x.size(); ++i)
            if (plottable(s.x[i], s.y[i])) {
                const double v = alongX ? s.x[i] : s.y[i];
                lo = std::min(lo, v);
                hi = std::max(hi, v);
            }
    if (!(lo <= hi)) return {0, 1};
    // log10 then a correction either way, so that exact powers of ten are their own decade.
    int a = int(std::floor(std::log10(lo))), b = int(std::ceil(std::log10(hi)));
    while (pow10(a) > lo)
        --a;
    while (pow10(a + 1) <= lo)
        ++a;
    while (pow10(b) < hi)
        ++b;
    while (pow10(b - 1) >= hi)
        --b;
    if (b <= a) b = a + 1;
    return {a, b};
}

// "10" with the exponent raised and smaller; `anchor` 0 centres it on x, 1 right-aligns it.
void drawPowerOfTen(cairo_t* cr, int k, double x, double y, double fontPx, double anchor) {
    const std::string base = "10", exponent = std::to_string(k);
    cairo_text_extents_t eb, ee;
    cairo_set_font_size(cr, fontPx);
    cairo_text_extents(cr, base.c_str(), &eb);
    cairo_set_font_size(cr, 0.7 * fontPx);
    cairo_text_extents(cr, exponent.c_str(), &ee);
    const double width = eb.x_advance + ee.x_advance;
    const double x0 = x - anchor * width - (1 - anchor) * 0.5 * width;
    cairo_set_font_size(cr, fontPx);
    cairo_move_to(cr, x0, y);
    cairo_show_text(cr, base.c_str());
    cairo_set_font_size(cr, 0.7 * fontPx);
    cairo_move_to(cr, x0 + eb.x_advance, y - 0.45 * fontPx);
    cairo_show_text(cr, exponent.c_str());
}

void showCentred(cairo_t* cr, const std::string& text, double x, double y) {
    cairo_text_extents_t e;
    cairo_text_extents(cr, text.c_str(), &e);
    cairo_move_to(cr, x - e.x_bearing - 0.5 * e.width, y);
    cairo_show_text(cr, text.c_str());
}

// One label every `stride` decades, so that labels never crowd: at most about ten per axis.
int labelStride(const Decades& d) {
    return std::max(1, (d.hi - d.lo + 9) / 10);
}

} // namespace

LogLogPlot::LogLogPlot(std::string title, std::string xLabel, std::string yLabel)
    : title_(std::move(title)), xLabel_(std::move(xLabel)), yLabel_(std::move(yLabel)) {}

PlotSeries& LogLogPlot::add(const std::string& name, std::vector<double> x, std::vector<double> y,
                            bool dashed) {
    if (x.size() != y.size())
        throw std::invalid_argument("LogLogPlot::add: series '" + name + "' has " +
                                    std::to_string(x.size()) + " x values but " +
                                    std::to_string(y.size()) + " y values");
    const size_t n = sizeof kPalette / sizeof kPalette[0];
    series_.push_back({name, std::move(x), std::move(y), kPalette[series_.size() % n], dashed});
    return series_.back();
}

Decades LogLogPlot::xDecades() const {
    return xFixed_ ? *xFixed_ : enclosingDecades(series_, true);
}
Decades LogLogPlot::yDecades() const {
    return yFixed_ ? *yFixed_ : enclosingDecades(series_, false);
}

void LogLogPlot::setXDecades(Decades d) {
    if (!(d.lo < d.hi)) throw std::invalid_argument("LogLogPlot::setXDecades: need lo < hi");
    xFixed_ = d;
}

void LogLogPlot::setYDecades(Decades d) {
    if (!(d.lo < d.hi)) throw std::invalid_argument("LogLogPlot::setYDecades: need lo < hi");
    yFixed_ = d;
}

PlotFrame LogLogPlot::frame(int width, int height) {
    const double fs = height / 40.0; // the label font's size in pixels
    return {6.0 * fs, 3.2 * fs, width - 1.5 * fs, height - 4.4 * fs};
}

glm::dvec2 LogLogPlot::toPixel(double x, double y, int width, int height) const {
    const PlotFrame f = frame(width, height);
    const Decades dx = xDecades(), dy = yDecades();
    const double u = (std::log10(x) - dx.lo) / (dx.hi - dx.lo);
    const double v = (std::log10(y) - dy.lo) / (dy.hi - dy.lo);
    return {f.left + u * (f.right - f.left), f.bottom - v * (f.bottom - f.top)};
}

Image LogLogPlot::render(int width, int height) const {
    if (width < 200 || height < 200 || width > 8192 || height > 8192)
        throw std::invalid_argument("LogLogPlot::render: width and height must be in [200, 8192]");
    std::unique_ptr<cairo_surface_t, decltype(&cairo_surface_destroy)> surface(
        cairo_image_surface_create(CAIRO_FORMAT_RGB24, width, height), cairo_surface_destroy);
    std::unique_ptr<cairo_t, decltype(&cairo_destroy)> owner(cairo_create(surface.get()),
                                                             cairo_destroy);
    cairo_t* cr = owner.get();
    const double fs = height / 40.0;
    const PlotFrame f = frame(width, height);
    const Decades dx = xDecades(), dy = yDecades();
    auto px = [&](double x) { return toPixel(x, 1, width, height).x; };
    auto py = [&](double y) { return toPixel(1, y, width, height).y; };

    cairo_set_source_rgb(cr, 1, 1, 1);
    cairo_paint(cr);
    cairo_select_font_face(cr, "DejaVu Sans", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);

    // Gridlines: light at each decade, lighter at 2..9 times it.
    cairo_set_line_width(cr, 1.0);
    for (int pass = 0; pass < 2; ++pass) {
        const bool minor = pass == 0;
        cairo_set_source_rgb(cr, minor ? 0.94 : 0.80, minor ? 0.94 : 0.80, minor ? 0.94 : 0.80);
        for (int k = dx.lo; k <= dx.hi; ++k)
            for (int m = minor ? 2 : 1; m <= (minor ? 9 : 1) && (k < dx.hi || m == 1); ++m) {
                const double x = std::round(px(m * pow10(k))) + 0.5;
                cairo_move_to(cr, x, f.top);
                cairo_line_to(cr, x, f.bottom);
            }
        for (int k = dy.lo; k <= dy.hi; ++k)
            for (int m = minor ? 2 : 1; m <= (minor ? 9 : 1) && (k < dy.hi || m == 1); ++m) {
                const double y = std::round(py(m * pow10(k))) + 0.5;
                cairo_move_to(cr, f.left, y);
                cairo_line_to(cr, f.right, y);
            }
        cairo_stroke(cr);
    }

    // The frame, the decade labels and the axis labels.
    cairo_set_source_rgb(cr, 0, 0, 0);
    cairo_rectangle(cr, std::round(f.left) + 0.5, std::round(f.top) + 0.5,
                    std::round(f.right - f.left), std::round(f.bottom - f.top));
    cairo_stroke(cr);
    for (int k = dx.lo; k <= dx.hi; k += labelStride(dx))
        drawPowerOfTen(cr, k, px(pow10(k)), f.bottom + 1.5 * fs, fs, 0.0);
    for (int k = dy.lo; k <= dy.hi; k += labelStride(dy))
        drawPowerOfTen(cr, k, f.left - 0.4 * fs, py(pow10(k)) + 0.35 * fs, fs, 1.0);
    cairo_set_font_size(cr, 1.05 * fs);
    showCentred(cr, xLabel_, 0.5 * (f.left + f.right), f.bottom + 3.3 * fs);
    cairo_save(cr);
    cairo_translate(cr, 1.4 * fs, 0.5 * (f.top + f.bottom));
    cairo_rotate(cr, -M_PI / 2);
    showCentred(cr, yLabel_, 0, 0);
    cairo_restore(cr);
    cairo_select_font_face(cr, "DejaVu Sans", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_BOLD);
    cairo_set_font_size(cr, 1.15 * fs);
    showCentred(cr, title_, 0.5 * (f.left + f.right), 2.0 * fs);
    cairo_select_font_face(cr, "DejaVu Sans", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);

    // The series, clipped to the frame; a left-out point breaks the line.
    cairo_save(cr);
    cairo_rectangle(cr, f.left, f.top, f.right - f.left, f.bottom - f.top);
    cairo_clip(cr);
    cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
    for (const PlotSeries& s : series_) {
        detail::setSourceLinear(cr, s.colour);
        cairo_set_line_width(cr, 2.0);
        const double dash[] = {7.0, 5.0};
        cairo_set_dash(cr, dash, s.dashed ? 2 : 0, 0);
        bool drawing = false;
        for (size_t i = 0; i < s.x.size(); ++i) {
            if (!plottable(s.x[i], s.y[i])) {
                drawing = false;
                continue;
            }
            const glm::dvec2 p = toPixel(s.x[i], s.y[i], width, height);
            if (drawing)
                cairo_line_to(cr, p.x, p.y);
            else
                cairo_move_to(cr, p.x, p.y);
            drawing = true;
        }
        cairo_stroke(cr);
        cairo_set_dash(cr, nullptr, 0, 0);
        if (s.dashed) continue;
        for (size_t i = 0; i < s.x.size(); ++i)
            if (plottable(s.x[i], s.y[i])) {
                const glm::dvec2 p = toPixel(s.x[i], s.y[i], width, height);
                cairo_arc(cr, p.x, p.y, 0.28 * fs, 0, 2 * M_PI);
                cairo_fill(cr);
            }
    }
    cairo_restore(cr);

    // The legend, in the chosen corner of the frame.
    if (!series_.empty()) {
        cairo_set_font_size(cr, 0.95 * fs);
        double textWidth = 0;
        for (const PlotSeries& s : series_) {
            cairo_text_extents_t e;
            cairo_text_extents(cr, s.name.c_str(), &e);
            textWidth = std::max(textWidth, e.x_advance);
        }
        const double row = 1.45 * fs, pad = 0.6 * fs, sample = 2.2 * fs;
        const double w = 2 * pad + sample + 0.6 * fs + textWidth,
                     h = 2 * pad + row * series_.size();
        const bool left = legend_ == Corner::TopLeft || legend_ == Corner::BottomLeft;
        const bool top = legend_ == Corner::TopLeft || legend_ == Corner::TopRight;
        const double x0 = left ? f.left + 0.8 * fs : f.right - 0.8 * fs - w;
        const double y0 = top ? f.top + 0.8 * fs : f.bottom - 0.8 * fs - h;
        cairo_rectangle(cr, x0, y0, w, h);
        cairo_set_source_rgb(cr, 1, 1, 1);
        cairo_fill_preserve(cr);
        cairo_set_source_rgb(cr, 0.6, 0.6, 0.6);
        cairo_set_line_width(cr, 1.0);
        cairo_stroke(cr);
        for (size_t i = 0; i < series_.size(); ++i) {
            const PlotSeries& s = series_[i];
            const double yMid = y0 + pad + (i + 0.5) * row;
            detail::setSourceLinear(cr, s.colour);
            cairo_set_line_width(cr, 2.0);
            const double dash[] = {7.0, 5.0};
            cairo_set_dash(cr, dash, s.dashed ? 2 : 0, 0);
            cairo_move_to(cr, x0 + pad, yMid);
            cairo_line_to(cr, x0 + pad + sample, yMid);
            cairo_stroke(cr);
            cairo_set_dash(cr, nullptr, 0, 0);
            if (!s.dashed) {
                cairo_arc(cr, x0 + pad + 0.5 * sample, yMid, 0.28 * fs, 0, 2 * M_PI);
                cairo_fill(cr);
            }
            cairo_set_source_rgb(cr, 0, 0, 0);
            cairo_move_to(cr, x0 + pad + sample + 0.6 * fs, yMid + 0.35 * fs);
            cairo_show_text(cr, s.name.c_str());
        }
    }

    return detail::imageFromCairoRgb24(surface.get(), cr);
}

void LogLogPlot::savePng(const std::string& path, int width, int height) const {
    saveImage(render(width, height), path);
}

// ------------------------------------------------------------------------------------ CSV

namespace {
std::string csvCell(const std::string& s) {
    if (s.find_first_of(",\"\n\r") == std::string::npos) return s;
    std::string q = "\"";
    for (char c : s)
        q += c == '"' ? std::string("\"\"") : std::string(1, c);
    return q + "\"";
}

std::string csvLine(const std::vector<std::string>& cells) {
    std::string line;
    for (size_t i = 0; i < cells.size(); ++i)
        line += (i ? "," : "") + csvCell(cells[i]);
    return line + "\n";
}
} // namespace

CsvTable::CsvTable(std::vector<std::string> columns) : columns_(std::move(columns)) {
    if (columns_.empty()) throw std::invalid_argument("CsvTable: a table needs columns");
}

void CsvTable::addRow(std::vector<std::string> cells) {
    if (cells.size() != columns_.size())
        throw std::invalid_argument("CsvTable::addRow: " + std::to_string(cells.size()) +
                                    " cells for " + std::to_string(columns_.size()) + " columns");
    rows_.push_back(std::move(cells));
}

std::string CsvTable::number(double value) {
    if (std::isnan(value)) return "nan";
    if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
    // The shortest of the texts that read back exactly: 10 is "10", not "1e+01".
    std::string best;
    for (int digits = 1; digits <= 17; ++digits) {
        char text[40];
        std::snprintf(text, sizeof text, "%.*g", digits, value);
        if (std::strtod(text, nullptr) == value &&
            (best.empty() || std::strlen(text) < best.size()))
            best = text;
    }
    return best;
}

std::string CsvTable::text() const {
    std::string all = csvLine(columns_);
    for (const auto& r : rows_)
        all += csvLine(r);
    return all;
}

void CsvTable::save(const std::string& path) const {
    const fs::path target(path);
    std::error_code ec;
    if (target.has_parent_path()) fs::create_directories(target.parent_path(), ec);
    // Written beside the target, then renamed: a reader never sees half a table.
    const fs::path tmp = target.parent_path() / ("." + target.filename().string() + ".partial");
    {
        std::ofstream out(tmp, std::ios::binary);
        out << text();
        out.close();
        if (!out) {
            fs::remove(tmp, ec);
            throw InputError(path + ": cannot write CSV file");
        }
    }
    fs::rename(tmp, target, ec);
    if (ec) {
        fs::remove(tmp, ec);
        throw InputError(path + ": cannot write CSV file");
    }
}

void saveStudy(const std::filesystem::path& dir, const CsvTable& table,
               std::initializer_list<StudyPlot> plots) {
    table.save((dir / "study.csv").string());
    for (const StudyPlot& p : plots)
        p.plot.savePng((dir / p.file).string());
    std::printf("wrote %s\n", (dir / "study.csv").c_str());
    for (const StudyPlot& p : plots)
        std::printf("wrote %s\n", (dir / p.file).c_str());
}

} // namespace cg

// Log-log plots and CSV tables for the speed/accuracy studies (common/README.md, "Speed and
// accuracy"): named series on axes marked in decades, labelled axes, a legend; drawn by Cairo
// to an Image or a PNG. The numbers behind a plot go to a CSV file beside it.
#pragma once
#include "cg/image.h"
#include <filesystem>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <initializer_list>
#include <optional>
#include <string>
#include <vector>

namespace cg {

struct PlotSeries {
    std::string name;         // shown in the legend
    std::vector<double> x, y; // the points; one that is not finite and > 0 is left out
    glm::vec3 colour{0.0f};   // linear RGB
    bool dashed = false;      // a dashed line without markers: a bound, a reference slope
};

// Whole powers of ten, [10^lo, 10^hi], lo < hi.
struct Decades {
    int lo = 0, hi = 1;
};

// Where the legend goes, inside the plotting area: put it where the data are not.
enum class Corner { TopLeft, TopRight, BottomLeft, BottomRight };

// The plotting area inside the picture, in pixels from the top left.
struct PlotFrame {
    double left, top, right, bottom;
};

class LogLogPlot {
public:
    LogLogPlot(std::string title, std::string xLabel, std::string yLabel);

    // Adds a series coloured from a fixed palette (in order). Throws std::invalid_argument when
    // x and y differ in length. The returned reference lives until the next add().
    PlotSeries& add(const std::string& name, std::vector<double> x, std::vector<double> y,
                    bool dashed = false);
    const std::vector<PlotSeries>& series() const { return series_; }
    void setLegendCorner(Corner corner) { legend_ = corner; } // TopLeft unless set

    // The decades that enclose every plotted point: a point at 3 and one at 4500 give [0, 4]; a
    // point exactly at 100 gives [2, 3]. No plottable point at all gives [0, 1].
    Decades xDecades() const;
    Decades yDecades() const;
    // Fixed ranges instead (to make room for the legend, or to compare plots); what falls
    // outside is clipped. Throws std::invalid_argument unless lo < hi.
    void setXDecades(Decades d);
    void setYDecades(Decades d);

    // Where the plotting area lies in a picture of this size, and where a point lands in it.
    static PlotFrame frame(int width, int height);
    glm::dvec2 toPixel(double x, double y, int width, int height) const;

    // Draws on white: title, frame, gridlines and labels at every decade (every second one or
    // more when there are many), minor gridlines at 2..9 times each, the axis labels, the series,
    // the legend. Throws std::invalid_argument unless 200 <= width, height <= 8192.
    Image render(int width = 800, int height = 560) const;
    void savePng(const std::string& path, int width = 800, int height = 560) const;

private:
    std::string title_, xLabel_, yLabel_;
    std::vector<PlotSeries> series_;
    Corner legend_ = Corner::TopLeft;
    std::optional<Decades> xFixed_, yFixed_;
};

// A table of numbers, written as CSV (RFC 4180: a cell holding a comma, a quote or a line
// break is quoted, its quotes doubled; lines end in \n).
class CsvTable {
public:
    explicit CsvTable(std::vector<std::string> columns); // throws std::invalid_argument if none
    void addRow(std::vector<std::string> cells); // throws std::invalid_argument unless one a column
    size_t rows() const { return rows_.size(); }

    // The shortest text that reads back as exactly this double ("0.1", "10", "1e-300", "nan").
    static std::string number(double value);

    std::string text() const;
    void save(const std::string& path) const; // the whole file or none; throws cg::InputError

private:
    std::vector<std::string> columns_;
    std::vector<std::vector<std::string>> rows_;
};

// One plot of a study and the file name it is saved under in the study's folder.
struct StudyPlot {
    std::string file; // "study.png", "study_time.png", ...
    const LogLogPlot& plot;
};

// The end of every lab's --study: the table as dir/study.csv, then each plot as dir/file at
// 800 x 560, then one line "wrote PATH" per file on stdout. Throws cg::InputError as
// CsvTable::save and LogLogPlot::savePng do.
void saveStudy(const std::filesystem::path& dir, const CsvTable& table,
               std::initializer_list<StudyPlot> plots);

} // namespace cg

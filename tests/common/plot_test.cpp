#include "cg/error.h"
#include "cg/image.h"
#include "cg/plot.h"
#include "cg/testing.h"
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <glm/glm.hpp>
#include <gtest/gtest.h>
#include <sstream>

namespace fs = std::filesystem;

namespace {

// How many pixels are within `tol` (linear, per channel) of `colour`.
long pixelsNear(const cg::Image& img, glm::vec3 colour, float tol, int x0 = 0, int y0 = 0,
                int x1 = -1, int y1 = -1) {
    if (x1 < 0) x1 = img.width;
    if (y1 < 0) y1 = img.height;
    long n = 0;
    for (int y = y0; y < y1; ++y)
        for (int x = x0; x < x1; ++x) {
            const glm::vec3 d = glm::abs(img.rgb(x, y) - colour);
            if (d.r <= tol && d.g <= tol && d.b <= tol) ++n;
        }
    return n;
}

std::string readFile(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

} // namespace

// ---------------------------------------------------------------- axes in decades

// 3 lies in [10^0, 10^1) and 4500 in (10^3, 10^4]: the x axis runs over decades 0 to 4.
TEST(Plot, AxesEncloseTheDataInWholeDecades) {
    cg::LogLogPlot plot("t", "x", "y");
    plot.add("a", {3, 40, 4500}, {2e-7, 1e-3, 0.5});
    EXPECT_EQ(plot.xDecades().lo, 0);
    EXPECT_EQ(plot.xDecades().hi, 4);
    EXPECT_EQ(plot.yDecades().lo, -7); // 2e-7 is in [1e-7, 1e-6)
    EXPECT_EQ(plot.yDecades().hi, 0);  // 0.5 is in (0.1, 1]
}

// Exact powers of ten are their own decade's ends, not pushed one further out; a single value
// still gets one whole decade.
TEST(Plot, ExactPowersOfTenAreDecadeEnds) {
    cg::LogLogPlot plot("t", "x", "y");
    plot.add("a", {1, 1000}, {1e-3, 1e-3});
    EXPECT_EQ(plot.xDecades().lo, 0);
    EXPECT_EQ(plot.xDecades().hi, 3);
    EXPECT_EQ(plot.yDecades().lo, -3);
    EXPECT_EQ(plot.yDecades().hi, -2);
}

// Log axes have no place for 0, negative numbers, infinities or NaN: such points are left out
// of the ranges (and of the picture), and a plot of nothing plottable still draws.
TEST(Plot, PointsThatCannotBeOnLogAxesAreLeftOut) {
    cg::LogLogPlot plot("t", "x", "y");
    plot.add("a", {0, -5, 10, INFINITY, NAN, 20}, {1, 1, 5, 1, 1, 0});
    EXPECT_EQ(plot.xDecades().lo, 1); // only (10, 5) is plottable
    EXPECT_EQ(plot.xDecades().hi, 2);
    EXPECT_EQ(plot.yDecades().lo, 0);
    EXPECT_EQ(plot.yDecades().hi, 1);
    cg::LogLogPlot empty("t", "x", "y");
    empty.add("none", {0}, {-1});
    EXPECT_EQ(empty.xDecades().lo, 0);
    EXPECT_EQ(empty.xDecades().hi, 1);
    const cg::Image img = empty.render(300, 200);
    EXPECT_EQ(img.width, 300);
}

// A fixed range replaces the data's; points beyond it are clipped, not a reason to widen it.
TEST(Plot, FixedDecadesOverrideTheData) {
    cg::LogLogPlot plot("t", "x", "y");
    plot.add("a", {1, 1e6}, {1e-20, 1e20});
    plot.setYDecades({-5, 5});
    EXPECT_EQ(plot.yDecades().lo, -5);
    EXPECT_EQ(plot.yDecades().hi, 5);
    EXPECT_EQ(plot.xDecades().hi, 6); // x still follows the data
    plot.setXDecades({0, 2});
    EXPECT_EQ(plot.xDecades().hi, 2);
    EXPECT_THROW(plot.setXDecades({3, 3}), std::invalid_argument);
    EXPECT_EQ(plot.render(300, 200).height, 200); // a series far outside the frame draws clipped
}

TEST(Plot, SeriesOfUnequalLengthsAreRefused) {
    cg::LogLogPlot plot("t", "x", "y");
    EXPECT_THROW(plot.add("a", {1, 2}, {1}), std::invalid_argument);
    EXPECT_TRUE(plot.series().empty());
}

// Successive series take successive palette colours, so they can be told apart.
TEST(Plot, SeriesGetDistinctColours) {
    cg::LogLogPlot plot("t", "x", "y");
    const glm::vec3 a = plot.add("a", {1, 10}, {1, 10}).colour;
    const glm::vec3 b = plot.add("b", {1, 10}, {10, 1}).colour;
    EXPECT_GT(glm::length(a - b), 0.1f);
}

// ---------------------------------------------------------------- the picture

// A point maps linearly in log10 onto the frame: the middle decade of [10^0, 10^2] is the
// middle of the frame, the ends are its edges.
TEST(Plot, PointsLandByTheirLogarithms) {
    cg::LogLogPlot plot("t", "x", "y");
    plot.add("a", {1, 100}, {1, 100});
    const cg::PlotFrame f = cg::LogLogPlot::frame(800, 560);
    const glm::dvec2 mid = plot.toPixel(10, 10, 800, 560);
    EXPECT_NEAR(mid.x, 0.5 * (f.left + f.right), 1e-9);
    EXPECT_NEAR(mid.y, 0.5 * (f.top + f.bottom), 1e-9);
    const glm::dvec2 corner = plot.toPixel(1, 100, 800, 560);
    EXPECT_NEAR(corner.x, f.left, 1e-9);
    EXPECT_NEAR(corner.y, f.top, 1e-9); // y up: the largest value at the top
    EXPECT_LT(f.left, f.right);
    EXPECT_LT(f.top, f.bottom);
}

// A horizontal series at y = 10 on a [1, 100] axis is drawn in its colour across the middle
// row of the frame, and nowhere near the top or bottom of the frame.
TEST(Plot, RendersASeriesWhereItBelongs) {
    cg::LogLogPlot plot("A horizontal line", "x", "y");
    plot.add("ten", {1, 3, 30, 100}, {10, 10, 10, 10});
    plot.add("bounds", {1, 100}, {1, 100}, /*dashed=*/true); // sets the y axis to [1, 100]
    const int W = 800, H = 560;
    const cg::Image img = plot.render(W, H);
    ASSERT_EQ(img.width, W);
    ASSERT_EQ(img.height, H);
    const glm::vec3 colour = plot.series()[0].colour;
    const cg::PlotFrame f = cg::LogLogPlot::frame(W, H);
    const int midRow = int(0.5 * (f.top + f.bottom));
    // On the middle row, right of the legend: most of the frame's width is the series' colour.
    const int x0 = int(f.left + 0.5 * (f.right - f.left)), x1 = int(f.right) - 2;
    EXPECT_GT(pixelsNear(img, colour, 0.02f, x0, midRow, x1, midRow + 1), 0.9 * (x1 - x0));
    EXPECT_EQ(pixelsNear(img, colour, 0.02f, x0, int(f.bottom) - 40, x1, int(f.bottom) - 2), 0);
    EXPECT_GT(img.rgb(2, 2).r, 0.99f); // white paper in the corner, outside the frame
}

// The title, axis labels, decade labels and legend are drawn in black: there is ink below the
// frame (x label and decades), left of it (y label and decades) and in the legend box.
TEST(Plot, LabelsAndLegendAreDrawn) {
    cg::LogLogPlot plot("Title", "distance", "error");
    plot.add("some series", {1, 1e4}, {1e-8, 1});
    const int W = 800, H = 560;
    const cg::Image img = plot.render(W, H);
    const cg::PlotFrame f = cg::LogLogPlot::frame(W, H);
    const glm::vec3 black(0.0f);
    EXPECT_GT(pixelsNear(img, black, 0.05f, int(f.left), int(f.bottom) + 3, int(f.right), H), 50);
    EXPECT_GT(pixelsNear(img, black, 0.05f, 0, int(f.top), int(f.left) - 2, int(f.bottom)), 50);
    EXPECT_GT(pixelsNear(img, black, 0.05f, 0, 0, W, int(f.top) - 2), 50); // the title
    // The legend sits in the frame's upper left: its text is black ink inside the frame there.
    EXPECT_GT(pixelsNear(img, black, 0.05f, int(f.left) + 3, int(f.top) + 3, int(f.left) + 300,
                         int(f.top) + 60),
              20);
}

// Asked for the lower right, the legend leaves the upper left clear.
TEST(Plot, LegendGoesToTheChosenCorner) {
    cg::LogLogPlot plot("", "", "");
    plot.add("a long legend entry", {1, 10}, {1e3, 1e3}); // a line along the top of the frame
    plot.add("another", {1, 10}, {1, 1}, true);           // and a dashed one along the bottom
    plot.setLegendCorner(cg::Corner::BottomRight);
    const int W = 800, H = 560;
    const cg::Image img = plot.render(W, H);
    const cg::PlotFrame f = cg::LogLogPlot::frame(W, H);
    const glm::vec3 black(0.0f);
    const int midY = int(0.5 * (f.top + f.bottom)), midX = int(0.5 * (f.left + f.right));
    EXPECT_EQ(pixelsNear(img, black, 0.05f, int(f.left) + 3, int(f.top) + 3, midX, midY), 0);
    EXPECT_GT(pixelsNear(img, black, 0.05f, midX, midY, int(f.right) - 3, int(f.bottom) - 3), 20);
}

TEST(Plot, SavesAPngOfTheRequestedSize) {
    cg::LogLogPlot plot("t", "x", "y");
    plot.add("a", {1, 10, 100}, {1, 0.1, 0.01});
    const std::string path = cg::testing::artifactDir() + "/plot.png";
    plot.savePng(path, 640, 400);
    const cg::Image back = cg::loadImage(path);
    EXPECT_EQ(back.width, 640);
    EXPECT_EQ(back.height, 400);
    EXPECT_THROW(plot.render(10, 400), std::invalid_argument);
}

// ---------------------------------------------------------------- CSV

TEST(Csv, WritesAHeaderAndRows) {
    cg::CsvTable t({"variant", "error"});
    t.addRow({"float", cg::CsvTable::number(0.5)});
    t.addRow({"double", cg::CsvTable::number(1e-300)});
    EXPECT_EQ(t.rows(), 2u);
    EXPECT_EQ(t.text(), "variant,error\nfloat,0.5\ndouble,1e-300\n");
}

// RFC 4180: a cell with a comma, a quote or a line break is quoted and its quotes doubled.
TEST(Csv, QuotesCellsThatNeedIt) {
    cg::CsvTable t({"name"});
    t.addRow({"a, b"});
    t.addRow({"say \"hi\""});
    t.addRow({"two\nlines"});
    EXPECT_EQ(t.text(), "name\n\"a, b\"\n\"say \"\"hi\"\"\"\n\"two\nlines\"\n");
}

// Numbers are written in the fewest characters that read back exactly: 0.1 as "0.1", 10 as
// "10", a million as "1e+06", 1/3 with all 16 or 17 digits.
TEST(Csv, NumbersReadBackExactly) {
    for (double v : {0.1, 1.0 / 3, 123456789.0, 6.02214076e23, 5e-324, -2.5, 0.0}) {
        const std::string s = cg::CsvTable::number(v);
        EXPECT_EQ(std::strtod(s.c_str(), nullptr), v) << s;
    }
    EXPECT_EQ(cg::CsvTable::number(0.1), "0.1");
    EXPECT_EQ(cg::CsvTable::number(10), "10");
    EXPECT_EQ(cg::CsvTable::number(1e6), "1e+06");
    EXPECT_EQ(cg::CsvTable::number(NAN), "nan");
    EXPECT_EQ(cg::CsvTable::number(-INFINITY), "-inf");
}

TEST(Csv, RowsMustFitTheColumns) {
    cg::CsvTable t({"a", "b"});
    EXPECT_THROW(t.addRow({"1"}), std::invalid_argument);
    EXPECT_THROW(t.addRow({"1", "2", "3"}), std::invalid_argument);
    EXPECT_EQ(t.rows(), 0u);
    EXPECT_THROW(cg::CsvTable({}), std::invalid_argument);
}

// The file appears whole, with the text, and nothing else is left beside it.
TEST(Csv, SavesTheWholeFileAndNothingElse) {
    const fs::path dir = fs::path(cg::testing::artifactDir()) / "csv";
    fs::remove_all(dir);
    cg::CsvTable t({"x", "y"});
    t.addRow({"1", "2"});
    t.save((dir / "study.csv").string());
    EXPECT_EQ(readFile(dir / "study.csv"), "x,y\n1,2\n");
    int files = 0;
    for (const auto& e : fs::directory_iterator(dir))
        files += e.is_regular_file();
    EXPECT_EQ(files, 1);
}

TEST(Csv, AnUnwritablePathIsAnInputError) {
    const fs::path dir = fs::path(cg::testing::artifactDir()) / "blocked";
    fs::remove_all(dir);
    fs::create_directories(dir.parent_path());
    std::ofstream(dir) << "a file where a folder should be";
    cg::CsvTable t({"x"});
    EXPECT_THROW(t.save((dir / "study.csv").string()), cg::InputError);
    fs::remove(dir);
}

// ---------------------------------------------------------------- a study's files

// The table and every plot land in the folder under their names, and each is announced once.
TEST(Study, SavesTheTableAndEachPlotAndSaysWhere) {
    const fs::path dir = fs::path(cg::testing::artifactDir()) / "study";
    fs::remove_all(dir);
    fs::create_directories(dir);
    cg::CsvTable t({"x", "y"});
    t.addRow({"1", "2"});
    cg::LogLogPlot error("e", "x", "y"), time("t", "x", "y");
    error.add("a", {1, 10}, {1, 0.1});
    time.add("a", {1, 10}, {1, 10});
    ::testing::internal::CaptureStdout();
    cg::saveStudy(dir, t, {{"study.png", error}, {"study_time.png", time}});
    const std::string said = ::testing::internal::GetCapturedStdout();
    EXPECT_EQ(readFile(dir / "study.csv"), "x,y\n1,2\n");
    for (const char* name : {"study.png", "study_time.png"}) {
        const cg::Image back = cg::loadImage((dir / name).string());
        EXPECT_EQ(back.width, 800) << name;
        EXPECT_EQ(back.height, 560) << name;
    }
    EXPECT_EQ(said, "wrote " + (dir / "study.csv").string() + "\nwrote " +
                        (dir / "study.png").string() + "\nwrote " +
                        (dir / "study_time.png").string() + "\n");
}

// Lab 19-resample: the study (given). Which kernel should a resize use: how close does each come
// to the ideal band-limited answer, and what does its width cost in time?
#include "study.h"

#include "resample.h"

#include <cg/plot.h>
#include <cg/timing.h>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>
#include <vector>

namespace resample {

namespace {

// One wave of the test picture, on the unit square: amplitude cos(2 pi (fx x + fy y) + phase),
// fx, fy in cycles per picture width.
struct Wave {
    double fx, fy, amplitude, phase;
};
// Below 16 cycles per picture: under the Nyquist frequency of every grid of the study (32
// pixels and up), so they are what the resized picture should keep.
const std::vector<Wave> kKept = {
    {3, 1, 0.12, 0.3}, {-5, 7, 0.10, 1.1}, {12, -4, 0.08, 2.0}, {9, 10, 0.06, 0.7}};
// Between 40 and 60 cycles: above a 64-pixel output's Nyquist frequency (32), below a 128-pixel
// input's (64): a shrink to 64 must remove them, and whatever of them is left is alias or leak.
const std::vector<Wave> kRemoved = {{40, 5, 0.10, 0.4}, {-30, 45, 0.08, 1.3}, {55, -20, 0.06, 2.2}};

double picture(double x, double y, bool withRemoved) {
    double v = 0.5;
    for (const Wave& w : kKept)
        v += w.amplitude * std::cos(2 * std::numbers::pi * (w.fx * x + w.fy * y) + w.phase);
    if (withRemoved)
        for (const Wave& w : kRemoved)
            v += w.amplitude * std::cos(2 * std::numbers::pi * (w.fx * x + w.fy * y) + w.phase);
    return v;
}

// The picture at the centres of an n x n grid's pixels, (x + 1/2) / n.
cg::Grid sampled(int n, bool withRemoved) {
    cg::Grid g(n, n);
    for (int y = 0; y < n; ++y)
        for (int x = 0; x < n; ++x)
            g.at(x, y) = picture((x + 0.5) / n, (y + 0.5) / n, withRemoved);
    return g;
}

double rms(const cg::Grid& a, const cg::Grid& b) {
    double sum = 0;
    for (size_t i = 0; i < a.values.size(); ++i)
        sum += (a.values[i] - b.values[i]) * (a.values[i] - b.values[i]);
    return std::sqrt(sum / double(a.values.size()));
}

} // namespace

void runStudy(const std::filesystem::path& out, bool quiet) {
    cg::CsvTable csv({"direction", "filter", "factor", "input", "output", "rms_error", "ms"});
    cg::LogLogPlot shrinkPlot("Shrinking to 64 x 64 by 2, 4 and 8: error against time",
                              "milliseconds (median of 5 runs, one thread)",
                              "RMS error against the ideal band-limited picture");
    cg::LogLogPlot enlargePlot("Enlarging to 256 x 256 by 2, 4 and 8: error against time",
                               "milliseconds (median of 5 runs, one thread)",
                               "RMS error against the ideal band-limited picture");
    if (!quiet)
        std::printf("\nthe study: %-8s %-9s %6s %8s %8s %12s %10s\n", "", "filter", "factor",
                    "input", "output", "rms error", "ms");
    const auto run = [&](bool shrinking, cg::Filter f, int factor, std::vector<double>& ms,
                         std::vector<double>& err) {
        const int outSize = shrinking ? 64 : 256;
        const int inSize = shrinking ? outSize * factor : outSize / factor;
        const cg::Grid input = sampled(inSize, shrinking);
        const cg::Grid ideal = sampled(outSize, false);
        cg::Grid result;
        const double seconds = cg::medianSeconds(
            5, [&] { result = resize(input, outSize, outSize, cg::Kernel{f}, cg::Border::Wrap); });
        const double e = rms(result, ideal);
        const char* direction = shrinking ? "shrink" : "enlarge";
        csv.addRow({direction, cg::Kernel{f}.name(), std::to_string(factor), std::to_string(inSize),
                    std::to_string(outSize), cg::CsvTable::number(e),
                    cg::CsvTable::number(seconds * 1e3)});
        ms.push_back(seconds * 1e3);
        err.push_back(e);
        if (!quiet)
            std::printf("            %-8s %-9s %6d %8d %8d %12.3g %10.3f\n", direction,
                        cg::Kernel{f}.name(), factor, inSize, outSize, e, seconds * 1e3);
    };
    for (bool shrinking : {true, false})
        for (cg::Filter f : cg::kFilters) {
            std::vector<double> ms, err;
            for (int factor : {2, 4, 8})
                run(shrinking, f, factor, ms, err);
            (shrinking ? shrinkPlot : enlargePlot).add(cg::Kernel{f}.name(), ms, err);
        }
    shrinkPlot.setLegendCorner(cg::Corner::BottomLeft);
    enlargePlot.setLegendCorner(cg::Corner::BottomLeft);
    cg::saveStudy(out, csv, {{"study.png", shrinkPlot}, {"study_enlarge.png", enlargePlot}});
}

} // namespace resample

// Lab 18-sampling: the study (given). How wide must a prefilter be, and of what shape, to keep
// aliasing out of a sampled zone plate, and what does the width cost in blur and in time?
#include "study.h"

#include "pictures.h"
#include "sampling.h"

#include <cg/plot.h>
#include <cg/timing.h>
#include <cstdio>
#include <string>
#include <vector>

namespace sampling {

void runStudy(const std::filesystem::path& out, bool quiet) {
    const cg::ZonePlate plate{kPlateSize, 1.0};
    const std::vector<double> scales = {0.5, 0.75, 1.0, 1.5, 2.0, 3.0};
    cg::CsvTable csv({"filter", "scale", "supersamples", "taps", "aliased", "passband", "ms"});
    cg::LogLogPlot width("Aliasing left in a 128 x 128 zone plate by the prefilter's width",
                         "filter scale (pixels)", "aliased energy (point sampling = 1)");
    cg::LogLogPlot time("The price of less aliasing: time against aliasing",
                        "aliased energy (point sampling = 1)",
                        "milliseconds (median of 5 runs, 5 x 5 supersamples)");
    if (!quiet)
        std::printf("\nthe study: a %d x %d zone plate (1 cycle per pixel at the edges) through "
                    "each prefilter, %d x %d supersamples:\n  %-9s %6s %5s %10s %10s %10s\n",
                    plate.size, plate.size, kSupersamples, kSupersamples, "filter", "scale", "taps",
                    "aliased", "passband", "ms");
    const auto run = [&](cg::Filter f, double scale, int m, std::vector<double>& xs,
                         std::vector<double>& aliased, std::vector<double>& ms) {
        cg::Grid g;
        const double seconds = cg::medianSeconds(5, [&] {
            g = prefilterAndSample(plate, plate.size, plate.size, cg::Kernel{f}, scale, m);
        });
        const cg::AliasingMeasure a = cg::measureAliasing(g, plate);
        const size_t taps = discreteKernel(cg::Kernel{f}, scale * m).weights.size();
        csv.addRow({cg::Kernel{f}.name(), cg::CsvTable::number(scale), std::to_string(m),
                    std::to_string(taps), cg::CsvTable::number(a.aliased),
                    cg::CsvTable::number(a.passband), cg::CsvTable::number(seconds * 1e3)});
        xs.push_back(scale);
        aliased.push_back(a.aliased);
        ms.push_back(seconds * 1e3);
        if (!quiet)
            std::printf("  %-9s %6.2f %5zu %10.2g %10.4f %10.2f\n",
                        m == 1 ? "point" : cg::Kernel{f}.name(), scale, taps, a.aliased, a.passband,
                        seconds * 1e3);
    };
    std::vector<double> px, pa, pm;
    run(cg::Filter::Box, 1.0, 1, px, pa, pm); // point sampling: the baseline
    for (cg::Filter f : cg::kFilters) {
        std::vector<double> xs, aliased, ms;
        for (double s : scales)
            run(f, s, kSupersamples, xs, aliased, ms);
        width.add(cg::Kernel{f}.name(), xs, aliased);
        time.add(cg::Kernel{f}.name(), aliased, ms);
    }
    width.add("point sampling", {scales.front(), scales.back()}, {pa[0], pa[0]}, true).colour =
        glm::vec3(0.5f);
    width.setLegendCorner(cg::Corner::BottomLeft);
    width.setYDecades({-8, 1}); // room above point sampling's line at 1
    time.setLegendCorner(cg::Corner::TopRight);
    cg::saveStudy(out, csv, {{"study.png", width}, {"study_time.png", time}});
}

} // namespace sampling

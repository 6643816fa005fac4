// Lab 20-texturing: the study (given). Which lookup keeps the alias out of a shrunk texture,
// how much of the wanted detail does it keep, and what does it cost?
#include "study.h"

#include "pictures.h"

#include <cg/plot.h>
#include <cg/timing.h>
#include <cstdio>
#include <string>
#include <vector>

namespace texturing {

void runStudy(const std::filesystem::path& out, bool quiet) {
    const Pyramid plate = mipPyramid(zonePlateTexture());
    const cg::ZonePlate seen{kPlateSize, 1.0};
    struct Run {
        Filter filter;
        double footprint;
    };
    const std::vector<Run> runs = {{Filter::Nearest, 1.0},   {Filter::Bilinear, 1.0},
                                   {Filter::Trilinear, 0.5}, {Filter::Trilinear, 0.75},
                                   {Filter::Trilinear, 1.0}, {Filter::Trilinear, 1.5},
                                   {Filter::Trilinear, 2.0}, {Filter::Trilinear, 4.0}};
    cg::CsvTable csv({"filter", "footprint", "aliased", "passband", "ms"});
    cg::LogLogPlot plot("A 512-texel zone plate shrunk to 128 pixels: time against aliasing",
                        "aliased energy (point sampling = 1)",
                        "milliseconds for 128 x 128 lookups (median of 5 runs)");
    if (!quiet)
        std::printf("\nthe study: the %d-texel zone plate shrunk to %d x %d pixels (1 cycle a "
                    "pixel at the edges):\n  %-10s %9s %10s %10s %10s\n",
                    kPlateTexels, kPlateSize, kPlateSize, "filter", "footprint", "aliased",
                    "passband", "ms");
    std::vector<double> tx, ty;
    for (const Run& r : runs) {
        cg::Grid g;
        const double seconds =
            cg::medianSeconds(5, [&] { g = shrunkPlate(plate, r.filter, r.footprint); });
        const cg::AliasingMeasure a = cg::measureAliasing(g, seen);
        csv.addRow({filterName(r.filter), cg::CsvTable::number(r.footprint),
                    cg::CsvTable::number(a.aliased), cg::CsvTable::number(a.passband),
                    cg::CsvTable::number(seconds * 1e3)});
        if (r.filter != Filter::Trilinear)
            plot.add(filterName(r.filter), {std::max(a.aliased, 1e-6)}, {seconds * 1e3});
        if (r.filter == Filter::Trilinear)
            tx.push_back(std::max(a.aliased, 1e-6)), ty.push_back(seconds * 1e3);
        if (!quiet)
            std::printf("  %-10s %9.2f %10.3g %10.4f %10.3f\n", filterName(r.filter), r.footprint,
                        a.aliased, a.passband, seconds * 1e3);
    }
    plot.add("trilinear, footprint x1/2 to x4", tx, ty);
    plot.setLegendCorner(cg::Corner::BottomLeft);
    cg::saveStudy(out, csv, {{"study.png", plot}});
}

} // namespace texturing

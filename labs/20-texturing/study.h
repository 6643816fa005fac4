// Lab 20-texturing: the study run by --study (given; handouts/20-texturing.md, "The study").
#pragma once
#include <filesystem>

namespace texturing {

// The 512-texel zone-plate texture shrunk to 128 x 128 (pictures.h, shrunkPlate) by nearest,
// bilinear, and trilinear with the footprint scaled by 1/2 to 4: the aliasing left and
// the passband kept (cg::measureAliasing) and the median time of 5 runs. Writes study.csv and
// study.png (time against aliasing) into `out` and prints the table.
void runStudy(const std::filesystem::path& out, bool quiet);

} // namespace texturing

// Lab 17-compositing: the study run by --study (given; handouts/17-compositing.md, "The study").
#pragma once
#include <filesystem>

namespace comp {

// N identical layers composited by your over into an accumulator stored, after every layer, as
// 8-bit linear, 8-bit sRGB, half or float values, against the exact stack (a closed form): the
// error at N = 1 .. 1024, the memory per pixel and the median time per layer. Writes study.csv
// and study.png into `out` and prints the table.
void runStudy(const std::filesystem::path& out);

} // namespace comp

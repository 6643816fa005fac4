// Lab 18-sampling: the study run by --study (given; handouts/18-sampling.md, "The study").
#pragma once
#include <filesystem>

namespace sampling {

// The zone plate (128 x 128, twice Nyquist at the edges) through every kernel at scales 0.5 to
// 3, 5 x 5 supersamples a pixel, by your prefilterAndSample: the aliasing left and the
// passband kept (cg::measureAliasing) and the median time of 5 runs. Writes study.csv,
// study.png (aliasing against filter width) and study_time.png (time against aliasing) into
// `out` and prints the table.
void runStudy(const std::filesystem::path& out, bool quiet);

} // namespace sampling

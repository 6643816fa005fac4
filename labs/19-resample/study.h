// Lab 19-resample: the study run by --study (given; handouts/19-resample.md, "The study").
#pragma once
#include <filesystem>

namespace resample {

// A picture made of a few waves, some below the output's Nyquist frequency and some above, is
// shrunk to 64 x 64 by 2, 4 and 8, and a smoother one enlarged to 256 x 256 by 2, 4 and 8,
// through every kernel by your resize. Each result is held against the ideal answer, the waves
// below the output's Nyquist frequency alone at the output's pixel centres (what a perfect
// band-limit leaves: an exact reference, not an estimate), as the RMS difference, and timed (the
// median of 5 runs). Writes study.csv, study.png (shrinking) and study_enlarge.png (enlarging):
// error against time, and prints the table.
void runStudy(const std::filesystem::path& out, bool quiet);

} // namespace resample

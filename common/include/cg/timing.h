// Timing for the trade studies (common/README.md, "Speed and accuracy"): the median of several runs,
// so one run disturbed by the machine does not move the result.
#pragma once
#include <functional>

namespace cg {

// Runs `work` `runs` times (at least 1) and returns the median wall-clock time in seconds.
double medianSeconds(int runs, const std::function<void()>& work);

} // namespace cg

// Border-mode indexing (library cg_border): which sample of a finite signal stands for an index
// outside it, by the modes of cg/signal.h. For the labs after 18 (resampling, texturing), which
// read past the edges of an image as lab 18 does; lab 18's students write it themselves (Task
// 18.1), and its tests hold them to this, which indexes by OpenImageIO's wrap modes.
#pragma once
#include "cg/signal.h"
#include <vector>

namespace cg {

// The sample 0 ... n - 1 that index i stands for, or -1 where the border is Zero and i is
// outside; any i, however far outside (a filter wider than the signal reads far past its
// ends). Throws cg::InputError when n < 1 or n > INT_MAX / 2 (OpenImageIO indexes in int).
long borderIndex(long i, long n, Border border);

// The signal's value at i (0 where borderIndex is -1).
double sampleAt(const std::vector<double>& signal, long i, Border border);
// The grid's value at (x, y), each axis by its own borderIndex.
double sampleAt(const Grid& grid, long x, long y, Border border);

} // namespace cg

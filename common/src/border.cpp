// Border-mode indexing (cg/border.h), for the labs after 18, by OpenImageIO's own wrap modes
// (imageio.h: wrap_black, wrap_clamp, wrap_periodic, wrap_mirror), so lab 18's students are held
// to the library's indexing, and no answer to their Task 18.1 is written out here.
#include "cg/border.h"

#include "cg/error.h"

#include <OpenImageIO/imageio.h>

#include <climits>

namespace cg {

long borderIndex(long i, long n, Border border) {
    if (n < 1) throw InputError("borderIndex: a signal of " + std::to_string(n) + " samples");
    if (n > INT_MAX / 2) throw InputError("borderIndex: a signal of " + std::to_string(n) +
                                          " samples is more than OpenImageIO indexes");
    if (i >= 0 && i < n) return i;
    // OpenImageIO indexes in int. Every mode repeats with period 2n or stays put beyond one
    // period, so an index far outside is first brought within a period of the signal.
    long near = i;
    if (i < -2 * n || i >= 3 * n) {
        near = i % (2 * n);
        if (border == Border::Zero || border == Border::Clamp) near = i < 0 ? -1 : n;
    }
    int k = int(near);
    const int width = int(n);
    switch (border) {
    case Border::Zero:
        return OIIO::wrap_black(k, 0, width) ? k : -1;
    case Border::Clamp:
        OIIO::wrap_clamp(k, 0, width);
        return k;
    case Border::Wrap:
        OIIO::wrap_periodic(k, 0, width);
        return k;
    case Border::Mirror:
        OIIO::wrap_mirror(k, 0, width);
        return k;
    }
    return -1;
}

double sampleAt(const std::vector<double>& signal, long i, Border border) {
    const long k = borderIndex(i, long(signal.size()), border);
    return k < 0 ? 0.0 : signal[size_t(k)];
}

double sampleAt(const Grid& grid, long x, long y, Border border) {
    const long kx = borderIndex(x, grid.width, border), ky = borderIndex(y, grid.height, border);
    return kx < 0 || ky < 0 ? 0.0 : grid.at(int(kx), int(ky));
}

} // namespace cg

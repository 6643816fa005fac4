// Border-mode indexing (cg/border.h), for the labs after 18.
#include "cg/border.h"

#include "cg/error.h"

namespace cg {

long borderIndex(long i, long n, Border border) {
    if (n < 1) throw InputError("borderIndex: a signal of " + std::to_string(n) + " samples");
    if (i >= 0 && i < n) return i;
    switch (border) {
    case Border::Zero:
        return -1;
    case Border::Clamp:
        return i < 0 ? 0 : n - 1;
    case Border::Wrap: {
        const long r = i % n; // C++ truncates toward zero: r is in (-n, n)
        return r < 0 ? r + n : r;
    }
    case Border::Mirror: {
        long r = i % (2 * n);
        if (r < 0) r += 2 * n; // one period, 0 ... 2n - 1: the signal, then it reversed
        return r < n ? r : 2 * n - 1 - r;
    }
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

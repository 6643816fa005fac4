#include "cg/rng.h"

namespace cg {

namespace {
// SplitMix64's finalizer: a bijective mix, so distinct inputs give distinct seeds.
uint64_t mix(uint64_t z) {
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
}
} // namespace

Rng Rng::forPixel(uint32_t x, uint32_t y, uint32_t sample, uint64_t seed) {
    // All three pick the state, and the pixel also picks the stream. (Sample and seed alone
    // picked the state once: every pixel then started from the same state on its own stream,
    // and pcg32's streams from one state are correlated, so neighbouring pixels' noise was too,
    // and a z-test that takes pixels for independent estimates failed about 1 time in 30.)
    const uint64_t pixel = (uint64_t(y) << 32) | x;
    return Rng(mix(mix(mix(seed) ^ sample) ^ pixel), mix(pixel));
}

double Rng::uniformDouble() {
    const uint64_t hi = nextU32() >> 6, lo = nextU32() >> 5; // 26 + 27 = 53 bits
    return double((hi << 27) | lo) * 0x1p-53;
}

} // namespace cg

// Random numbers seeded per pixel and sample (common/README.md, "Determinism"): the stream for pixel
// (x, y), sample s and seed k is the same whatever thread draws it, so images do not depend on
// thread count or scheduling. PCG32 (pcg-cpp) underneath.
#pragma once
#include <cstdint>
#include <pcg_random.hpp>

namespace cg {

// A value: the engine's 16 bytes live in the object, so a generator per pixel sample costs
// no allocation (it once held the engine on the heap, one new and delete per sample).
class Rng {
public:
    explicit Rng(uint64_t seed, uint64_t stream = 0) : engine_(seed, stream) {}
    // The stream for one pixel sample: a hash of (x, y, sample, seed) picks state and stream.
    static Rng forPixel(uint32_t x, uint32_t y, uint32_t sample, uint64_t seed);

    uint32_t nextU32() { return engine_(); }
    float uniform() { return float(nextU32() >> 8) * 0x1p-24f; } // in [0, 1), 24 random bits
    double uniformDouble(); // in [0, 1), 53 random bits

private:
    pcg32 engine_;
};

} // namespace cg

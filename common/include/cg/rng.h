// Random numbers seeded per pixel and sample (common/README.md, "Determinism"): the stream for pixel
// (x, y), sample s and seed k is the same whatever thread draws it, so images do not depend on
// thread count or scheduling. PCG32 (pcg-cpp) underneath.
#pragma once
#include <cstdint>
#include <memory>

namespace cg {

class Rng {
public:
    explicit Rng(uint64_t seed, uint64_t stream = 0);
    // The stream for one pixel sample: a hash of (x, y, sample, seed) picks state and stream.
    static Rng forPixel(uint32_t x, uint32_t y, uint32_t sample, uint64_t seed);
    Rng(const Rng&);
    Rng& operator=(const Rng&);
    ~Rng();

    uint32_t nextU32();
    float uniform();   // in [0, 1), 24 random bits: never returns 1.0f
    double uniformDouble(); // in [0, 1), 53 random bits

private:
    struct State;
    std::unique_ptr<State> state_;
};

} // namespace cg

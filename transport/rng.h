// Deterministic random numbers. Every sample's stream is derived from (seed, stream id, sample
// index) by hashing, so results depend only on the seed, never on threads or scheduling.
// PCG32 (O'Neill 2014, "PCG: A family of simple fast space-efficient statistically good
// algorithms for random number generation"), seeded through SplitMix64.
#pragma once

#include <cstdint>

namespace candela {

constexpr uint64_t splitMix64(uint64_t x) {
    x += 0x9E3779B97F4A7C15ull;
    x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
    x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
    return x ^ (x >> 31);
}

class Rng {
  public:
    // A fixed stream (seed 0 of nothing in particular), for holders that seed it later.
    Rng() : state_(0x853C49E6748FEA9Bull), inc_(0xDA3E39CB94B95BDBull) {}
    Rng(uint64_t seed, uint64_t stream, uint64_t index) {
        state_ = splitMix64(seed ^ splitMix64(stream ^ splitMix64(index)));
        inc_ = (splitMix64(state_ + stream) << 1u) | 1u;
        next();
    }

    uint32_t next() {
        const uint64_t old = state_;
        state_ = old * 6364136223846793005ull + inc_;
        const uint32_t xorshifted = static_cast<uint32_t>(((old >> 18u) ^ old) >> 27u);
        const uint32_t rot = static_cast<uint32_t>(old >> 59u);
        return (xorshifted >> rot) | (xorshifted << ((32u - rot) & 31u));
    }

    // Uniform in [0, 1): 53 random bits from two outputs.
    double uniform() {
        const uint64_t hi = next(), lo = next();
        return static_cast<double>(((hi << 21) ^ lo) & ((1ull << 53) - 1)) * 0x1.0p-53;
    }

  private:
    uint64_t state_, inc_;
};

}  // namespace candela

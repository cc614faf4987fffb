#include "transport/sampler.h"

#include <array>
#include <cmath>
#include <numeric>

namespace candela {

namespace sobol {

namespace {

// Joe and Kuo, "Constructing Sobol sequences with better two-dimensional projections", SIAM J.
// Sci. Comput. 30(5), 2008: file new-joe-kuo-6.21201, dimensions 2 to 32 as (degree s,
// polynomial coefficients a, initial direction numbers m_1 .. m_s). Dimension 1 of that file is
// the van der Corput sequence.
struct JoeKuo {
    int s, a;
    uint32_t m[7];
};
constexpr JoeKuo kJoeKuo[31] = {
    {1, 0, {1}}, {2, 1, {1, 3}}, {3, 1, {1, 3, 1}}, {3, 2, {1, 1, 1}}, {4, 1, {1, 1, 3, 3}},
    {4, 4, {1, 3, 5, 13}}, {5, 2, {1, 1, 5, 5, 17}}, {5, 4, {1, 1, 5, 5, 5}},
    {5, 7, {1, 1, 7, 11, 19}}, {5, 11, {1, 1, 5, 1, 1}}, {5, 13, {1, 1, 1, 3, 11}},
    {5, 14, {1, 3, 5, 5, 31}}, {6, 1, {1, 3, 3, 9, 7, 49}}, {6, 13, {1, 1, 1, 15, 21, 21}},
    {6, 16, {1, 3, 1, 13, 27, 49}}, {6, 19, {1, 1, 1, 15, 7, 5}}, {6, 22, {1, 3, 1, 15, 13, 25}},
    {6, 25, {1, 1, 5, 5, 19, 61}}, {7, 1, {1, 3, 7, 11, 23, 15, 103}},
    {7, 4, {1, 3, 7, 13, 13, 15, 69}}, {7, 7, {1, 1, 3, 13, 7, 35, 63}},
    {7, 8, {1, 3, 5, 9, 1, 25, 53}}, {7, 14, {1, 3, 1, 13, 9, 35, 107}},
    {7, 19, {1, 3, 1, 5, 27, 61, 31}}, {7, 21, {1, 1, 5, 11, 19, 41, 61}},
    {7, 28, {1, 3, 5, 3, 3, 13, 69}}, {7, 31, {1, 1, 7, 13, 1, 19, 1}},
    {7, 32, {1, 3, 7, 5, 13, 49, 47}}, {7, 37, {1, 1, 5, 11, 21, 17, 19}},
    {7, 41, {1, 1, 1, 1, 5, 29, 89}}, {7, 42, {1, 3, 3, 15, 15, 41, 95}},
};

// Generator matrix columns (32-bit fractions) of Sobol' dimensions 0 .. 31 by the recurrence
// v_k = a_1 v_{k-1} ^ ... ^ a_{s-1} v_{k-s+1} ^ v_{k-s} ^ (v_{k-s} >> s).
struct SobolMatrices {
    uint32_t v[32][32];
};
constexpr SobolMatrices makeMatrices() {
    SobolMatrices m{};
    for (int k = 0; k < 32; ++k) m.v[0][k] = 1u << (31 - k);
    for (int d = 1; d < 32; ++d) {
        const JoeKuo& p = kJoeKuo[d - 1];
        uint32_t* v = m.v[d];
        for (int k = 0; k < p.s; ++k) v[k] = p.m[k] << (31 - k);
        for (int k = p.s; k < 32; ++k) {
            uint32_t x = v[k - p.s] ^ (v[k - p.s] >> p.s);
            for (int i = 1; i < p.s; ++i)
                if ((p.a >> (p.s - 1 - i)) & 1) x ^= v[k - i];
            v[k] = x;
        }
    }
    return m;
}

constexpr uint32_t reverseBitsConstexpr(uint32_t v) {
    uint32_t r = 0;
    for (int k = 0; k < 32; ++k) r |= ((v >> k) & 1u) << (31 - k);
    return r;
}

constexpr SobolByteTables makeReversedTables() {
    const SobolMatrices m = makeMatrices();
    SobolByteTables b{};
    for (int d = 0; d < 32; ++d)
        for (int byte = 0; byte < 4; ++byte)
            for (uint32_t x = 0; x < 256; ++x) {
                uint32_t v = 0;
                for (int k = 0; k < 8; ++k)
                    if (x & (1u << k)) v ^= m.v[d][8 * byte + k];
                b.t[d][byte][x] = reverseBitsConstexpr(v);
            }
    return b;
}

constexpr std::array<uint64_t, 256> makeSalts() {
    std::array<uint64_t, 256> a{};
    for (uint64_t k = 0; k < a.size(); ++k) a[k] = splitMix64(k);
    return a;
}
}  // namespace

// Computed by the compiler: no initialisation order to worry about, no guard on the hot path.
constinit const SobolByteTables kReversedTables = makeReversedTables();
constinit const std::array<uint64_t, 256> kDimensionSalts = makeSalts();

}  // namespace sobol

Sampler::Sampler(SamplerKind kind, uint64_t seed, uint64_t stream, uint64_t index)
    : kind_(kind),
      stream_hash_(splitMix64(seed ^ splitMix64(stream ^ 0x50B0150B0150B01ull))),
      index_(static_cast<uint32_t>(index)),
      shuffled_index_(sobol::owenScramble(index_, static_cast<uint32_t>(splitMix64(stream_hash_)))) {
    if (kind == SamplerKind::Independent) rng_ = Rng(seed, stream, index);
}

double Sampler::wavelengthU() {
    if (kind_ == SamplerKind::Independent) return rng_.uniform();
    // Cranley-Patterson rotation of the van der Corput sequence, in 53-bit precision.
    const double shift = static_cast<double>(splitMix64(stream_hash_) >> 11) * 0x1.0p-53;
    double u = sobol::dimension0(index_) * 0x1.0p-32 + shift;
    if (u >= 1.0) u -= 1.0;
    return u;
}

double Sampler::get1DBeyond() {
    if (kind_ == SamplerKind::Independent) return rng_.uniform();
    const uint64_t h = sobol::dimensionHash(stream_hash_, dimension_++, 1);
    const uint32_t index = sobol::owenScramble(index_, static_cast<uint32_t>(h));
    // dimension0 is the reversal of the index: reversed, the index itself.
    return sobol::owenScrambleReversed(index, static_cast<uint32_t>(h >> 32)) * 0x1.0p-32;
}

Sample2D Sampler::get2DBeyond() {
    if (kind_ == SamplerKind::Independent) {
        const double u = rng_.uniform();
        return {u, rng_.uniform()};
    }
    const uint32_t d = dimension_++;
    const uint64_t h = sobol::dimensionHash(stream_hash_, d, 2);
    const uint64_t h2 = sobol::dimensionHash(stream_hash_, d, 3);
    const uint32_t index = sobol::owenScramble(index_, static_cast<uint32_t>(h));
    return {sobol::owenScrambleReversed(index, static_cast<uint32_t>(h >> 32)) * 0x1.0p-32,
            sobol::owenScrambleReversed(sobol::dimensionReversed(1, index),
                                        static_cast<uint32_t>(h2)) *
                0x1.0p-32};
}

double laneStepFor(int samples_per_stream, int lanes) {
    if (lanes <= 1 || samples_per_stream < 2) return 1.0 / std::max(lanes, 1);
    int c = 1;
    while (std::gcd(samples_per_stream + c, lanes) != 1) ++c;
    return (1.0 + static_cast<double>(c) / samples_per_stream) / lanes;
}

}  // namespace candela

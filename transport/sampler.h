// The numbers in [0, 1) a path consumes, one dimension after another: the wavelength coordinate,
// the position in the pixel, and per bounce the light sample, the BSDF lobe and direction, the
// roulette decision.
//
// Two kinds, each a pure function of (seed, stream, sample index, dimension), so results depend on
// the seed alone, never on threads, tiles or scheduling:
//
// - Sobol (the default): Owen-scrambled Sobol' points with the hash-based nested uniform
//   scrambling of Burley, "Practical Hash-based Owen Scrambling", JCGT 9(4), 2020. The calls to
//   get1D() and get2D() take consecutive dimensions d = 0, 1, 2, ... of the sample. The first
//   kSobolDimensions (32) are the Sobol' sequence itself in those dimensions (Joe and Kuo 2008
//   direction numbers), at one shuffled index per sample (a nested uniform scramble of the
//   sample index seeded by the stream) and Owen-scrambled per dimension: the points of a stream
//   are one high-dimensional scrambled net, so a path's bounces are stratified jointly, not only
//   one at a time. Beyond them every call is padded: its own index shuffle and the first one or
//   two Sobol' dimensions, seeded by hash(stream, d). For n = 2^m samples every 1D dimension is
//   stratified into n intervals, the first 2D dimension (the pixel position) is a (0, m, 2)-net
//   and so is every padded 2D dimension; Owen scrambling keeps each point uniform on [0,1)^s
//   (unbiased) and gives the variance O(n^-3 (log n)^(s-1)) for smooth integrands, and never
//   more than a constant times the Monte Carlo variance for any square-integrable one (Owen,
//   "Scrambled net variance for integrals of smooth functions", Annals of Statistics 25(4),
//   1997).
// - Independent: PCG32 numbers per sample (rng.h), the Monte Carlo baseline.
//
// The wavelength coordinate (wavelengthU) is a randomly shifted lattice over the stream's samples
// instead: u_k = frac(delta + vdc(k)) with vdc the van der Corput radical inverse and delta a
// random shift per stream (a Cranley-Patterson rotation, unbiased). For n = 2^m samples it is the
// lattice {delta + j/n}: with the lane step of laneStepFor(n), the n x lanes wavelengths of a
// pixel are equally spaced in the sampler's CDF (wavelength_sampler.h), so every spectral bin
// wider than that spacing is sampled.
//
// Standard errors: points of one stream are correlated, so their sample variance overstates the
// error of their mean. Estimators that report a standard error use independently scrambled
// replicates (different `stream`s) and the spread of the replicate means (sensor.cpp).
#pragma once

#include <array>
#include <cstdint>

#include "transport/rng.h"

namespace candela {

enum class SamplerKind { Sobol, Independent };

struct Sample2D {
    double u, v;
};

class Sampler {
  public:
    Sampler(SamplerKind kind, uint64_t seed, uint64_t stream, uint64_t index);
    // Independent numbers (the tests' and benchmarks' Monte Carlo baseline).
    static Sampler independent(uint64_t seed, uint64_t stream, uint64_t index) {
        return Sampler(SamplerKind::Independent, seed, stream, index);
    }

    // The wavelength coordinate of this sample (its own dimension; call it once, first).
    double wavelengthU();
    // The next dimension.
    double get1D();
    Sample2D get2D();

    SamplerKind kind() const { return kind_; }

    // Dimensions drawn from the Sobol' sequence itself before padding takes over.
    static constexpr uint32_t kSobolDimensions = 32;

  private:
    // get1D and get2D past the Sobol' dimensions (padding) and for independent numbers: out of
    // line, so the common case inlines small.
    double get1DBeyond();
    Sample2D get2DBeyond();

    SamplerKind kind_;
    uint64_t stream_hash_;
    uint32_t index_;
    uint32_t shuffled_index_;
    uint32_t dimension_ = 0;
    Rng rng_;
};

// The step between the lanes of one path in the wavelength sampler's CDF (WavelengthSampler's
// lane_step) for n samples of a stream and `lanes` active lanes: 1/lanes (lanes equally spaced),
// moved by c/(n lanes) for n >= 2 so that with the lattice wavelengthU the n x lanes wavelengths
// are the lattice {delta + j/(n lanes)}, no two equal. c >= 1 is the smallest integer with
// gcd(n + c, lanes) = 1 (the condition for the n x lanes points to be distinct).
double laneStepFor(int samples_per_stream, int lanes);

// Building blocks, exposed for tests, inline for the hot loop (get1D and get2D run at every
// bounce; as out-of-line calls the sampler was a tenth of a path's time).
namespace sobol {
inline uint32_t reverseBits(uint32_t v) {
    v = ((v >> 1) & 0x55555555u) | ((v & 0x55555555u) << 1);
    v = ((v >> 2) & 0x33333333u) | ((v & 0x33333333u) << 2);
    v = ((v >> 4) & 0x0F0F0F0Fu) | ((v & 0x0F0F0F0Fu) << 4);
    return __builtin_bswap32(v);  // the byte and half-word swaps
}

// Byte tables of the generator matrices with every column bit-reversed: entry [d][b][x] is the
// xor of the reversed columns 8b .. 8b + 7 of dimension d selected by the bits of x, so a point
// is four lookups (the shuffled indices use all 32 bits, and a bit loop cost more than the rest
// of the sampler) and comes out in the bit order the Owen scramble works in (one reversal saved).
struct SobolByteTables {
    uint32_t t[32][4][256];
};
extern const SobolByteTables kReversedTables;

// Sobol' dimension d in [0, 32) (Joe and Kuo 2008) of index i with its bits reversed.
inline uint32_t dimensionReversed(int d, uint32_t i) {
    const auto& t = kReversedTables.t[d];
    return t[0][i & 255u] ^ t[1][(i >> 8) & 255u] ^ t[2][(i >> 16) & 255u] ^ t[3][i >> 24];
}
// Sobol' dimension 0 (van der Corput) and 1 (primitive polynomial x + 1) of index i, 32 bits.
inline uint32_t dimension0(uint32_t i) { return reverseBits(i); }
// Sobol' dimension d in [0, 32) (Joe and Kuo 2008) of index i.
inline uint32_t dimension(int d, uint32_t i) { return reverseBits(dimensionReversed(d, i)); }
inline uint32_t dimension1(uint32_t i) { return dimension(1, i); }

// The Owen scramble on bit-reversed input, result in natural order: a permutation of the
// reversed bits in which each output bit depends only on the input bits at or below it (xor with
// even multiples, addition, odd multiplication carry upwards only), reversed back, so bit b is
// flipped by a function of the more significant bits and the seed, which is a nested uniform
// scramble. Constants from Burley 2020.
inline uint32_t owenScrambleReversed(uint32_t x, uint32_t seed) {
    x ^= x * 0x3d20adeau;
    x += seed;
    x *= (seed >> 16) | 1u;
    x ^= x * 0x05526c56u;
    x ^= x * 0x53a22864u;
    return reverseBits(x);
}
// Nested uniform (Owen) scramble of a 32-bit fraction: bit b of the result is bit b of v flipped
// by a hash of the bits above it and the seed (Burley 2020, section 3).
inline uint32_t owenScramble(uint32_t v, uint32_t seed) {
    return owenScrambleReversed(reverseBits(v), seed);
}

// splitMix64 of (dimension << 2 | purpose) for the first 64 dimensions: the seeds of a
// dimension are splitMix64(stream hash ^ salt).
extern const std::array<uint64_t, 256> kDimensionSalts;
inline uint64_t dimensionHash(uint64_t stream_hash, uint32_t dimension, uint32_t purpose) {
    const uint64_t key = (static_cast<uint64_t>(dimension) << 2) | purpose;
    return splitMix64(stream_hash ^ (key < 256 ? kDimensionSalts[key] : splitMix64(key)));
}
}  // namespace sobol

inline double Sampler::get1D() {
    if (kind_ == SamplerKind::Sobol && dimension_ < kSobolDimensions) {
        const uint32_t d = dimension_++;
        const uint64_t h = sobol::dimensionHash(stream_hash_, d, 1);
        return sobol::owenScrambleReversed(sobol::dimensionReversed(d, shuffled_index_),
                                           static_cast<uint32_t>(h >> 32)) *
               0x1.0p-32;
    }
    return get1DBeyond();
}

inline Sample2D Sampler::get2D() {
    if (kind_ == SamplerKind::Sobol && dimension_ + 1 < kSobolDimensions) {
        const uint32_t d = dimension_;
        dimension_ += 2;
        const uint64_t h = sobol::dimensionHash(stream_hash_, d, 1);
        return {sobol::owenScrambleReversed(sobol::dimensionReversed(d, shuffled_index_),
                                            static_cast<uint32_t>(h >> 32)) *
                    0x1.0p-32,
                sobol::owenScrambleReversed(sobol::dimensionReversed(d + 1, shuffled_index_),
                                            static_cast<uint32_t>(h)) *
                    0x1.0p-32};
    }
    return get2DBeyond();
}

}  // namespace candela

// The camera's film: for every pixel, in float,
//  - totals: radiance (W/m2/sr over the range), luminance (cd/m2) and relative X, Y, Z, each the
//    unbiased estimate sum_i w_i f(l_i) L_i averaged over the pixel's samples
//    (spectral_estimator.h);
//  - spectral: per bin, the mean spectral radiance (W/m2/sr/nm) of the wavelength samples that fell
//    in the bin, every sample counting once (as pbrt-v4's SpectralFilm averages per bucket). A
//    flat spectrum therefore reads flat in every bin that has a sample. Within a bin the samples
//    follow the wavelength sampler's density p, so the mean estimates the p-weighted average of L
//    over the bin; over 360-830 nm p changes by at most 0.25% across a 1 nm bin and 2.5% across
//    a 10 nm bin (spectral/wavelength_sampler.h; tests/spectral/test_wavelength_sampler.cpp), so
//    that differs from the plain bin average by at most that fraction of L's own change across
//    the bin. A bin no sample of the pixel fell in (few samples, narrow bins) is interpolated
//    linearly between the nearest bins that have one, so a flat spectrum reads flat in every
//    bin. The estimate is consistent, not unbiased: its bias falls as 1/n with the samples in
//    the bin. (With the Sobol sampler and 16 spp, every 10 nm bin of 360-830 nm has a sample.)
// Pixels are written once, when their samples are done (camera_accumulator.h keeps the sums
// between progressive passes).
// Memory: width * height * (5 + bins) floats.
#pragma once

#include <cstddef>
#include <utility>
#include <vector>

#include "transport/spectral_estimator.h"

namespace candela {

class Film {
  public:
    static constexpr int kTotals = SpectralEstimator::kFirstBin;  // radiance, luminance, X, Y, Z

    Film(int width, int height, const SpectralEstimator& estimator)
        : width_(width),
          height_(height),
          binning_(estimator.binning()),
          totals_(static_cast<size_t>(width) * height * kTotals, 0.0f),
          spectral_(static_cast<size_t>(width) * height * binning_.count(), 0.0f) {}
    // Adopts finished buffers (camera_accumulator.h): kTotals and binning.count() per pixel.
    Film(int width, int height, const SpectralBinning& binning, std::vector<float>&& totals,
         std::vector<float>&& spectral)
        : width_(width),
          height_(height),
          binning_(binning),
          totals_(std::move(totals)),
          spectral_(std::move(spectral)) {}

    int width() const { return width_; }
    int height() const { return height_; }
    const SpectralBinning& binning() const { return binning_; }

    // totals(x, y)[SpectralEstimator::kRadiometric .. kZ]
    float* totals(int x, int y) { return &totals_[index(x, y) * kTotals]; }
    const float* totals(int x, int y) const { return &totals_[index(x, y) * kTotals]; }
    // spectral(x, y)[bin]
    float* spectral(int x, int y) { return &spectral_[index(x, y) * binning_.count()]; }
    const float* spectral(int x, int y) const {
        return &spectral_[index(x, y) * binning_.count()];
    }
    // Slot as in SpectralEstimator's record: kRadiometric .. kZ, then kFirstBin + bin.
    double value(int x, int y, int slot) const {
        return slot < kTotals ? totals(x, y)[slot] : spectral(x, y)[slot - kTotals];
    }

    // The buffers, pixel-major (row by row from the top, x fastest), for moving into an image.
    std::vector<float>& totalsData() { return totals_; }
    std::vector<float>& spectralData() { return spectral_; }

  private:
    size_t index(int x, int y) const { return static_cast<size_t>(y) * width_ + x; }

    int width_, height_;
    SpectralBinning binning_;
    std::vector<float> totals_;
    std::vector<float> spectral_;
};

}  // namespace candela

// How camera samples draw their wavelengths, and the per-bin counts that follow from that.
// Sample s of pixel p (p = y * width + x) starts a Sampler(kind, seed, p, s) and draws its
// wavelengths from that sampler's wavelengthU() alone, before anything else (renderCameraPass).
// Which bins its lanes fall in is therefore known without rendering it, so the camera's
// progressive sums need not store a count per bin (camera_accumulator.h): the counts of a
// pixel's samples [0, n) are drawn again when the film is finished. That holds as long as every
// lane that starts a path is still a sample at its end, i.e. no material terminates lanes
// (dispersion, Scene::terminatesLanes()); scenes that do keep stored counts.
#pragma once

#include <cstdint>

#include "spectral/sampled_wavelengths.h"
#include "spectral/wavelength_sampler.h"
#include "transport/sampler.h"
#include "transport/spectral_estimator.h"

namespace candela {

class CameraWavelengths {
  public:
    // spp: the run's samples per pixel (the lane step depends on it, not on a pass's share).
    CameraWavelengths(const WavelengthSampler& wavelengths, SamplerKind kind, uint64_t seed,
                      int spp);

    // The sampler of sample s of pixel pixel_index, and the wavelengths it draws first.
    Sampler sampler(uint64_t pixel_index, int s) const {
        return Sampler(kind_, seed_, pixel_index, static_cast<uint64_t>(s));
    }
    SampledWavelengths draw(Sampler& sampler) const {
        return wavelengths_->sample(sampler.wavelengthU(), lane_step_);
    }

    // counts[b] += the lanes with pdf > 0 of samples [0, samples) of pixel pixel_index that fall
    // in bin b (as SpectralEstimator::accumulateBinMeans counts them).
    void addBinCounts(uint64_t pixel_index, int samples, const SpectralBinning& binning,
                      uint32_t* counts) const;

    // Same parameters: the same wavelengths for every sample.
    bool sameDraws(const CameraWavelengths& o) const {
        return wavelengths_ == o.wavelengths_ && kind_ == o.kind_ && seed_ == o.seed_ &&
               lane_step_ == o.lane_step_;
    }

  private:
    const WavelengthSampler* wavelengths_;
    SamplerKind kind_;
    uint64_t seed_;
    double lane_step_;
};

}  // namespace candela

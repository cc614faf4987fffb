#include "transport/camera_wavelengths.h"

namespace candela {

CameraWavelengths::CameraWavelengths(const WavelengthSampler& wavelengths, SamplerKind kind,
                                     uint64_t seed, int spp)
    : wavelengths_(&wavelengths),
      kind_(kind),
      seed_(seed),
      lane_step_(laneStepFor(spp, wavelengths.activeLanes())) {}

void CameraWavelengths::addBinCounts(uint64_t pixel_index, int samples,
                                     const SpectralBinning& binning, uint32_t* counts) const {
    for (int s = 0; s < samples; ++s) {
        Sampler u = sampler(pixel_index, s);
        const SampledWavelengths wl = draw(u);
        for (int i = 0; i < SampledWavelengths::N; ++i)
            if (wl.pdf(i) > 0) ++counts[binning.binOf(wl.lambda_nm(i))];
    }
}

}  // namespace candela

// Draws the wavelengths of a path over [min_nm, max_nm].
//
// The pdf is a mixture: 3/4 uniform over the range (so radiometric totals and spectral bins far
// from the visible peak are well sampled) and 1/4 the visible-importance density of pbrt-v4,
// p(l) ~ 1 / cosh^2(0.0072 (l - 538 nm)), restricted to the range (so luminance and XYZ converge
// fast). The uniform share bounds the spacing of equally spaced CDF values: 64 of them (16
// samples of 4 lanes) are at most 9.5 nm apart over 360-830 nm, so every 10 nm bin gets one.
// The lanes are stratified: lane i uses u_i = (u + i s) mod 1 through the inverse CDF (hero
// wavelength sampling with rotation in CDF space), s = 1/N by default, so each lane has the
// marginal pdf p whatever s is; the sampler picks s so that the lanes of all the samples of a
// pixel tile the CDF evenly (transport/sampler.h, laneStepFor).
#pragma once

#include <vector>

#include "spectral/sampled_wavelengths.h"

namespace candela {

class WavelengthSampler {
  public:
    // Throws InputError unless 0 < min_nm < max_nm. `active_lanes` in [1, N]: lanes beyond it get
    // pdf 0 (carry nothing), for scenes that ask for fewer wavelengths per path.
    WavelengthSampler(double min_nm, double max_nm, int active_lanes = SampledWavelengths::N);

    // u in [0, 1) (any finite u is wrapped into it); lane_step s in (0, 1); 0 means 1 / active
    // lanes.
    SampledWavelengths sample(double u, double lane_step = 0) const;
    double pdf_per_nm(double lambda_nm) const;
    double min_nm() const { return min_nm_; }
    double max_nm() const { return max_nm_; }
    int activeLanes() const { return active_lanes_; }

  private:
    double min_nm_, max_nm_;
    int active_lanes_;
    double step_nm_;
    std::vector<double> pdf_;  // piecewise-constant density per cell, 1/nm
    std::vector<double> cdf_;  // cdf_[i] at the start of cell i; cdf_.back() == 1
    // Guide table (Chen and Hu's cutpoint method): guide_[k] is the first cell whose cdf end
    // exceeds k / guide_.size(), so a sample starts its search there: O(1) expected.
    std::vector<int> guide_;
};

}  // namespace candela

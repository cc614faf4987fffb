// Radiometry, photometry and colorimetry of binned spectral pixels (a SpectralImage's channels).
//
// Model: each channel is the mean of the spectral quantity over its bin (SPEC.md section 4: "value
// = mean spectral radiance over the bin"), so the spectrum is a step function and
//   int w(l) L(l) dl  =  sum_i  L_i * int_{bin i} w(l) dl
// with the weight w (x-bar, y-bar, z-bar, V, illuminant * CMF) integrated exactly over each bin
// (0.1 nm midpoint rule on the tabulated CIE functions), clipped to 360-830 nm for colorimetry and
// photometry. Why bins and not a piecewise-linear curve through the channel values: it is what
// our renderer's channels mean, it makes the radiance total exact (sum L_i * width_i, no
// interpolation error), and for narrow-band content (a laser line, a fluorescent peak falling
// into one bin) a curve between centres would smear energy into neighbouring bins; for smooth
// spectra the two agree to O(bin^2). Files from other programs that store point samples (pbrt-v4)
// get bins reaching halfway to the neighbours (SpectralBins::fromCentres), i.e. the midpoint rule;
// with uneven spacing each channel's weights are integrated over its Voronoi cell (edges at the
// midpoints between centres; the end cells symmetric about their centre), so the cells tile.
// Radiance integrates every bin, whatever its wavelength (300-1000 nm files: all of it);
// photometry and colorimetry only the part of each bin inside 360-830 nm.
//
// Results and units (SPEC.md section 1):
//   radiance  W/m2/sr   sum L_i width_i over the file's wavelength range (emissive)
//   luminance cd/m2     K_m sum L_i int_bin V (CIE 1931 y-bar, K_m = 683.002 lm/W)
//   emissive XYZ        relative: int {x,y,z}-bar L dl / int y-bar dl (flat 1 W/m2/sr/nm -> Y = 1)
//   reflective XYZ      100 sum R_i int_bin S {x,y,z}-bar / sum_i int_bin S y-bar (perfect white
//                       Y = 100 over the file's bins; under illuminant S)
#pragma once

#include <optional>
#include <vector>

#include "picture_io/spectral_image.h"
#include "spectral/colorimetry.h"
#include "spectral/observer.h"
#include "spectral/spectrum.h"

namespace candela {

class BinnedColorimetry {
  public:
    // illuminant is needed for reflective XYZ only.
    BinnedColorimetry(const SpectralBins& bins, const Observer& obs,
                      std::optional<Spectrum> illuminant = {});

    double radiance_W_m2_sr(const float* spectral_radiance_W_m2_sr_nm) const;
    double luminance_cd_m2(const float* spectral_radiance_W_m2_sr_nm) const;
    // Same integral for any spectral quantity: W/m2/nm -> lx, etc.
    double photometric(const float* spectral_per_nm) const {
        return luminance_cd_m2(spectral_per_nm);
    }
    XYZ emissiveXYZ(const float* spectral_radiance_W_m2_sr_nm) const;
    XYZ reflectiveXYZ(const float* reflectance) const;
    // The perfect reflecting diffuser under the illuminant (Y = 100).
    XYZ reflectiveWhite() const;

  private:
    std::size_t n_;
    std::vector<double> width_nm_, v_, x_, y_, z_;  // per-bin integrals of V, x-bar, y-bar, z-bar
    std::vector<double> sx_, sy_, sz_;              // per-bin integrals of S x-bar etc.
    double y_norm_nm_ = 1, reflective_norm_ = 0;
};

// int_{[lo, hi] within [clip_min, clip_max]} w(l) dl, by the 0.1 nm midpoint rule.
double binIntegral(const Spectrum& w, double lo_nm, double hi_nm, double clip_min_nm = 360.0,
                   double clip_max_nm = 830.0);

}  // namespace candela

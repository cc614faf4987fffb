#include "picture_io/image_colorimetry.h"

#include <algorithm>
#include <cmath>

#include "spectral/constants.h"
#include "spectral/error.h"

namespace candela {

double binIntegral(const Spectrum& w, double lo_nm, double hi_nm, double clip_min_nm,
                   double clip_max_nm) {
    const double lo = std::max(lo_nm, clip_min_nm), hi = std::min(hi_nm, clip_max_nm);
    if (!(hi > lo)) return 0.0;
    const int n = std::max(1, static_cast<int>(std::ceil((hi - lo) / 0.1)));
    const double h = (hi - lo) / n;
    double sum = 0;
    for (int k = 0; k < n; ++k) sum += w(lo + (k + 0.5) * h);
    return sum * h;
}

BinnedColorimetry::BinnedColorimetry(const SpectralBins& bins, const Observer& obs,
                                     std::optional<Spectrum> illuminant)
    : n_(bins.size()) {
    const Observer& o1931 = cie1931();
    // Cell edges. Where neighbouring bins tile (our files, pbrt-v4's buckets: equal spacing,
    // or SpectralBins::uniform's narrower last bin) they are the bins' own edges. Where they
    // overlap or leave a gap - centres read from a file with uneven spacing, whose bins
    // fromCentres keeps symmetric - the shared edge is the midpoint between the centres, so
    // each channel weighs the CMFs over its own Voronoi cell (the trapezoid-like rule for point
    // samples) and the cells tile the range; the widths, hence radiance, are unchanged.
    std::vector<double> lower(n_), upper(n_);
    for (std::size_t i = 0; i < n_; ++i)
        lower[i] = bins.lowerEdge_nm(i), upper[i] = bins.upperEdge_nm(i);
    for (std::size_t i = 0; i + 1 < n_; ++i) {
        const double tolerance_nm = 1e-9 * std::max(1.0, bins.centre_nm[i]);
        if (std::abs(upper[i] - lower[i + 1]) > tolerance_nm)
            upper[i] = lower[i + 1] = 0.5 * (bins.centre_nm[i] + bins.centre_nm[i + 1]);
    }
    for (std::size_t i = 0; i < n_; ++i) {
        const double lo = lower[i], hi = upper[i];
        width_nm_.push_back(hi - lo);
        v_.push_back(binIntegral(o1931.y, lo, hi));  // V(l) is the 1931 y-bar whatever the observer
        x_.push_back(binIntegral(obs.x, lo, hi));
        y_.push_back(binIntegral(obs.y, lo, hi));
        z_.push_back(binIntegral(obs.z, lo, hi));
        if (illuminant) {
            sx_.push_back(binIntegral(obs.x.times(*illuminant), lo, hi));
            sy_.push_back(binIntegral(obs.y.times(*illuminant), lo, hi));
            sz_.push_back(binIntegral(obs.z.times(*illuminant), lo, hi));
            reflective_norm_ += sy_.back();
        }
    }
    y_norm_nm_ = obs.y_integral_nm;
}

double BinnedColorimetry::radiance_W_m2_sr(const float* L) const {
    double sum = 0;
    for (std::size_t i = 0; i < n_; ++i) sum += L[i] * width_nm_[i];  // W/m2/sr/nm x nm
    return sum;
}

double BinnedColorimetry::luminance_cd_m2(const float* L) const {
    double sum = 0;
    for (std::size_t i = 0; i < n_; ++i) sum += L[i] * v_[i];
    return kLuminousEfficacyMax_lm_W * sum;  // lm/W x W/m2/sr = cd/m2
}

XYZ BinnedColorimetry::emissiveXYZ(const float* L) const {
    XYZ c;
    for (std::size_t i = 0; i < n_; ++i) {
        c.X += L[i] * x_[i];
        c.Y += L[i] * y_[i];
        c.Z += L[i] * z_[i];
    }
    return {c.X / y_norm_nm_, c.Y / y_norm_nm_, c.Z / y_norm_nm_};
}

XYZ BinnedColorimetry::reflectiveXYZ(const float* R) const {
    if (sx_.empty()) throw InputError("reflective colorimetry needs an illuminant");
    XYZ c;
    for (std::size_t i = 0; i < n_; ++i) {
        c.X += R[i] * sx_[i];
        c.Y += R[i] * sy_[i];
        c.Z += R[i] * sz_[i];
    }
    const double k = reflective_norm_ > 0 ? 100.0 / reflective_norm_ : 0.0;
    return {c.X * k, c.Y * k, c.Z * k};
}

XYZ BinnedColorimetry::reflectiveWhite() const {
    std::vector<float> one(n_, 1.0f);
    return reflectiveXYZ(one.data());
}

}  // namespace candela

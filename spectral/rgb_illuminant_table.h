// Emission spectra from RGB: the RGB illuminant uplift of pbrt-v4 (RGBIlluminantSpectrum),
//     s(lambda) = 2m R_(rgb / 2m)(lambda) D65(lambda),   m = max(r, g, b),
// for a linear Rec.709 rgb >= 0 of any size: R_c is the Jakob-Hanika sigmoid reflectance whose
// colour under D65 is c (spectral/rgb_to_spectrum.h), D65 is Candela's named D65 (1 at 560 nm),
// so rgb (1, 1, 1) gives exactly D65 (R of the grey 0.5 is the constant 0.5) and the colour of s
// under the 2 deg observer is the rgb itself (its luminance Y_709 times D65's).
//
// Fitting every colour of a 4k image (millions of Levenberg-Marquardt fits) is far too slow, so,
// as pbrt-v4 tabulates its fits, the fit is made once per process on a grid: rgb / m has one
// channel at 1 (the largest, c) and two ratios a, b in [0, 1] (channels c+1 and c+2, mod 3);
// kGrid x kGrid nodes per c, each fitted to 0.5 (.., a, b, ..). A colour between nodes gets the
// bilinear blend of its four nodes' *spectra* (pbrt-v4 blends the coefficients instead): the
// colour of a blend is the blend of the node colours, which is the target colour, because the
// target is affine in (a, b) -- so the blend keeps each colour as exact as the node fits
// (< 3e-4 for colours the model reaches) and every integral of s (luminance, radiance) is the
// same blend of the nodes' integrals, exact and cheap. On the two faces where channels tie for
// the largest, both tables hold the same nodes, so s is continuous in rgb.
#pragma once

#include <array>
#include <vector>

#include "spectral/rgb_to_spectrum.h"

namespace candela {

// The four table nodes and weights of one rgb, and the factor 2m.
struct RgbIlluminantBlend {
    std::array<int, 4> node{};
    std::array<float, 4> weight{};
    float scale = 0;  // 2m; 0 for black (then the weights are 0)
};

class RgbIlluminantTable {
  public:
    static constexpr int kGrid = 33;  // nodes per ratio axis (ratios 0, 1/32, ..., 1)
    // The process-wide table, fitted on first use (kGrid^2 x 3 fits, thread-safe).
    static const RgbIlluminantTable& instance();

    int nodeCount() const { return static_cast<int>(nodes_.size()); }
    const SigmoidCoefficients& node(int i) const { return nodes_[i]; }
    // rgb must be finite and >= 0 (callers validate their input).
    RgbIlluminantBlend blend(float r, float g, float b) const;
    // s(lambda) / D65(lambda) for a blend: 2m sum_i w_i R_i(lambda), dimensionless.
    double reflectanceFactor(const RgbIlluminantBlend& b, double lambda_nm) const;

  private:
    RgbIlluminantTable();
    std::vector<SigmoidCoefficients> nodes_;  // index (c kGrid + ib) kGrid + ia
};

}  // namespace candela

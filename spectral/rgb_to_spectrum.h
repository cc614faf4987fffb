// Smooth reflectance spectra from RGB: the scene file's {"rgb": [r, g, b]} albedo (SPEC.md
// section 3), r, g, b linear Rec.709 in [0, 1], viewed under CIE D65.
//
// The spectrum is the sigmoid-polynomial of Jakob and Hanika, "A Low-Dimensional Function Space
// for Efficient Spectral Upsampling", Computer Graphics Forum 38(2) (Eurographics 2019):
//   R(lambda) = S(c0 t^2 + c1 t + c2),   S(x) = 1/2 + x / (2 sqrt(1 + x^2)),
// written here in the normalised wavelength t = (lambda - 595 nm) / 235 nm, which maps the CIE
// range 360-830 nm onto [-1, 1] and keeps the three coefficients of similar size (the paper uses
// lambda in nm; paperCoefficients() converts). S maps the real line onto (0, 1), so R lies in
// [0, 1] at every wavelength for any coefficients: the bound holds by construction.
//
// The coefficients are fitted per RGB at run time by Levenberg-Marquardt, so that the spectrum's
// colour,
//   RGB = xyz_to_rgb(Rec.709) * reflectiveXYZ(R, D65) / 100,
// equals the requested RGB. The fit integrates by the same rule reflectiveXYZ uses (CIE 1931 2 deg
// observer, 5 nm summation over 360-830 nm), precomputed once as RGB weights. It starts from the
// trilinear blend of fits tabulated once per process on a 17^3 lattice over the cube (as pbrt-v4
// interpolates its RGBToSpectrumTable, but here only as the start) and converges in 2-4 steps,
// ~2 us a colour; where that start fails (some colours with two channels at 0 or 1) it falls
// back to continuation from the grey of equal luminance along the straight line to the target.
//
// White balance: the tabulated D65 (xy 0.31272, 0.32903 at 5 nm) is not exactly the rounded D65
// of BT.709 (0.3127, 0.3290) that defines the Rec.709 matrix, so the flat reflectance 1 comes out
// as RGB w = (1 + ~1e-4, ...), not (1, 1, 1). The fit therefore targets rgb * w (per channel):
// greys r = g = b are then exactly the flat spectra r (the constant 0 and 1 included), the map is
// continuous through the greys, and every colour is reproduced to |w - 1| (< 3e-4, tested).
#pragma once

#include <array>
#include <string>

#include "spectral/matrix3.h"
#include "spectral/spectrum.h"

namespace candela {

// t = (lambda_nm - kSigmoidCentre_nm) / kSigmoidHalfWidth_nm.
inline constexpr double kSigmoidCentre_nm = 595.0;
inline constexpr double kSigmoidHalfWidth_nm = 235.0;

// Coefficients of the quadratic in t (dimensionless). c2 may be +-infinity with c0 = c1 = 0 for the
// constant spectra 1 and 0.
struct SigmoidCoefficients {
    double c0 = 0, c1 = 0, c2 = 0;
};

// The normalised wavelength t of lambda (dimensionless; [-1, 1] over 360-830 nm).
inline double sigmoidNormalisedWavelength(double lambda_nm) {
    return (lambda_nm - kSigmoidCentre_nm) / kSigmoidHalfWidth_nm;
}
// The quadratic c0 t^2 + c1 t + c2 (c0 = c1 = 0 with an infinite c2 gives c2, not inf * 0).
inline double sigmoidQuadratic(const SigmoidCoefficients& c, double t) {
    if (c.c0 == 0 && c.c1 == 0) return c.c2;
    return (c.c0 * t + c.c1) * t + c.c2;
}

// S(x) above, evaluated without cancellation for x < 0; S(+-inf) = 1, 0.
double sigmoid(double x);
// R(lambda) for the coefficients, dimensionless in [0, 1].
double sigmoidReflectance(const SigmoidCoefficients& c, double lambda_nm);
// The same polynomial with lambda in nm, as the paper writes it: {a, b, c} for a l^2 + b l + c.
std::array<double, 3> paperCoefficients(const SigmoidCoefficients& c);

// The continuous spectrum R(lambda); maxValue/minValue are exact (S is increasing, so the extremes
// are S of the quadratic's extremes on the interval: its ends or its vertex).
class SigmoidSpectrumFunction final : public SpectrumFunction {
  public:
    explicit SigmoidSpectrumFunction(const SigmoidCoefficients& c) : c_(c) {}
    double value(double lambda_nm) const override { return sigmoidReflectance(c_, lambda_nm); }
    double maxValue(double min_nm, double max_nm) const override;
    double minValue(double min_nm, double max_nm) const override;
    const SigmoidCoefficients& coefficients() const { return c_; }

  private:
    SigmoidCoefficients c_;
};

Spectrum sigmoidSpectrum(const SigmoidCoefficients& c);

// Linear Rec.709 RGB of the sigmoid reflectance under D65 (= xyz_to_rgb * reflectiveXYZ / 100),
// by the precomputed 5 nm weights. For tests and diagnostics; the fit uses the same sums.
Vec3d sigmoidRgbUnderD65(const SigmoidCoefficients& c);
// The RGB of the flat reflectance 1 under D65 (w above): 1 + O(1e-4) per channel.
Vec3d flatWhiteRgbUnderD65();

struct RgbFit {
    SigmoidCoefficients coefficients;
    double max_residual = 0;  // max over r, g, b of |RGB(fit) - rgb * w| (0 for greys)
    int iterations = 0;       // Levenberg-Marquardt steps taken, over all continuation stages
    bool converged = true;    // false only if the target lies outside what the model reaches;
                              // the coefficients are then the best found
};

// Validates r, g, b (finite, in [0, 1]; InputError naming `what`, the channel and its value
// otherwise) and fits the coefficients. Greys return c0 = c1 = 0 and c2 = S^-1(r) exactly.
// Deterministic: the same input gives bit-identical coefficients.
RgbFit fitSigmoidToRgb(double r, double g, double b, const std::string& what = "rgb reflectance");

// The smooth reflectance for a linear Rec.709 RGB under D65. Greys (r = g = b) are the constant
// spectrum r, so 0 and 1 give exactly 0 and 1. InputError as fitSigmoidToRgb.
Spectrum rgbToReflectance(double r, double g, double b,
                          const std::string& what = "rgb reflectance");

}  // namespace candela

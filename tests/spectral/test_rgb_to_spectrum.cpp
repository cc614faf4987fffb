// RGB -> smooth reflectance (Jakob and Hanika 2019 sigmoid-polynomial, fitted at run time).
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstring>
#include <limits>

#include "spectral/colorimetry.h"
#include "spectral/error.h"
#include "spectral/named_spectra.h"
#include "spectral/rgb_colorspace.h"
#include "spectral/rgb_to_spectrum.h"

using namespace candela;

namespace {

// The user-facing definition of an RGB albedo's colour (SPEC.md section 3): the reflectance under
// D65 by the library's general colorimetry, XYZ / 100, then to linear Rec.709.
Vec3d rgbUnderD65(const Spectrum& reflectance) {
    static const Spectrum d65 = namedSpectrum("D65");
    const XYZ xyz = reflectiveXYZ(reflectance, d65);
    return rec709().fromXyz(XYZ{xyz.X / 100.0, xyz.Y / 100.0, xyz.Z / 100.0});
}

double maxDiff(const Vec3d& a, double r, double g, double b) {
    return std::max({std::fabs(a[0] - r), std::fabs(a[1] - g), std::fabs(a[2] - b)});
}

}  // namespace

TEST_CASE("the sigmoid S(x) = 1/2 + x / (2 sqrt(1 + x^2))", "[analytic]") {
    CHECK(sigmoid(0.0) == 0.5);
    CHECK(sigmoid(1.0) == Approx(0.5 + 0.5 / std::sqrt(2.0)).epsilon(1e-15));
    CHECK(sigmoid(std::numeric_limits<double>::infinity()) == 1.0);
    CHECK(sigmoid(-std::numeric_limits<double>::infinity()) == 0.0);
    CHECK(sigmoid(1e200) == 1.0);
    CHECK(sigmoid(-1e200) == 0.0);
    for (double x : {0.3, 2.0, 17.0, 1e3, 1e6}) {
        CHECK(sigmoid(-x) == Approx(1.0 - sigmoid(x)).margin(1e-15));
        // The far tail without cancellation: S(-x) ~ 1 / (4 x^2).
        if (x >= 1e3) CHECK(sigmoid(-x) == Approx(0.25 / (x * x)).epsilon(1e-5));
    }
}

TEST_CASE("coefficients in the paper's wavelength-in-nm form give the same polynomial",
          "[analytic]") {
    const SigmoidCoefficients c{3.5, -2.25, 0.75};
    const auto p = paperCoefficients(c);
    for (double l : {360.0, 451.0, 595.0, 700.0, 830.0}) {
        const double t = (l - 595.0) / 235.0;
        CHECK(p[0] * l * l + p[1] * l + p[2] == Approx(3.5 * t * t - 2.25 * t + 0.75).margin(1e-9));
    }
}

TEST_CASE("the fit's 5 nm weights agree with reflectiveXYZ", "[analytic]") {
    for (const SigmoidCoefficients& c :
         {SigmoidCoefficients{0, 0, 0.3}, SigmoidCoefficients{6.9, 6.5, -0.5},
          SigmoidCoefficients{-38.8, -18.5, -0.23}, SigmoidCoefficients{13.9, -0.1, -3.0}}) {
        const Vec3d fast = sigmoidRgbUnderD65(c);
        const Vec3d full = rgbUnderD65(sigmoidSpectrum(c));
        for (int k = 0; k < 3; ++k) CHECK(fast[k] == Approx(full[k]).margin(1e-12));
    }
    // The flat reflectance 1: tabulated D65 versus BT.709's rounded D65 differ by ~1e-4 (header).
    const Vec3d w = flatWhiteRgbUnderD65();
    const Vec3d w_full = rgbUnderD65(Spectrum::constant(1.0));
    for (int k = 0; k < 3; ++k) {
        CHECK(w[k] == Approx(w_full[k]).margin(1e-12));
        CHECK(w[k] == Approx(1.0).margin(3e-4));
    }
}

TEST_CASE("RGB -> spectrum -> RGB round trip over [0.02, 0.98]^3", "[analytic]") {
    // 8 steps per axis, 512 fits, through the general reflectiveXYZ path. SPEC.md asks for the
    // RGB; the tolerance is 0.002, and the white-balance bound of the header (|w - 1| < 3e-4) is
    // what the fit actually achieves.
    constexpr int n = 8;
    double worst = 0;
    Vec3d worst_at;
    int not_converged = 0;
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j)
            for (int k = 0; k < n; ++k) {
                const double r = 0.02 + 0.96 * i / (n - 1), g = 0.02 + 0.96 * j / (n - 1),
                             b = 0.02 + 0.96 * k / (n - 1);
                const RgbFit fit = fitSigmoidToRgb(r, g, b);
                if (!fit.converged) ++not_converged;
                const double e = maxDiff(rgbUnderD65(rgbToReflectance(r, g, b)), r, g, b);
                if (e > worst) worst = e, worst_at = Vec3d{{r, g, b}};
            }
    INFO("worst " << worst << " at (" << worst_at[0] << ", " << worst_at[1] << ", " << worst_at[2]
                  << ")");
    CHECK(not_converged == 0);
    CHECK(worst < 0.002);
    CHECK(worst < 3e-4);
}

TEST_CASE("the whole cube [0, 1]^3 is reached, faces and corners included", "[analytic]") {
    // The fit residual is against rgb * w (header); every grid point converges to 1e-10.
    constexpr int n = 6;
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j)
            for (int k = 0; k < n; ++k) {
                const double r = i / (n - 1.0), g = j / (n - 1.0), b = k / (n - 1.0);
                const RgbFit fit = fitSigmoidToRgb(r, g, b);
                INFO("rgb " << r << " " << g << " " << b << " residual " << fit.max_residual);
                CHECK(fit.converged);
                CHECK(fit.max_residual <= 1e-10);
                CHECK(maxDiff(sigmoidRgbUnderD65(fit.coefficients), r, g, b) < 3e-4);
            }
}

TEST_CASE("random colours are fitted from the start table in a few steps", "[analytic]") {
    // The fit starts from the trilinear blend of the tabulated fits (rgb_to_spectrum.cpp) and
    // needs 2-4 Levenberg-Marquardt steps; more than 12 means the start was useless and the
    // continuation fit from grey ran instead (it takes 15 or more). 3 000 colours uniform in the
    // cube (a fixed linear congruential sequence), each to the final tolerance.
    uint64_t state = 12345;
    auto next = [&] {
        state = state * 6364136223846793005ull + 1442695040888963407ull;
        return static_cast<double>(state >> 11) * 0x1.0p-53;
    };
    int steps = 0, most = 0;
    for (int i = 0; i < 3000; ++i) {
        const double r = next(), g = next(), b = next();
        const RgbFit fit = fitSigmoidToRgb(r, g, b);
        INFO("rgb " << r << " " << g << " " << b);
        REQUIRE(fit.converged);
        CHECK(fit.max_residual <= 1e-10);
        steps += fit.iterations, most = std::max(most, fit.iterations);
    }
    CHECK(most <= 12);
    CHECK(steps / 3000.0 < 4.0);
}

TEST_CASE("fitted spectra lie in [0, 1] at every wavelength - maxValue/minValue are exact",
          "[analytic]") {
    const double values[] = {0.0, 0.02, 0.3, 0.7, 0.98, 1.0};
    for (double r : values)
        for (double g : values)
            for (double b : values) {
                const Spectrum s = rgbToReflectance(r, g, b);
                double lo = 2, hi = -1;
                for (double l = 360.0; l <= 830.0; l += 0.25) {
                    const double v = s(l);
                    lo = std::min(lo, v), hi = std::max(hi, v);
                }
                INFO("rgb " << r << " " << g << " " << b);
                CHECK(lo >= 0.0);
                CHECK(hi <= 1.0);
                // Exact extremes: never inside the sampled range, and within the scan's resolution.
                CHECK(s.maxValue(360, 830) >= hi);
                CHECK(s.minValue(360, 830) <= lo);
                CHECK(s.maxValue(360, 830) == Approx(hi).margin(1e-4));
                CHECK(s.minValue(360, 830) == Approx(lo).margin(1e-4));
                CHECK(s.maxValue(360, 830) <= 1.0);
                CHECK(s.minValue(360, 830) >= 0.0);
            }
    // The vertex of the quadratic inside the interval sets the extreme (here at t = 0.5: 627.5 nm).
    const Spectrum bump = sigmoidSpectrum({-4.0, 4.0, 0.0});
    CHECK(bump.maxValue(360, 830) == Approx(sigmoid(1.0)).epsilon(1e-15));
    CHECK(bump.maxValue(360, 600) == Approx(bump(600.0)).epsilon(1e-15));
    CHECK(bump.minValue(360, 830) == Approx(bump(360.0)).epsilon(1e-15));
}

TEST_CASE("greys are flat - 0 and 1 are exactly the constant spectra 0 and 1", "[analytic]") {
    for (double v : {0.0, 0.02, 0.18, 0.5, 0.98, 1.0}) {
        const Spectrum s = rgbToReflectance(v, v, v);
        CHECK(s.minValue(360, 830) == v);
        CHECK(s.maxValue(360, 830) == v);
        for (double l = 360.0; l <= 830.0; l += 5.0) CHECK(s(l) == v);
        const RgbFit fit = fitSigmoidToRgb(v, v, v);
        CHECK(fit.coefficients.c0 == 0.0);
        CHECK(fit.coefficients.c1 == 0.0);
        CHECK(sigmoidSpectrum(fit.coefficients)(550.0) == Approx(v).margin(1e-15));
    }
    // Continuity through the greys: a tiny tint gives a nearly flat spectrum.
    const Spectrum near = rgbToReflectance(0.5 + 1e-6, 0.5, 0.5);
    CHECK(near.maxValue(360, 830) - near.minValue(360, 830) < 1e-5);
}

TEST_CASE("RGB components outside [0, 1] are InputError naming the value", "[analytic]") {
    CHECK_THROWS_AS(rgbToReflectance(0.5, 1.5, 0.5), InputError);
    CHECK_THROWS_WITH(rgbToReflectance(0.5, 1.5, 0.5), Catch::Contains("g = 1.5"));
    CHECK_THROWS_WITH(rgbToReflectance(-0.25, 0.5, 0.5), Catch::Contains("r = -0.25"));
    CHECK_THROWS_WITH(fitSigmoidToRgb(0.5, 0.5, 1.0000001, "materials.red.albedo"),
                      Catch::Contains("materials.red.albedo") && Catch::Contains("1.0000001"));
    CHECK_THROWS_AS(rgbToReflectance(std::nan(""), 0.5, 0.5), InputError);
    CHECK_THROWS_AS(rgbToReflectance(0.5, 0.5, std::numeric_limits<double>::infinity()),
                    InputError);
    CHECK_NOTHROW(rgbToReflectance(0.0, 1.0, 0.0));
}

TEST_CASE("the fit is deterministic", "[analytic]") {
    for (const Vec3d& rgb : {Vec3d{{0.63, 0.06, 0.05}}, Vec3d{{0.02, 0.98, 0.5}}}) {
        const RgbFit a = fitSigmoidToRgb(rgb[0], rgb[1], rgb[2]);
        const RgbFit b = fitSigmoidToRgb(rgb[0], rgb[1], rgb[2]);
        CHECK(std::memcmp(&a.coefficients, &b.coefficients, sizeof(SigmoidCoefficients)) == 0);
        CHECK(a.iterations == b.iterations);
    }
}

TEST_CASE("SPEC.md's red albedo {\"rgb\": [0.63, 0.06, 0.05]}", "[analytic]") {
    const Spectrum red = rgbToReflectance(0.63, 0.06, 0.05);
    CHECK(maxDiff(rgbUnderD65(red), 0.63, 0.06, 0.05) < 1e-4);
    // A red reflector: low in the blue, high in the red.
    CHECK(red(450.0) < 0.1);
    CHECK(red(700.0) > 0.6);
}

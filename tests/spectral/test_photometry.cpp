// Photometry and Planck: each number cited.
#include <catch2/catch.hpp>
#include <cmath>

#include "spectral/amount.h"
#include "spectral/constants.h"
#include "spectral/error.h"
#include "spectral/integrate.h"
#include "spectral/observer.h"
#include "spectral/photometry.h"

using namespace candela;
using Catch::Matchers::WithinRel;

TEST_CASE("Planck's law at 483 nm and 6000 K is 3.1849e4 W/m2/sr/nm", "[analytic]") {
    // pbrt-v4's test (Blackbody(483, 6000) = 3.1849e13 W/m2/sr/m), per nm: x 1e-9.
    CHECK_THAT(planck_W_m2_sr_nm(483.0, 6000.0), WithinRel(3.1849e4, 1e-4));
}

TEST_CASE("Wien's displacement law: the blackbody peak is at b / T", "[analytic]") {
    // b = 2.897771955e-3 m K (CODATA 2018).
    for (double t : {3000.0, 5778.0, 6000.0}) {
        const double expected_nm = 2.897771955e-3 / t * 1e9;
        double best_nm = 0, best = 0;
        for (double l = expected_nm - 20; l <= expected_nm + 20; l += 0.001) {
            const double b = planck_W_m2_sr_nm(l, t);
            if (b > best) best = b, best_nm = l;
        }
        CHECK(best_nm == Approx(expected_nm).margin(0.002));
    }
}

TEST_CASE("pi times the integral of Planck's law is sigma T^4", "[analytic]") {
    // Exitance of a blackbody M = pi int B dl = sigma T^4 (Stefan-Boltzmann, CODATA 2018 sigma).
    const double t = 5000.0;
    const Spectrum b = Spectrum::blackbody(t);
    const double m = kPi * integrate(b, 10.0, 200000.0, 0.5);
    CHECK_THAT(m, WithinRel(kStefanBoltzmann_W_m2_K4 * std::pow(t, 4), 1e-5));
}

TEST_CASE("integral of y-bar over 360-830 nm", "[analytic]") {
    // CIE 1931 2 deg at 5 nm: sum of y-bar x 5 nm = 106.8566 (5 nm table of CIE 15:2004 T.4);
    // trapezoid and summation agree because y-bar is ~0 at both ends.
    CHECK(cie1931().y_integral_nm == Approx(106.8566).margin(5e-4));
}

TEST_CASE("1 W at 555 nm is 683.002 lm and 540 THz is 683 lm per W", "[analytic]") {
    CHECK(monochromaticEfficacy_lm_W(555.0) == Approx(683.002).epsilon(1e-9));
    // 540e12 Hz is 555.016 nm in standard air (CIE S 017); V there is 0.999984 by linear
    // interpolation of the 5 nm table (0.999993 in the CIE 1 nm table): 683.00 lm/W within 0.015.
    CHECK(monochromaticEfficacy_lm_W(555.016) == Approx(683.0).margin(0.015));
}

TEST_CASE("photometric amounts against closed forms, not against the scaling code", "[analytic]") {
    // A flat spectrum of c W/sr/nm has K_m c int y-bar dl cd = 683.002 x 106.8566 c (the CIE 5 nm
    // table's integral): asking for that many cd must give back c = 1 exactly.
    const Spectrum s = scaleToAmount(Spectrum::constant(3.0), RadiometricQuantity::Intensity,
                                     {683.002 * 106.8566, "cd"}, 360, 830);
    CHECK(s(555) == Approx(1.0).epsilon(5e-6));
    // A triangle 550-560 nm peaking at 1 W/m2/nm: the renderer holds it and V, which is linear
    // between the CIE 5 nm table's V(550) = 0.9949501, V(555) = 1, V(560) = 0.995, as what they
    // are, straight lines, so its illuminance is K_m times the integral of the product of two
    // linear functions on each half: 5 nm (V(550) / 6 + V(555) / 3) + 5 nm (V(560) / 6 + V(555)
    // / 3) = 4.9916251 nm, 3409.29 lx per unit peak. (The CIE 5 nm summation sees only its
    // middle sample: K_m V(555) 5 nm = 3415.01 lx, 0.17% more.) Asking for 1000 lx sets the
    // peak to 1000 / 3409.29.
    const Spectrum tri = Spectrum::piecewiseLinear({550, 555, 560}, {0, 1, 0});
    const Spectrum e = scaleToAmount(tri, RadiometricQuantity::Irradiance, {1000, "lx"}, 360, 830);
    const double v550 = 0.9949501, v555 = 1.0, v560 = 0.995;
    const double integral_nm = 5 * (v550 / 6 + v555 / 3) + 5 * (v560 / 6 + v555 / 3);
    CHECK(e(555) == Approx(1000 / (683.002 * integral_nm)).epsilon(1e-9));
    // A band-pass step: 1 W/sr/nm from 500 to 600 nm, zero outside. The renderer's 1 nm grid
    // turns each step into a 1 nm ramp (499-500, 600-601 nm), 101 nm of band in all: 10 W/sr
    // is 10 / 101 W/sr/nm inside. (The 5 nm summation took 105 nm, 4% too little light.)
    const Spectrum box = Spectrum::piecewiseLinear({500, 600}, {1, 1});
    const Spectrum b = scaleToAmount(box, RadiometricQuantity::Intensity, {10, "W/sr"}, 360, 830);
    CHECK(b(550) == Approx(10.0 / 101).epsilon(1e-12));
    // Radiometric amounts with a non-flat shape: a tent 400-550-700 nm of height 2 integrates to
    // 300 nm (exactly, by the trapezoid rule on knots that lie on the 5 nm grid).
    const Spectrum tent = Spectrum::piecewiseLinear({400, 550, 700}, {0, 2, 0});
    const Spectrum r = scaleToAmount(tent, RadiometricQuantity::Flux, {150, "W"}, 360, 830);
    CHECK(r(550) == Approx(1.0).epsilon(1e-9));
}

TEST_CASE("scaling a spectrum to an amount", "[analytic]") {
    const Spectrum flat = Spectrum::constant(1.0);
    SECTION("radiometric: integral over the range equals the value") {
        Spectrum s = scaleToAmount(flat, RadiometricQuantity::Flux, {100.0, "W"}, 400, 700);
        CHECK(integrate(s, 400, 700) == Approx(100.0));
    }
    SECTION("spectral: values multiplied") {
        Spectrum s =
            scaleToAmount(flat, RadiometricQuantity::Radiance, {2.5, "W/m2/sr/nm"}, 400, 700);
        CHECK(s(550) == Approx(2.5));
    }
    SECTION("photometric: the photometric integral equals the value") {
        Spectrum s = scaleToAmount(Spectrum::blackbody(3000), RadiometricQuantity::Intensity,
                                   {100.0, "cd"}, 360, 830);
        CHECK(candelasFromSpectralIntensity(s) == Approx(100.0));
    }
    SECTION("wrong unit and negative values are InputErrors") {
        CHECK_THROWS_AS(scaleToAmount(flat, RadiometricQuantity::Flux, {1.0, "cd"}, 400, 700),
                        InputError);
        CHECK_THROWS_WITH(scaleToAmount(flat, RadiometricQuantity::Flux, {1.0, "cd"}, 400, 700),
                          Catch::Contains("lm"));
        CHECK_THROWS_AS(scaleToAmount(flat, RadiometricQuantity::Flux, {-1.0, "W"}, 400, 700),
                        InputError);
    }
}

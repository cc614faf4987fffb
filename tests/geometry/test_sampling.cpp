// Chi-square goodness-of-fit tests of the warps in geometry/sampling.h (the method of Mitsuba 3's
// and Nori's warp tests): 100k samples with a fixed seed, binned 10 x 20 in (cos theta, phi)
// (or (r^2, phi) on the disk), against the bin probabilities integrated in closed form from each
// warp's pdf. Significance 1% over all chi-square tests in this file (Bonferroni: each must
// exceed 0.01 / kChiSquareTests), so a correct warp fails with probability below 1%.
#include <catch2/catch.hpp>
#include <cmath>
#include <functional>

#include "geometry/sampling.h"
#include "test_util.h"

using namespace candela;
using candela::test::Rng;

namespace {

constexpr int kChiSquareTests = 8;
constexpr double kAlpha = 0.01 / kChiSquareTests;
constexpr int kSamples = 100000;
constexpr int kBinsX = 10, kBinsPhi = 20;

double phiOf(const Vec3& v) {
    double phi = std::atan2(v.y, v.x);
    return phi < 0 ? phi + 2 * kPi : phi;
}

// Bins samples by x = coordinate(sample) in [x_lo, x_hi] and phi in [0, 2 pi); `cell` gives the
// exact probability of [x0, x1] x [phi0, phi1].
candela::test::ChiSquare binnedChiSquare(
    uint64_t seed, const std::function<Vec3(double, double)>& warp,
    const std::function<double(const Vec3&)>& coordinate, double x_lo, double x_hi,
    const std::function<double(double, double, double)>& cell) {
    Rng rng(seed);
    std::vector<double> observed(kBinsX * kBinsPhi, 0.0), expected(kBinsX * kBinsPhi);
    for (int s = 0; s < kSamples; ++s) {
        const Vec3 v = warp(rng.uniform(), rng.uniform());
        const double x = coordinate(v);
        int ix = static_cast<int>((x - x_lo) / (x_hi - x_lo) * kBinsX);
        int ip = static_cast<int>(phiOf(v) / (2 * kPi) * kBinsPhi);
        ix = std::clamp(ix, 0, kBinsX - 1);
        ip = std::clamp(ip, 0, kBinsPhi - 1);
        observed[ix * kBinsPhi + ip] += 1;
    }
    const double dphi = 2 * kPi / kBinsPhi;
    for (int ix = 0; ix < kBinsX; ++ix) {
        const double x0 = x_lo + (x_hi - x_lo) * ix / kBinsX;
        const double x1 = x_lo + (x_hi - x_lo) * (ix + 1) / kBinsX;
        for (int ip = 0; ip < kBinsPhi; ++ip) expected[ix * kBinsPhi + ip] = cell(x0, x1, dphi);
    }
    const auto r = candela::test::chiSquare(observed, expected, kSamples);
    INFO("chi2 = " << r.statistic << " dof = " << r.dof << " p = " << r.p_value);
    return r;
}

double cosTheta(const Vec3& v) { return v.z; }

}  // namespace

TEST_CASE("Cosine hemisphere matches pdf cos(theta)/pi", "[statistical]") {
    // P(bin) = int int mu / pi dmu dphi = (mu1^2 - mu0^2) / 2 * dphi / pi.
    const auto r = binnedChiSquare(
        1, sampleCosineHemisphere, cosTheta, 0, 1,
        [](double m0, double m1, double dphi) { return 0.5 * (m1 * m1 - m0 * m0) * dphi / kPi; });
    INFO("p = " << r.p_value);
    CHECK(r.p_value > kAlpha);
    // Malley's method keeps every sample on the unit sphere, in the upper hemisphere.
    Rng rng(11);
    for (int i = 0; i < 1000; ++i) {
        const Vec3 v = sampleCosineHemisphere(rng.uniform(), rng.uniform());
        CHECK(length(v) == Approx(1.0).margin(1e-12));
        CHECK(v.z >= 0);
    }
    CHECK(cosineHemispherePdf(0.5) == Approx(0.5 / kPi));
    CHECK(cosineHemispherePdf(-0.1) == 0.0);
}

TEST_CASE("Uniform sphere matches pdf 1/(4 pi)", "[statistical]") {
    // P(bin) = dmu dphi / (4 pi), mu in [-1, 1].
    const auto r = binnedChiSquare(
        2, sampleUniformSphere, cosTheta, -1, 1,
        [](double m0, double m1, double dphi) { return (m1 - m0) * dphi / (4 * kPi); });
    INFO("p = " << r.p_value);
    CHECK(r.p_value > kAlpha);
    CHECK(uniformSpherePdf() == Approx(1 / (4 * kPi)));
}

TEST_CASE("Uniform hemisphere matches pdf 1/(2 pi)", "[statistical]") {
    const auto r = binnedChiSquare(
        3, sampleUniformHemisphere, cosTheta, 0, 1,
        [](double m0, double m1, double dphi) { return (m1 - m0) * dphi / (2 * kPi); });
    INFO("p = " << r.p_value);
    CHECK(r.p_value > kAlpha);
}

TEST_CASE("Uniform cone matches pdf 1/(2 pi (1 - cos_max))", "[statistical]") {
    // Wide (cos_max = -0.3, more than a hemisphere) and narrow (cos_max = 0.999) cones.
    int seed = 4;
    for (double cos_max : {-0.3, 0.999}) {
        const auto r = binnedChiSquare(
            seed++, [cos_max](double u1, double u2) { return sampleUniformCone(u1, u2, cos_max); },
            cosTheta, cos_max, 1,
            [cos_max](double m0, double m1, double dphi) {
                return (m1 - m0) * dphi * uniformConePdf(cos_max);
            });
        INFO("cos_max = " << cos_max << " p = " << r.p_value);
        CHECK(r.p_value > kAlpha);
    }
    // A cone of 1e-6 rad still yields unit directions inside it (sin^2 computed without
    // cancellation).
    const double cos_tiny = std::cos(1e-6);
    Rng rng(12);
    for (int i = 0; i < 1000; ++i) {
        const Vec3 v = sampleUniformCone(rng.uniform(), rng.uniform(), cos_tiny);
        CHECK(length(v) == Approx(1.0).margin(1e-12));
        CHECK(std::sqrt(v.x * v.x + v.y * v.y) <= 1e-6 * (1 + 1e-9));
    }
}

TEST_CASE("Concentric disk is uniform by area", "[statistical]") {
    // Binned in (r^2, phi): a uniform disk has P(bin) = d(r^2) dphi / (2 pi).
    const auto r = binnedChiSquare(
        6, sampleUniformDiskConcentric, [](const Vec3& v) { return v.x * v.x + v.y * v.y; }, 0, 1,
        [](double a0, double a1, double dphi) { return (a1 - a0) * dphi / (2 * kPi); });
    INFO("p = " << r.p_value);
    CHECK(r.p_value > kAlpha);
}

TEST_CASE("The chi-square test has power: hemisphere samples are not cosine-distributed",
          "[statistical]") {
    const auto r = binnedChiSquare(
        7, sampleUniformHemisphere, cosTheta, 0, 1,
        [](double m0, double m1, double dphi) { return 0.5 * (m1 * m1 - m0 * m0) * dphi / kPi; });
    CHECK(r.p_value < 1e-12);
}

TEST_CASE("Uniform triangle barycentrics have the Dirichlet(1,1,1) moments", "[statistical]") {
    // Uniform on the simplex: E[b_i] = 1/3, E[b_i^2] = 1/6, E[b_i b_j] = 1/12; marginal density of
    // b0 is 2 (1 - b0), so P(b0 in [a, b]) = (1 - a)^2 - (1 - b)^2.
    Rng rng(8);
    const int n = kSamples;
    double s0 = 0, s00 = 0, s01 = 0, s1 = 0;
    std::vector<double> observed(kBinsPhi, 0.0), expected(kBinsPhi);
    for (int i = 0; i < n; ++i) {
        double b0, b1;
        sampleUniformTriangle(rng.uniform(), rng.uniform(), &b0, &b1);
        REQUIRE(b0 >= 0);
        REQUIRE(b1 >= 0);
        REQUIRE(b0 + b1 <= 1);
        s0 += b0;
        s1 += b1;
        s00 += b0 * b0;
        s01 += b0 * b1;
        observed[std::min(kBinsPhi - 1, static_cast<int>(b0 * kBinsPhi))] += 1;
    }
    // Standard errors from the Dirichlet variances: Var b = 1/18, Var b^2 = 1/10 - 1/36,
    // Var(b0 b1) = 1/90 - 1/144.
    CHECK(std::abs(s0 / n - 1.0 / 3) < 4 * std::sqrt(1.0 / 18 / n));
    CHECK(std::abs(s1 / n - 1.0 / 3) < 4 * std::sqrt(1.0 / 18 / n));
    CHECK(std::abs(s00 / n - 1.0 / 6) < 4 * std::sqrt((1.0 / 10 - 1.0 / 36) / n));
    CHECK(std::abs(s01 / n - 1.0 / 12) < 4 * std::sqrt((1.0 / 90 - 1.0 / 144) / n));
    for (int i = 0; i < kBinsPhi; ++i) {
        const double a = double(i) / kBinsPhi, b = double(i + 1) / kBinsPhi;
        expected[i] = (1 - a) * (1 - a) - (1 - b) * (1 - b);
    }
    const auto r = candela::test::chiSquare(observed, expected, n);
    INFO("chi2 = " << r.statistic << " p = " << r.p_value);
    CHECK(r.p_value > kAlpha);
}

TEST_CASE("Incomplete gamma matches chi-square tables", "[analytic]") {
    // Published critical values: P(chi2_1 >= 3.841) = 0.05, P(chi2_10 >= 18.307) = 0.05,
    // P(chi2_199 >= 232.912) = 0.05 (from the chi-square quantile function).
    CHECK(candela::test::upperIncompleteGammaQ(0.5, 3.841459 / 2) == Approx(0.05).epsilon(1e-4));
    CHECK(candela::test::upperIncompleteGammaQ(5, 18.307038 / 2) == Approx(0.05).epsilon(1e-4));
    CHECK(candela::test::upperIncompleteGammaQ(99.5, 232.9118 / 2) == Approx(0.05).epsilon(1e-3));
}

TEST_CASE("sampleLinear inverts the linear density's CDF: closed forms at the special cases",
          "[analytic]") {
    // Density a (1 - x) + b x normalised: a = b is uniform (x = u), a = 0 is 2x (x = sqrt(u)),
    // b = 0 is 2 (1 - x) (x = 1 - sqrt(1 - u)); in general the CDF (a x + (b - a) x^2 / 2) /
    // ((a + b) / 2) at the sample returns u.
    for (const double u : {0.0, 1e-9, 0.1, 0.37, 0.5, 0.9, 1.0 - 1e-12}) {
        INFO("u = " << u);
        CHECK(sampleLinear(u, 2.0, 2.0) == Approx(u).margin(1e-15));
        CHECK(sampleLinear(u, 0.0, 3.0) == Approx(std::sqrt(u)).margin(1e-15));
        CHECK(sampleLinear(u, 3.0, 0.0) == Approx(1.0 - std::sqrt(1.0 - u)).margin(1e-12));
        for (const auto& [a, b] : {std::pair{0.2, 5.0}, {5.0, 0.2}, {1.0, 1.0 + 1e-9}}) {
            const double x = sampleLinear(u, a, b);
            CHECK(x >= 0.0);
            CHECK(x < 1.0);
            CHECK((a * x + (b - a) * x * x / 2) / ((a + b) / 2) == Approx(u).margin(1e-12));
        }
    }
}

TEST_CASE("sampleBilinear draws bilinearPdf (chi-square on a 10 x 10 grid)", "[statistical]") {
    // Cell probabilities from the bilinear interpolant's closed-form integrals (test_util.h).
    const double w[4] = {0.3, 2.0, 1.1, 0.05};
    const double sum = w[0] + w[1] + w[2] + w[3];
    const int grid = 10, n = 200000;
    const std::vector<double> expected = candela::test::bilinearCellProbabilities(w, grid);
    std::vector<double> observed(grid * grid, 0.0);
    Rng rng(77);
    for (int k = 0; k < n; ++k) {
        double s = 0, t = 0;
        sampleBilinear(rng.uniform(), rng.uniform(), w, &s, &t);
        REQUIRE(s >= 0);
        REQUIRE(s < 1);
        REQUIRE(t >= 0);
        REQUIRE(t < 1);
        observed[std::min(grid - 1, int(s * grid)) * grid + std::min(grid - 1, int(t * grid))] += 1;
    }
    // The density at the corners is 4 w / sum (mean 1 over the square).
    CHECK(bilinearPdf(0, 0, w) == Approx(4 * w[0] / sum));
    CHECK(bilinearPdf(1, 1, w) == Approx(4 * w[3] / sum));
    CHECK(bilinearPdf(0.5, 0.5, w) == Approx(1.0));
    const auto chi = candela::test::chiSquare(observed, expected, n);
    INFO("chi2 " << chi.statistic << " dof " << chi.dof << " p " << chi.p_value);
    CHECK(chi.p_value > kAlpha);
}

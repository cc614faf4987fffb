// The wavelength sampler (spectral/wavelength_sampler.h): its pdf is a density on [min, max],
// its samples follow it (chi-square, as Mitsuba 3 and Nori test their warps), every lane is
// marginally distributed with it, and the estimator sum_i w_i f(lambda_i) with the weights
// w_i = 1 / (n pdf_i) of SampledWavelengths::estimatorWeight() is unbiased for int f dl,
// checked against its own standard error (4 sigma, fixed seeds).
#include <catch2/catch.hpp>
#include <cmath>
#include <random>
#include <vector>

#include "spectral/error.h"
#include "spectral/observer.h"
#include "spectral/wavelength_sampler.h"

using namespace candela;

namespace {

struct Range {
    double lo, hi;
};
const Range kRanges[] = {{360, 830}, {500, 510}, {800, 1000}, {380, 780.3}};

// Midpoint rule with 2e5 steps: the pdf is piecewise constant on 0.5 nm cells and V(l) piecewise
// linear on 5 nm knots, so this is exact to ~1e-6 relative.
template <class F>
double integrate(F f, double lo, double hi, int steps = 200000) {
    const double h = (hi - lo) / steps;
    double s = 0;
    for (int i = 0; i < steps; ++i) s += f(lo + (i + 0.5) * h);
    return s * h;
}

// Upper 1e-4 quantile of chi-square with k degrees of freedom (Wilson-Hilferty, z = 3.719).
double chiSquareCritical(int k) {
    const double z = 3.719, a = 2.0 / (9.0 * k);
    return k * std::pow(1 - a + z * std::sqrt(a), 3);
}

}  // namespace

TEST_CASE("wavelength sampler: the pdf integrates to 1 over [min, max] and is 0 outside",
          "[analytic]") {
    for (const Range& r : kRanges) {
        const WavelengthSampler s(r.lo, r.hi);
        INFO("range " << r.lo << "-" << r.hi);
        CHECK(integrate([&](double l) { return s.pdf_per_nm(l); }, r.lo, r.hi) ==
              Approx(1.0).epsilon(1e-6));
        CHECK(s.pdf_per_nm(r.lo - 1e-3) == 0.0);
        CHECK(s.pdf_per_nm(r.hi + 1e-3) == 0.0);
        // The mixture has 3/4 of its mass uniform: pdf >= 0.75 / (max - min) everywhere.
        for (double l = r.lo; l < r.hi; l += (r.hi - r.lo) / 97)
            CHECK(s.pdf_per_nm(l) >= 0.75 / (r.hi - r.lo) * (1 - 1e-9));
    }
}

TEST_CASE("wavelength sampler: each lane's samples follow the pdf (chi-square)", "[statistical]") {
    // 64 equal-width bins, expected counts from the integral of pdf_per_nm over each bin.
    const int bins = 64, n = 64000;
    // Lane steps: the default 1/N and the sampler's lattice step for 16 samples of 4 lanes
    // ((1 + 1/16) / 4): a lane's marginal is the pdf whatever the step.
    for (const double lane_step : {0.0, 0.265625})
        for (const Range& r : kRanges) {
            for (int active = 1; active <= SampledWavelengths::N; ++active) {
                const WavelengthSampler s(r.lo, r.hi, active);
                std::vector<double> expected(bins);
                const double w = (r.hi - r.lo) / bins;
                for (int b = 0; b < bins; ++b)
                    expected[b] = n * integrate([&](double l) { return s.pdf_per_nm(l); },
                                                r.lo + b * w, r.lo + (b + 1) * w, 2000);
                std::vector<std::vector<int>> counts(active, std::vector<int>(bins, 0));
                std::mt19937_64 gen(1234 + active);
                std::uniform_real_distribution<double> u(0.0, 1.0);
                for (int k = 0; k < n; ++k) {
                    const SampledWavelengths wl = s.sample(u(gen), lane_step);
                    REQUIRE(wl.activeLanes() == active);
                    for (int i = 0; i < SampledWavelengths::N; ++i) {
                        const double l = wl.lambda_nm(i);
                        REQUIRE(l >= r.lo);
                        REQUIRE(l <= r.hi);
                        if (i < active) {
                            // The pdf a lane carries is the density it was drawn from.
                            REQUIRE(wl.pdf(i) == Approx(s.pdf_per_nm(l)).epsilon(1e-3));
                            ++counts[i][std::min(bins - 1, static_cast<int>((l - r.lo) / w))];
                        } else {
                            REQUIRE(wl.pdf(i) == 0.0f);  // inactive lanes carry nothing
                            REQUIRE(wl.estimatorWeight()[i] == 0.0f);
                        }
                    }
                }
                for (int i = 0; i < active; ++i) {
                    double chi2 = 0;
                    for (int b = 0; b < bins; ++b)
                        chi2 += (counts[i][b] - expected[b]) * (counts[i][b] - expected[b]) /
                                expected[b];
                    INFO("range " << r.lo << "-" << r.hi << ", " << active << " active lanes, step "
                                  << lane_step << ", lane " << i << ": chi2 " << chi2);
                    CHECK(chi2 < chiSquareCritical(bins - 1));
                }
            }
        }
}

TEST_CASE("wavelength sampler: lanes are stratified, u_i = u + i / n in CDF space", "[analytic]") {
    // With n active lanes the lanes split the CDF into n equal parts: exactly one lane falls in
    // each quantile interval [j/n, (j+1)/n) of the pdf.
    const WavelengthSampler s(360, 830, 4);
    std::vector<double> cdf_at;  // CDF at the 1/4, 2/4, 3/4 quantiles, by bisection
    for (double q : {0.25, 0.5, 0.75}) {
        double a = 360, b = 830;
        for (int it = 0; it < 60; ++it) {
            const double m = 0.5 * (a + b);
            (integrate([&](double l) { return s.pdf_per_nm(l); }, 360, m, 20000) < q ? a : b) = m;
        }
        cdf_at.push_back(0.5 * (a + b));
    }
    for (double u : {0.01, 0.1, 0.37, 0.61, 0.9, 0.999}) {  // off the quantile boundaries
        const SampledWavelengths wl = s.sample(u);
        int in[4] = {0, 0, 0, 0};
        for (int i = 0; i < 4; ++i) {
            const double l = wl.lambda_nm(i);
            const int j = l < cdf_at[0] - 1e-6   ? 0
                          : l < cdf_at[1] - 1e-6 ? 1
                          : l < cdf_at[2] - 1e-6 ? 2
                                                 : 3;
            ++in[j];
        }
        for (int j = 0; j < 4; ++j) CHECK(in[j] == 1);
    }
}

TEST_CASE("wavelength sampler: sum_i f(l_i) / (n pdf_i) is unbiased for f = 1 and f = V",
          "[statistical]") {
    // int 1 dl = max - min; int V dl by quadrature of the CIE 1924 table (V = 0 beyond 830 nm).
    const int n = 20000;
    for (const Range& r : kRanges) {
        const double v_integral =
            integrate([](double l) { return photopicEfficiency(l); }, r.lo, r.hi);
        for (int active = 1; active <= SampledWavelengths::N; ++active) {
            const WavelengthSampler s(r.lo, r.hi, active);
            std::mt19937_64 gen(99 + active);
            std::uniform_real_distribution<double> u(0.0, 1.0);
            double s1 = 0, s1sq = 0, sv = 0, svsq = 0;
            for (int k = 0; k < n; ++k) {
                const SampledWavelengths wl = s.sample(u(gen));
                const SampledSpectrum w = wl.estimatorWeight();
                double e1 = 0, ev = 0;
                for (int i = 0; i < SampledWavelengths::N; ++i) {
                    e1 += w[i];
                    ev += w[i] * photopicEfficiency(wl.lambda_nm(i));
                }
                s1 += e1, s1sq += e1 * e1, sv += ev, svsq += ev * ev;
            }
            const double m1 = s1 / n, se1 = std::sqrt(std::max(0.0, s1sq / n - m1 * m1) / (n - 1));
            const double mv = sv / n, sev = std::sqrt(std::max(0.0, svsq / n - mv * mv) / (n - 1));
            INFO("range " << r.lo << "-" << r.hi << ", " << active << " lanes: int 1 = " << m1
                          << " +- " << se1 << " (expected " << r.hi - r.lo << "), int V = " << mv
                          << " +- " << sev << " (expected " << v_integral << ")");
            // float pdfs: allow their rounding (1e-6 relative) on top of 4 sigma.
            CHECK(std::abs(m1 - (r.hi - r.lo)) <= 4 * se1 + 1e-6 * (r.hi - r.lo));
            CHECK(std::abs(mv - v_integral) <= 4 * sev + 1e-6 * v_integral + 1e-12);
        }
    }
}

TEST_CASE("wavelength sampler: bad ranges and lane counts are input errors", "[analytic]") {
    CHECK_THROWS_AS(WavelengthSampler(500, 500), InputError);
    CHECK_THROWS_AS(WavelengthSampler(0, 500), InputError);
    CHECK_THROWS_AS(WavelengthSampler(400, 700, 0), InputError);
    CHECK_THROWS_AS(WavelengthSampler(400, 700, SampledWavelengths::N + 1), InputError);
}

TEST_CASE("wavelength sampler: the density changes by at most 0.25% across 1 nm over 360-830 nm",
          "[analytic]") {
    // transport/film.h relies on this: a bin's sample mean weighs the bin by p, so it differs from
    // the plain bin average by at most p's relative change across the bin. By hand, from the
    // header's mixture p = 3/4 / 470 + 1/4 c / cosh^2(0.0072 (l - 538)), c = 0.0072 /
    // (tanh(0.0072 * 292) + tanh(0.0072 * 178)) = 1 / 253.8 per nm: the largest relative change
    // of p over 1 nm is 0.246% and over 10 nm 2.49% (both on the blue flank, near 430 nm, where
    // cosh^2 falls fastest against the uniform floor). The sampler's 0.5 nm cells step p; it is
    // read at cell centres.
    const WavelengthSampler s(360, 830);
    for (double bin_nm : {1.0, 10.0}) {
        double largest = 0;
        for (double l = 360.25; l + bin_nm <= 830; l += 0.5)
            largest = std::max(largest, std::abs(s.pdf_per_nm(l + bin_nm) / s.pdf_per_nm(l) - 1));
        INFO(bin_nm << " nm bins: largest relative change " << largest);
        CHECK(largest <= 0.0025 * bin_nm);
        CHECK(largest >= 0.00240 * bin_nm);  // the hand figure, not a loose bound
    }
}

TEST_CASE("wavelength sampler: every drawn wavelength lies in the cell whose pdf it reports",
          "[analytic]") {
    // The inverse CDF finds its cell from a guide table and at most one step: a wrong cell would
    // put the wavelength outside the cell it takes its pdf from (or beyond the range), and make
    // the map from u to wavelength jump backwards. 2^20 values of u per range, in order.
    for (const Range& r : kRanges) {
        for (int lanes : {1, 3, 4}) {
            const WavelengthSampler s(r.lo, r.hi, lanes);
            INFO("range " << r.lo << "-" << r.hi << ", " << lanes << " lanes");
            const int n = 1 << 20;
            double previous = r.lo;
            int mismatched = 0, backwards = 0, outside = 0;
            for (int k = 0; k < n; ++k) {
                const double u = (k + 0.5) / n;
                const SampledWavelengths wl = s.sample(u, 0.999);  // lane 1 at u - 0.001
                const double l = wl.lambda_nm(0);
                if (l < r.lo || l > r.hi) ++outside;
                if (l < previous) ++backwards;
                previous = l;
                // Either neighbour at a cell boundary.
                const double p = wl.pdf(0);
                const double below = s.pdf_per_nm(l - 1e-9 * r.hi),
                             above = s.pdf_per_nm(l + 1e-9 * r.hi);
                if (std::abs(p - below) > 1e-6 * p && std::abs(p - above) > 1e-6 * p) ++mismatched;
            }
            CHECK(outside == 0);
            CHECK(backwards == 0);
            CHECK(mismatched == 0);
        }
    }
    // A range of one cell (0.3 nm), and u just below 0, which wraps to just below 1.
    const WavelengthSampler one_cell(500, 500.3);
    for (double u : {0.0, 0.5, 0x1.fffffffffffffp-1, -1e-17}) {
        const SampledWavelengths wl = one_cell.sample(u);
        for (int i = 0; i < 4; ++i) {
            CHECK(wl.lambda_nm(i) >= 500);
            CHECK(wl.lambda_nm(i) <= 500.3);
            CHECK(wl.pdf(i) == Approx(1 / 0.3).epsilon(1e-6));
        }
    }
    const SampledWavelengths below = WavelengthSampler(360, 830).sample(-1e-17);
    CHECK(below.lambda_nm(0) <= 830);
    CHECK(below.lambda_nm(0) > 829);
}

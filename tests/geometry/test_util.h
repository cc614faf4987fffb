// Helpers for the geometry tests: a seeded generator, the chi-square p-value and an assertion
// that a call throws InputError whose message names the problem.
#pragma once

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "spectral/error.h"

namespace candela::test {

// SplitMix64 (Steele, Lea and Flood 2014): small, fast, and identical on every platform, which
// std::uniform_real_distribution is not. Uniform doubles in [0, 1) from the top 53 bits.
class Rng {
  public:
    explicit Rng(uint64_t seed) : state_(seed) {}
    uint64_t next() {
        uint64_t z = (state_ += 0x9E3779B97F4A7C15ull);
        z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
        z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
        return z ^ (z >> 31);
    }
    double uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }

  private:
    uint64_t state_;
};

// Mean and standard error of a running sample (the Monte Carlo checks' k sigma).
struct Stats {
    double sum = 0, sum2 = 0;
    long n = 0;
    void add(double x) {
        sum += x;
        sum2 += x * x;
        ++n;
    }
    double mean() const { return sum / n; }
    double stderr_() const {
        const double m = mean();
        return std::sqrt(std::max(0.0, sum2 / n - m * m) / (n - 1));
    }
};

// Regularised upper incomplete gamma Q(a, x) = Gamma(a, x) / Gamma(a): the series for P when
// x < a + 1, else the continued fraction for Q evaluated by the modified Lentz method
// (Numerical Recipes, 3rd ed., section 6.2).
inline double upperIncompleteGammaQ(double a, double x) {
    if (x <= 0) return 1.0;
    const double log_prefactor = a * std::log(x) - x - std::lgamma(a);
    if (x < a + 1) {
        double term = 1.0 / a, sum = term;
        for (int n = 1; n < 10000 && std::abs(term) > 1e-16 * std::abs(sum); ++n) {
            term *= x / (a + n);
            sum += term;
        }
        return 1.0 - sum * std::exp(log_prefactor);
    }
    const double tiny = 1e-300;
    double b = x + 1 - a, c = 1 / tiny, d = 1 / b, h = d;
    for (int i = 1; i < 10000; ++i) {
        const double an = -i * (i - a);
        b += 2;
        d = an * d + b;
        if (std::abs(d) < tiny) d = tiny;
        c = b + an / c;
        if (std::abs(c) < tiny) c = tiny;
        d = 1 / d;
        const double delta = d * c;
        h *= delta;
        if (std::abs(delta - 1) < 1e-16) break;
    }
    return std::exp(log_prefactor) * h;
}

// Pearson's chi-square statistic of observed counts against expected probabilities, and its
// p-value with (bins - 1) degrees of freedom: P(chi2_{k} >= x) = Q(k / 2, x / 2).
struct ChiSquare {
    double statistic = 0;
    int dof = 0;
    double p_value = 0;
};

inline ChiSquare chiSquare(const std::vector<double>& observed,
                           const std::vector<double>& expected_p, double n) {
    ChiSquare r;
    for (size_t i = 0; i < observed.size(); ++i) {
        const double e = expected_p[i] * n;
        REQUIRE(e >= 5);  // the chi-square approximation needs populated bins
        r.statistic += (observed[i] - e) * (observed[i] - e) / e;
    }
    r.dof = static_cast<int>(observed.size()) - 1;
    r.p_value = upperIncompleteGammaQ(0.5 * r.dof, 0.5 * r.statistic);
    return r;
}

// The probability of each cell of a grid x grid split of [0, 1]^2 (index s_cell * grid + t_cell)
// under the bilinear density through corner values w at (s, t) = (0, 0), (1, 0), (0, 1), (1, 1),
// normalised: over [s0, s1] x [t0, t1] the interpolant integrates to the sum of w_k times
// products of int (1 - x) dx = (x1 - x0) - (x1^2 - x0^2) / 2 and int x dx = (x1^2 - x0^2) / 2,
// written out here apart from geometry/sampling.cpp.
inline std::vector<double> bilinearCellProbabilities(const double w[4], int grid) {
    const double sum = w[0] + w[1] + w[2] + w[3];
    auto down = [](double a, double b) { return (b - a) - (b * b - a * a) / 2; };
    auto up = [](double a, double b) { return (b * b - a * a) / 2; };
    std::vector<double> p(static_cast<size_t>(grid) * grid);
    for (int i = 0; i < grid; ++i)
        for (int j = 0; j < grid; ++j) {
            const double s0 = double(i) / grid, s1 = double(i + 1) / grid;
            const double t0 = double(j) / grid, t1 = double(j + 1) / grid;
            p[i * grid + j] =
                4 *
                (down(s0, s1) * down(t0, t1) * w[0] + up(s0, s1) * down(t0, t1) * w[1] +
                 down(s0, s1) * up(t0, t1) * w[2] + up(s0, s1) * up(t0, t1) * w[3]) /
                sum;
        }
    return p;
}

// Asserts that `f()` throws InputError and that its message contains `needle`.
template <class F>
void requireInputError(F&& f, const std::string& needle) {
    try {
        f();
        FAIL("expected InputError mentioning '" << needle << "', nothing was thrown");
    } catch (const InputError& e) {
        INFO("message: " << e.what());
        CHECK(std::string(e.what()).find(needle) != std::string::npos);
    }
}

}  // namespace candela::test

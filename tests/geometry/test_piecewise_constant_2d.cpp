// PiecewiseConstant2D (geometry/piecewise_constant_2d.h): cell frequencies against the weights
// (chi-square), points inside their cells, pdf = P(cell) nx ny and its integral.
#include <catch2/catch.hpp>
#include <cmath>
#include <random>
#include <stdexcept>

#include "geometry/piecewise_constant_2d.h"

using namespace candela;

TEST_CASE("piecewise-constant 2D: cells drawn in proportion to their weights", "[statistical]") {
    const int nx = 7, ny = 5;
    std::vector<double> w(nx * ny);
    double total = 0;
    for (int i = 0; i < nx * ny; ++i) total += w[i] = (i % 4 == 0) ? 0.0 : 1.0 + (i * 37 % 11);
    const PiecewiseConstant2D d(w, nx, ny);
    REQUIRE_FALSE(d.empty());
    CHECK(d.totalWeight() == total);
    std::mt19937_64 gen(5);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    const int n = 200000;
    std::vector<double> count(nx * ny, 0.0);
    for (int k = 0; k < n; ++k) {
        const auto s = d.sample(u(gen), u(gen));
        REQUIRE(s.x >= s.ix / double(nx));
        REQUIRE(s.x < (s.ix + 1) / double(nx));
        REQUIRE(s.y >= s.iy / double(ny));
        REQUIRE(s.y < (s.iy + 1) / double(ny));
        REQUIRE(w[s.iy * nx + s.ix] > 0);  // zero cells are never drawn
        REQUIRE(s.pdf == d.pdf(s.x, s.y));
        count[s.iy * nx + s.ix] += 1;
    }
    double chi2 = 0, integral = 0;
    int dof = -1;
    for (int i = 0; i < nx * ny; ++i) {
        const double p = w[i] / total;
        CHECK(d.cellPdf(i % nx, i / nx) == Approx(p * nx * ny).epsilon(1e-12));
        integral += d.cellPdf(i % nx, i / nx) / (nx * ny);
        if (p == 0) continue;
        chi2 += (count[i] - n * p) * (count[i] - n * p) / (n * p);
        ++dof;
    }
    CHECK(integral == Approx(1.0).epsilon(1e-12));
    // 26 non-zero cells (i % 4 == 0 are empty). 1 - P(chi2 < x) = 1e-4 for dof = 25 at
    // x = 60.14 (chi-square upper quantile).
    CHECK(dof == 25);
    CHECK(chi2 < 60.14);
}

TEST_CASE("piecewise-constant 2D: positions inside a cell are uniform", "[statistical]") {
    // One row of two cells: the leftover fraction of u2 places the point, so x inside the chosen
    // cell follows u2 linearly: u2 = 0.25 (weights 1, 3) is the cell 0 end... check the map.
    const PiecewiseConstant2D d({1.0, 3.0}, 2, 1);
    auto s = d.sample(0.5, 0.125);  // cdf 0, 0.25, 1: u2 = 0.125 is halfway through cell 0
    CHECK(s.ix == 0);
    CHECK(s.x == Approx(0.25));
    CHECK(s.y == Approx(0.5));
    s = d.sample(0.0, 0.625);  // halfway through cell 1
    CHECK(s.ix == 1);
    CHECK(s.x == Approx(0.75));
    CHECK(s.pdf == Approx(1.5));  // P = 3/4 over half the square
    s = d.sample(0.999999999999, 0.999999999999);
    CHECK(s.ix == 1);
}

TEST_CASE("piecewise-constant 2D: bad weights", "[analytic]") {
    CHECK_THROWS_AS(PiecewiseConstant2D({1.0, -1.0}, 2, 1), std::invalid_argument);
    CHECK_THROWS_AS(PiecewiseConstant2D({1.0, NAN}, 2, 1), std::invalid_argument);
    CHECK_THROWS_AS(PiecewiseConstant2D({1.0}, 2, 1), std::invalid_argument);
    CHECK(PiecewiseConstant2D({0.0, 0.0}, 2, 1).empty());
}

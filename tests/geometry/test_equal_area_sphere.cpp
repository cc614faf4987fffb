// Tests of geometry/equal_area_sphere.h: known points (pbrt-v4's orientation), unit length, round
// trips both ways, the equal-area property pinned three independent ways (finite-difference
// Jacobian = 4 pi; Monte Carlo solid angle of each cell of an N x N grid from uniform sphere
// directions = 4 pi / N^2 within its standard error; chi-square of uniform square samples against
// equal-solid-angle (z, phi) bins, whose areas are exact by Archimedes' hat-box theorem), and the
// edge wrap rule (neighbours across an edge are neighbours on the sphere).
#include <catch2/catch.hpp>
#include <cmath>
#include <vector>

#include "geometry/equal_area_sphere.h"
#include "geometry/sampling.h"
#include "test_util.h"

using namespace candela;
using candela::test::Rng;

namespace {

constexpr int kChiSquareTests = 2;  // in this file; each must pass at 0.01 / kChiSquareTests
constexpr double kAlpha = 0.01 / kChiSquareTests;

double distance(const Vec3& a, const Vec3& b) { return length(a - b); }

}  // namespace

TEST_CASE("Equal-area square: known points in pbrt-v4's orientation", "[analytic]") {
    const double s = std::sqrt(0.5);
    struct Known {
        SquarePoint p;
        Vec3 d;
    };
    const Known known[] = {
        {{0.5, 0.5}, {0, 0, 1}},
        {{0, 0}, {0, 0, -1}},
        {{1, 0}, {0, 0, -1}},
        {{0, 1}, {0, 0, -1}},
        {{1, 1}, {0, 0, -1}},
        {{1, 0.5}, {1, 0, 0}},
        {{0, 0.5}, {-1, 0, 0}},
        {{0.5, 1}, {0, 1, 0}},
        {{0.5, 0}, {0, -1, 0}},
        {{0.75, 0.75}, {s, s, 0}},
        {{0.25, 0.25}, {-s, -s, 0}},
        {{0.75, 0.25}, {s, -s, 0}},
        // On the u axis inside the diamond: a = 1/2, r = 1/2, z = 1 - r^2 = 3/4, phi = 0.
        {{0.75, 0.5}, {std::sqrt(1 - 0.75 * 0.75), 0, 0.75}},
    };
    for (const Known& k : known) {
        INFO("u = " << k.p.u << " v = " << k.p.v);
        const Vec3 d = equalAreaSquareToSphere(k.p);
        CHECK(distance(d, k.d) < 1e-15);
    }
    // And back: the poles and axis points (corners all map to -z; the inverse picks one).
    const SquarePoint north = equalAreaSphereToSquare({0, 0, 1});
    CHECK(north.u == Approx(0.5).margin(1e-15));
    CHECK(north.v == Approx(0.5).margin(1e-15));
    const Vec3 south = equalAreaSquareToSphere(equalAreaSphereToSquare({0, 0, -1}));
    CHECK(distance(south, {0, 0, -1}) < 1e-15);
    const SquarePoint plus_x = equalAreaSphereToSquare({1, 0, 0});
    CHECK(plus_x.u == Approx(1.0).margin(1e-15));
    CHECK(plus_x.v == Approx(0.5).margin(1e-15));
    const SquarePoint plus_y = equalAreaSphereToSquare({0, 1, 0});
    CHECK(plus_y.u == Approx(0.5).margin(1e-15));
    CHECK(plus_y.v == Approx(1.0).margin(1e-15));
}

TEST_CASE("Equal-area square: unit length and round trips", "[analytic]") {
    // A grid including the edges, the diamond and the axes.
    for (int i = 0; i <= 64; ++i)
        for (int j = 0; j <= 64; ++j) {
            const SquarePoint p{i / 64.0, j / 64.0};
            const Vec3 d = equalAreaSquareToSphere(p);
            CHECK(std::abs(length(d) - 1.0) < 1e-15);
            // Sphere -> square -> sphere holds everywhere (edges are folded, so the square point
            // may be the edge's twin, but the direction is the same).
            CHECK(distance(equalAreaSquareToSphere(equalAreaSphereToSquare(d)), d) < 1e-14);
        }
    Rng rng(20261216);
    for (int s = 0; s < 100000; ++s) {
        // Square -> sphere -> square at interior points (the map is one-to-one there).
        const SquarePoint p{rng.uniform(), rng.uniform()};
        const SquarePoint q = equalAreaSphereToSquare(equalAreaSquareToSphere(p));
        CHECK(std::abs(q.u - p.u) < 1e-12);
        CHECK(std::abs(q.v - p.v) < 1e-12);
        const Vec3 d = sampleUniformSphere(rng.uniform(), rng.uniform());
        const SquarePoint e = equalAreaSphereToSquare(d * 3.0);  // any length
        CHECK(distance(equalAreaSquareToSphere(e), d) < 1e-13);
    }
}

TEST_CASE("Equal-area square: Jacobian |dS/du x dS/dv| = 4 pi", "[analytic]") {
    // Central differences at random points away from the creases (axes and diamond), where the
    // map is smooth: the area element of the sphere over the unit square is 4 pi everywhere.
    Rng rng(7);
    const double h = 1e-6;
    int tested = 0;
    while (tested < 2000) {
        const SquarePoint p{rng.uniform(), rng.uniform()};
        const double a = 2 * p.u - 1, b = 2 * p.v - 1;
        const double crease =
            std::min({std::abs(a), std::abs(b), std::abs(std::abs(a) + std::abs(b) - 1),
                      1 - std::abs(a), 1 - std::abs(b)});
        if (crease < 1e-3) continue;
        const Vec3 du =
            (equalAreaSquareToSphere({p.u + h, p.v}) - equalAreaSquareToSphere({p.u - h, p.v})) /
            (2 * h);
        const Vec3 dv =
            (equalAreaSquareToSphere({p.u, p.v + h}) - equalAreaSquareToSphere({p.u, p.v - h})) /
            (2 * h);
        INFO("u = " << p.u << " v = " << p.v);
        CHECK(length(cross(du, dv)) == Approx(4 * kPi).epsilon(1e-4));
        ++tested;
    }
}

TEST_CASE("Equal-area square: each grid cell's solid angle is 4 pi / N^2", "[statistical]") {
    // Uniform directions on the sphere (sampleUniformSphere, chi-square tested in
    // test_sampling.cpp) binned by the cell of the N x N grid their square point falls in: the
    // solid angle estimate 4 pi n_cell / M has standard error 4 pi sqrt(p (1 - p) / M) with
    // p = 1 / N^2 if the mapping is equal-area. Each of the N^2 cells must lie within 4 sigma
    // (two-sided 6e-5 per cell, under 0.5% over 64 cells), and the counts pass a chi-square test.
    constexpr int N = 8, M = 200000;
    Rng rng(4242);
    std::vector<double> counts(N * N, 0.0);
    for (int s = 0; s < M; ++s) {
        const Vec3 d = sampleUniformSphere(rng.uniform(), rng.uniform());
        const SquarePoint p = equalAreaSphereToSquare(d);
        const int i = std::clamp(static_cast<int>(p.u * N), 0, N - 1);
        const int j = std::clamp(static_cast<int>(p.v * N), 0, N - 1);
        counts[j * N + i] += 1;
    }
    const double p_cell = 1.0 / (N * N);
    const double sigma_sr = 4 * kPi * std::sqrt(p_cell * (1 - p_cell) / M);
    for (int c = 0; c < N * N; ++c) {
        const double solid_angle_sr = 4 * kPi * counts[c] / M;
        INFO("cell " << c << ": " << solid_angle_sr << " sr, expected " << 4 * kPi * p_cell
                     << " +- " << sigma_sr);
        CHECK(std::abs(solid_angle_sr - 4 * kPi * p_cell) < 4 * sigma_sr);
    }
    const auto r = candela::test::chiSquare(counts, std::vector<double>(N * N, p_cell), M);
    INFO("chi2 = " << r.statistic << " dof = " << r.dof << " p = " << r.p_value);
    CHECK(r.p_value > kAlpha);
}

TEST_CASE("Equal-area square: uniform square samples are uniform on the sphere", "[statistical]") {
    // Bins equal in z and in azimuth have equal solid angle (Archimedes: the area of a sphere
    // zone is 2 pi dz), so each of the 10 x 20 bins has probability 1/200.
    constexpr int kBinsZ = 10, kBinsPhi = 20, M = 100000;
    Rng rng(99);
    std::vector<double> counts(kBinsZ * kBinsPhi, 0.0);
    for (int s = 0; s < M; ++s) {
        const Vec3 d = equalAreaSquareToSphere({rng.uniform(), rng.uniform()});
        double phi = std::atan2(d.y, d.x);
        if (phi < 0) phi += 2 * kPi;
        const int iz = std::clamp(static_cast<int>((d.z + 1) / 2 * kBinsZ), 0, kBinsZ - 1);
        const int ip = std::clamp(static_cast<int>(phi / (2 * kPi) * kBinsPhi), 0, kBinsPhi - 1);
        counts[iz * kBinsPhi + ip] += 1;
    }
    const auto r = candela::test::chiSquare(
        counts, std::vector<double>(kBinsZ * kBinsPhi, 1.0 / (kBinsZ * kBinsPhi)), M);
    INFO("chi2 = " << r.statistic << " dof = " << r.dof << " p = " << r.p_value);
    CHECK(r.p_value > kAlpha);
}

TEST_CASE("Equal-area square: the wrap rule joins neighbours across each edge", "[analytic]") {
    // A point just outside an edge, wrapped, lands next to the point just inside on the sphere:
    // the distance is O(eps) (the map is Lipschitz away from the corners), not O(1).
    const double eps = 1e-4;
    for (int k = 1; k < 100; ++k) {
        const double t = k / 100.0;
        const SquarePoint inside[] = {{eps, t}, {1 - eps, t}, {t, eps}, {t, 1 - eps}};
        const SquarePoint outside[] = {{-eps, t}, {1 + eps, t}, {t, -eps}, {t, 1 + eps}};
        for (int e = 0; e < 4; ++e) {
            const SquarePoint w = wrapEqualAreaSquare(outside[e]);
            INFO("edge " << e << " t = " << t << " -> (" << w.u << ", " << w.v << ")");
            CHECK(w.u >= 0);
            CHECK(w.u <= 1);
            CHECK(w.v >= 0);
            CHECK(w.v <= 1);
            CHECK(distance(equalAreaSquareToSphere(w), equalAreaSquareToSphere(inside[e])) <
                  20 * eps);
        }
    }
    // Inside points are unchanged.
    const SquarePoint p = wrapEqualAreaSquare({0.3, 0.8});
    CHECK(p.u == 0.3);
    CHECK(p.v == 0.8);
}

TEST_CASE("Equal-area square: pixel wrap is the wrap rule at pixel centres", "[analytic]") {
    // For each pixel one step outside a width x height image, the wrapped pixel is the one whose
    // centre the continuous wrap of the outside centre falls in.
    for (const auto& [w, h] : {std::pair{4, 4}, std::pair{5, 3}, std::pair{1, 1}}) {
        for (int y = -1; y <= h; ++y)
            for (int x = -1; x <= w; ++x) {
                if (x >= 0 && x < w && y >= 0 && y < h) continue;
                int xi = x, yi = y;
                wrapEqualAreaPixel(&xi, &yi, w, h);
                const SquarePoint c = wrapEqualAreaSquare({(x + 0.5) / w, (y + 0.5) / h});
                INFO(w << "x" << h << " pixel (" << x << ", " << y << ") -> (" << xi << ", " << yi
                       << ")");
                CHECK(xi == static_cast<int>(std::floor(c.u * w)));
                CHECK(yi == static_cast<int>(std::floor(c.v * h)));
            }
    }
}

// Goniometric intensity grids (transport/image_intensity_distribution.h): orientation of both
// mappings in their frame, the flux integrals against closed forms (uniform = 4 pi, top half =
// 2 pi, a cosine lobe = pi), each quadrature against an independent Monte Carlo integral of
// shape() over the sphere (fixed seed, within 4 standard errors), and the bad grids.
#include <catch2/catch.hpp>
#include <cmath>
#include <vector>

#include "geometry/equal_area_sphere.h"
#include "geometry/sampling.h"
#include "spectral/constants.h"
#include "spectral/error.h"
#include "transport/image_intensity_distribution.h"
#include "transport/rng.h"

using namespace candela;

namespace {

const GridFrame kIdentity{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};

IntensityGrid gridOf(int w, int h, double value) {
    return {w, h, std::vector<double>(static_cast<size_t>(w) * h, value)};
}

// The direction of a grid coordinate (u, v) in the identity frame, written from the mappings'
// definitions in the header (not through the class).
Vec3 latLongDirection(double u, double v) {
    const double phi = 2 * kPi * u, theta = kPi * v;
    return {std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi), std::cos(theta)};
}

struct Estimate {
    double mean, sigma;
};

// int shape dw by Monte Carlo: uniform directions (pdf 1 / (4 pi)), fixed seed.
Estimate monteCarloFlux_sr(const IntensityDistribution& d, uint64_t seed, int n = 400000) {
    Rng rng(seed, 0, 0);
    double sum = 0, sum2 = 0;
    for (int s = 0; s < n; ++s) {
        const double f = 4 * kPi * d.shape(sampleUniformSphere(rng.uniform(), rng.uniform()));
        sum += f, sum2 += f * f;
    }
    const double mean = sum / n;
    return {mean, std::sqrt(std::max(0.0, sum2 / n - mean * mean) / (n - 1))};
}

template <class F>
void requireInputError(F&& f, const std::string& needle) {
    try {
        f();
        FAIL("expected InputError mentioning '" << needle << "'");
    } catch (const InputError& e) {
        INFO("message: " << e.what());
        CHECK(std::string(e.what()).find(needle) != std::string::npos);
    }
}

}  // namespace

TEST_CASE("Goniometric grid: a uniform grid is isotropic, flux 4 pi I", "[analytic]") {
    // int 1 dw = 4 pi for every mapping and interpolation; the latlong row weights must sum to
    // int_0^1 sin(pi v) dv = 2 / pi exactly for this.
    for (const SphereMapping m : {SphereMapping::EqualArea, SphereMapping::LatLong})
        for (const PixelInterpolation ip :
             {PixelInterpolation::Bilinear, PixelInterpolation::Nearest})
            for (const int n : {1, 2, 7, 16}) {
                const int h = m == SphereMapping::EqualArea ? n : n + 3;
                ImageIntensityDistribution d(gridOf(n, h, 2.5), m, ip, kIdentity);
                INFO("mapping " << int(m) << " interpolation " << int(ip) << " n " << n);
                CHECK(d.fluxPerIntensity_sr() == Approx(4 * kPi).epsilon(1e-13));
                CHECK(d.peakValue() == 2.5);
                for (const Vec3& dir : {Vec3(0, 0, 1), Vec3(0, 0, -1), normalize(Vec3(1, -2, 0.3)),
                                        Vec3(1, 0, 0), normalize(Vec3(-1, -1, -1))})
                    CHECK(d.shape(dir) == Approx(1.0).epsilon(1e-14));
            }
}

TEST_CASE("Goniometric grid: equal-area orientation follows pbrt-v4 in the given frame",
          "[analytic]") {
    // A 3 x 3 grid with distinct values; nearest lookup: the centre pixel is the axis (+Z), the
    // middle of the right column +X, the middle of the bottom row +Y, of the top row -Y.
    IntensityGrid g{3, 3, {1, 2, 3, 4, 5, 6, 7, 8, 9}};
    // A frame of the IES default: Z = [0, -1, 0], X = world x, Y = Z x X = world z.
    const GridFrame f{{1, 0, 0}, {0, 0, 1}, {0, -1, 0}};
    ImageIntensityDistribution d(g, SphereMapping::EqualArea, PixelInterpolation::Nearest, f);
    CHECK(d.relative({0, -1, 0}) == 5);  // centre: the axis
    CHECK(d.relative({1, 0, 0}) == 6);   // (1, 1/2): +X
    CHECK(d.relative({-1, 0, 0}) == 4);  // (0, 1/2): -X
    CHECK(d.relative({0, 0, 1}) == 8);   // (1/2, 1): +Y, the bottom row
    CHECK(d.relative({0, 0, -1}) == 2);  // (1/2, 0): -Y, the top row
    // Bilinear: exact at every pixel centre (their directions from the square map).
    ImageIntensityDistribution b(g, SphereMapping::EqualArea, PixelInterpolation::Bilinear, f);
    for (int j = 0; j < 3; ++j)
        for (int i = 0; i < 3; ++i) {
            const Vec3 l = equalAreaSquareToSphere({(i + 0.5) / 3, (j + 0.5) / 3});
            const Vec3 world = f.x * l.x + f.y * l.y + f.z * l.z;
            CHECK(b.relative(world) == Approx(g.at(i, j)).epsilon(1e-12));
            CHECK(b.shape(world) == Approx(g.at(i, j) / 9.0).epsilon(1e-12));
        }
    // A mirrored frame (Y reversed) swaps the top and bottom rows.
    const GridFrame mirror{{1, 0, 0}, {0, 0, -1}, {0, -1, 0}};
    ImageIntensityDistribution m(g, SphereMapping::EqualArea, PixelInterpolation::Nearest, mirror);
    CHECK(m.relative({0, 0, 1}) == 2);
    CHECK(m.relative({0, 0, -1}) == 8);
}

TEST_CASE("Goniometric grid: latlong orientation", "[analytic]") {
    // 4 columns x 2 rows: row 0 is the +Z hemisphere, row 1 the -Z one; column 0 starts at +X and
    // azimuth runs toward +Y.
    IntensityGrid g{4, 2, {1, 2, 3, 4, 5, 6, 7, 8}};
    ImageIntensityDistribution d(g, SphereMapping::LatLong, PixelInterpolation::Nearest, kIdentity);
    CHECK(d.relative(latLongDirection(0.125, 0.25)) == 1);
    CHECK(d.relative(latLongDirection(0.375, 0.25)) == 2);  // toward +Y
    CHECK(d.relative(normalize(Vec3(-0.2, 1, 0.5))) == 2);  // phi = 101 degrees
    CHECK(d.relative(normalize(Vec3(-1, -0.2, -0.5))) == 7);
    CHECK(d.relative(normalize(Vec3(0.3, -1, -0.1))) == 8);
    ImageIntensityDistribution b(g, SphereMapping::LatLong, PixelInterpolation::Bilinear,
                                 kIdentity);
    for (int j = 0; j < 2; ++j)
        for (int i = 0; i < 4; ++i)
            CHECK(b.relative(latLongDirection((i + 0.5) / 4, (j + 0.5) / 2)) ==
                  Approx(g.at(i, j)).epsilon(1e-12));
    // Azimuth repeats: halfway between column 3 and column 0 (phi = 0) is their mean.
    CHECK(b.relative(latLongDirection(0.0, 0.25)) == Approx(2.5).epsilon(1e-12));
}

TEST_CASE("Goniometric grid: a top-half-bright image has flux 2 pi I0", "[analytic]") {
    // LatLong, even height: rows above the equator 1, below 0. Nearest: the bright rows cover
    // theta in [0, pi/2] exactly, 2 pi sr. Bilinear: the ramp across the equator between the two
    // middle rows is point-symmetric about v = 1/2 and sin(pi v) is symmetric there, so it adds
    // exactly half of that band: 2 pi again.
    for (const PixelInterpolation ip : {PixelInterpolation::Nearest, PixelInterpolation::Bilinear})
        for (const int h : {2, 6, 32}) {
            IntensityGrid g = gridOf(8, h, 0.0);
            for (int j = 0; j < h / 2; ++j)
                for (int i = 0; i < 8; ++i) g.values[j * 8 + i] = 3.0;
            ImageIntensityDistribution d(g, SphereMapping::LatLong, ip, kIdentity);
            CHECK(d.fluxPerIntensity_sr() == Approx(2 * kPi).epsilon(1e-13));
            CHECK(d.shape(normalize(Vec3(0.3, 0.1, 0.9))) == Approx(1.0).epsilon(1e-14));
            CHECK(d.shape(normalize(Vec3(0.3, 0.1, -0.9))) == Approx(0.0).margin(1e-14));
        }
    // EqualArea, odd N = 2m + 1, pixels whose centres lie inside the diamond |a| + |b| < 1 (the
    // northern hemisphere) bright. Centres sit at a = 2s / N, b = 2t / N, s, t in [-m, m], and
    // are inside when |s| + |t| <= m: 2m^2 + 2m + 1 = (N^2 + 1) / 2 pixels of 4 pi / N^2 sr each,
    // so nearest lookup gives flux 2 pi (1 + 1 / N^2).
    for (const int n : {1, 3, 9, 31}) {
        const int m = (n - 1) / 2;
        IntensityGrid g = gridOf(n, n, 0.0);
        for (int j = 0; j < n; ++j)
            for (int i = 0; i < n; ++i)
                if (std::abs(i - m) + std::abs(j - m) <= m) g.values[j * n + i] = 1.0;
        ImageIntensityDistribution d(g, SphereMapping::EqualArea, PixelInterpolation::Nearest,
                                     kIdentity);
        INFO("N = " << n);
        CHECK(d.fluxPerIntensity_sr() == Approx(2 * kPi * (1 + 1.0 / (n * n))).epsilon(1e-13));
        CHECK(d.shape({0, 0, 1}) == 1.0);
        if (n > 1) CHECK(d.shape({0, 0, -1}) == 0.0);
    }
}

TEST_CASE("Goniometric grid: a cosine lobe has flux pi I0", "[analytic]") {
    // LatLong rows holding the mean of max(0, cos theta) over their band,
    // (sin^2 theta1 - sin^2 theta0) / (2 (cos theta0 - cos theta1)), with nearest lookup carry
    // exactly int cos dw over the hemisphere = pi.
    const int h = 18;
    IntensityGrid g = gridOf(5, h, 0.0);
    for (int j = 0; j < h / 2; ++j) {
        const double t0 = kPi * j / h, t1 = kPi * (j + 1) / h;
        const double mean = (std::sin(t1) * std::sin(t1) - std::sin(t0) * std::sin(t0)) /
                            (2 * (std::cos(t0) - std::cos(t1)));
        for (int i = 0; i < 5; ++i) g.values[j * 5 + i] = mean;
    }
    ImageIntensityDistribution d(g, SphereMapping::LatLong, PixelInterpolation::Nearest, kIdentity);
    CHECK(d.fluxPerIntensity_sr() * d.peakValue() == Approx(kPi).epsilon(1e-13));
    // Sampled lobes: pixel value cos(theta) at the pixel centre (0 below the equator). The
    // interpolants converge to the lobe at O(h^2) (both quadratures are midpoint/trapezoid
    // rules of a function with a kink on the equator): within 1e-4 at 256 pixels a side, and the
    // intensity at a direction between centres within 1e-4 of cos theta.
    const int n = 256;
    IntensityGrid ea = gridOf(n, n, 0.0), ll = gridOf(n, n, 0.0);
    for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i) {
            const Vec3 c = equalAreaSquareToSphere({(i + 0.5) / n, (j + 0.5) / n});
            ea.values[j * n + i] = std::max(0.0, c.z);
            ll.values[j * n + i] = std::max(0.0, std::cos(kPi * (j + 0.5) / n));
        }
    for (const PixelInterpolation ip :
         {PixelInterpolation::Nearest, PixelInterpolation::Bilinear}) {
        ImageIntensityDistribution e(ea, SphereMapping::EqualArea, ip, kIdentity);
        ImageIntensityDistribution l(ll, SphereMapping::LatLong, ip, kIdentity);
        INFO("interpolation " << int(ip));
        CHECK(e.fluxPerIntensity_sr() * e.peakValue() == Approx(kPi).epsilon(1e-4));
        CHECK(l.fluxPerIntensity_sr() * l.peakValue() == Approx(kPi).epsilon(1e-4));
        if (ip == PixelInterpolation::Bilinear) {
            const Vec3 dir = normalize(Vec3(0.31, -0.52, 0.6));
            CHECK(e.relative(dir) == Approx(dir.z).epsilon(1e-4));
            CHECK(l.relative(dir) == Approx(dir.z).epsilon(1e-4));
        }
    }
}

TEST_CASE("Goniometric grid: each flux quadrature equals a Monte Carlo integral of shape",
          "[statistical]") {
    // Random grids (small, so the edge and pole rules carry weight), an arbitrary rotated frame;
    // 8 estimates, each within 4 sigma (two-sided 6e-5 each).
    Rng rng(13, 1, 0);
    const Vec3 z = normalize(Vec3(0.2, -1, 0.4));
    const Frame fr = Frame::fromNormal(z);
    const GridFrame frame{fr.s, fr.t, fr.n};
    uint64_t seed = 100;
    for (const SphereMapping m : {SphereMapping::EqualArea, SphereMapping::LatLong})
        for (const PixelInterpolation ip :
             {PixelInterpolation::Bilinear, PixelInterpolation::Nearest})
            for (const int n : {2, 5}) {
                IntensityGrid g = gridOf(n, m == SphereMapping::EqualArea ? n : n + 1, 0.0);
                for (double& v : g.values) v = rng.uniform();
                ImageIntensityDistribution d(g, m, ip, frame);
                const Estimate e = monteCarloFlux_sr(d, ++seed);
                INFO("mapping " << int(m) << " interpolation " << int(ip) << " n " << n << ": "
                                << d.fluxPerIntensity_sr() << " vs " << e.mean << " +- "
                                << e.sigma);
                CHECK(std::abs(d.fluxPerIntensity_sr() - e.mean) < 4 * e.sigma);
            }
}

TEST_CASE("Goniometric grid: bad grids are InputErrors", "[analytic]") {
    requireInputError(
        [] {
            ImageIntensityDistribution(gridOf(4, 3, 1.0), SphereMapping::EqualArea,
                                       PixelInterpolation::Bilinear, kIdentity);
        },
        "must be square");
    requireInputError(
        [] {
            IntensityGrid g = gridOf(2, 2, 1.0);
            g.values[3] = -0.5;
            ImageIntensityDistribution(g, SphereMapping::EqualArea, PixelInterpolation::Bilinear,
                                       kIdentity);
        },
        "pixel (1, 1)");
    requireInputError(
        [] {
            IntensityGrid g = gridOf(2, 2, 1.0);
            g.values[1] = std::nan("");
            ImageIntensityDistribution(g, SphereMapping::LatLong, PixelInterpolation::Bilinear,
                                       kIdentity);
        },
        "finite");
    requireInputError(
        [] {
            ImageIntensityDistribution(gridOf(2, 2, 0.0), SphereMapping::LatLong,
                                       PixelInterpolation::Nearest, kIdentity);
        },
        "zero everywhere");
    requireInputError(
        [] {
            ImageIntensityDistribution(gridOf(0, 0, 0.0), SphereMapping::LatLong,
                                       PixelInterpolation::Nearest, kIdentity);
        },
        "no pixels");
    requireInputError(
        [] {
            ImageIntensityDistribution(gridOf(2, 2, 1.0), SphereMapping::LatLong,
                                       PixelInterpolation::Nearest,
                                       GridFrame{{1, 0, 0}, {1, 0, 0}, {0, 0, 1}});
        },
        "orthonormal");
}

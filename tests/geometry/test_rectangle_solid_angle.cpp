// Solid-angle sampling of rectangles (Urena, Fajardo and King 2013): Omega against closed forms,
// samples on the shape with pdf = pdfSolidAngle = 1 / Omega, the pdf integrating to 1 over the
// rectangle's directions, chi-square uniformity in solid angle (SphericalRectangle's map in every
// view, and the rectangle's own choice of strategy: uniform in solid angle or, for
// LightSampling::Economical when small seen from ref, in area), the deterministic fallback to area
// sampling, and the variance it removes under a close, large panel; and LightSampling::Product
// (area with the receiver-weighted bilinear density) against the test's own cell integrals.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <vector>

#include "geometry/sampling.h"
#include "geometry/shape.h"
#include "geometry/spherical_rectangle.h"
#include "test_util.h"

using namespace candela;
using candela::test::Rng;
using candela::test::Stats;

namespace {

// The receiving normal the shapes' sampling takes: only LightSampling::Product reads it.
const Vec3 kAnyNormal(0, 0, 1);

// A rectangle origin + s u + t v (u perpendicular to v) and a reference point, in the
// rectangle's frame: x along u, y along v, h > 0 the distance of ref from the plane.
struct View {
    Vec3 origin, u, v, ref;
    double x0 = 0, y0 = 0, lx = 0, ly = 0, h = 0;
    View(const Vec3& o, const Vec3& eu, const Vec3& ev, const Vec3& r)
        : origin(o), u(eu), v(ev), ref(r) {
        lx = length(u);
        ly = length(v);
        const Vec3 d = o - r;
        x0 = dot(d, u) / lx;
        y0 = dot(d, v) / ly;
        h = std::abs(dot(d, normalize(cross(u, v))));
    }
    Vec3 point(double s, double t) const { return origin + u * s + v * t; }
};

// Signed solid angle of the rectangle [0, x] x [0, y] at height h with ref above the corner
// (0, 0): atan(x y / (h sqrt(x^2 + y^2 + h^2))) (the on-axis formula for one quadrant, or
// Van Oosterom and Strackee 1983 applied to its two triangles). Inclusion-exclusion gives any
// axis-aligned rectangle.
double cornerOmega(double x, double y, double h) {
    return std::atan(x * y / (h * std::sqrt(x * x + y * y + h * h)));
}
double omegaClosedForm(double xa, double xb, double ya, double yb, double h) {
    return cornerOmega(xb, yb, h) - cornerOmega(xa, yb, h) - cornerOmega(xb, ya, h) +
           cornerOmega(xa, ya, h);
}
// Solid angle of the parameter cell [s0, s1] x [t0, t1] of the view's rectangle.
double cellOmega(const View& w, double s0, double s1, double t0, double t1) {
    return omegaClosedForm(w.x0 + s0 * w.lx, w.x0 + s1 * w.lx, w.y0 + t0 * w.ly, w.y0 + t1 * w.ly,
                           w.h);
}

// The views the statistical tests run: close and large, grazing, far, behind, tilted, very close.
std::vector<std::pair<const char*, View>> views() {
    const Vec3 tu = normalize(Vec3(1, 2, -0.5)), tv = normalize(cross(tu, Vec3(0.3, -1, 2)));
    return {
        {"panel 2 x 1 m, sensor 0.2 m below its centre",
         View({-1, 0.2, -0.5}, {2, 0, 0}, {0, 0, 1}, {0, 0, 0})},
        {"sensor off to the side, 0.05 m below the plane (grazing)",
         View({-1, 0.2, -0.5}, {2, 0, 0}, {0, 0, 1}, {2.5, 0.15, 0.3})},
        {"behind the panel, off-axis",
         View({-1, 0.2, -0.5}, {2, 0, 0}, {0, 0, 1}, {0.7, 0.9, 0.8})},
        {"2 x 1 m panel 1 km away", View({1000, -1, -0.5}, {0, 2, 0}, {0, 0, 1}, {0, 0, 0})},
        {"tilted, far from the world origin",
         View(Vec3(5e4, -3e4, 2e4), tu * 0.7, tv * 1.9, Vec3(5e4 + 0.3, -3e4 + 0.4, 2e4 + 0.9))},
        {"1 mm below the centre", View({-1, 0.2, -0.5}, {2, 0, 0}, {0, 0, 1}, {0.1, 0.199, 0.05})},
        {"4 m away, 1 cm below the plane (Omega ~ 1e-4 sr)",
         View({-1, 0.2, -0.5}, {2, 0, 0}, {0, 0, 1}, {5, 0.19, 0})},
    };
}

std::unique_ptr<Shape> shapeOf(const View& w) { return makeRectangle(w.origin, w.u, w.v); }
SphericalRectangle sphericalOf(const View& w) {
    return SphericalRectangle(w.ref, w.origin, w.u / w.lx, w.lx, w.v / w.ly, w.ly);
}
// The documented choice of Rectangle::sampleSolidAngle: area sampling when Omega is below 1e-6 sr,
// and for LightSampling::Economical also when the half-diagonal is below half ref's distance from
// the plane.
bool areaSampled(const View& w, LightSampling how) {
    return (how == LightSampling::Economical && 0.5 * std::hypot(w.lx, w.ly) < 0.5 * w.h) ||
           cellOmega(w, 0, 1, 0, 1) < 1e-6;
}

// Ray from ref along w against the parallelogram: the hit's parameters, or false.
bool hitRectangle(const View& v, const Vec3& w, Vec3* p) {
    const Vec3 n = cross(v.u, v.v);
    const double denom = dot(w, n);
    if (denom == 0) return false;
    const double t = dot(v.origin - v.ref, n) / denom;
    if (!(t > 0)) return false;
    *p = v.ref + w * t;
    const Vec3 q = *p - v.origin;
    const double s = dot(q, v.u) / dot(v.u, v.u), r = dot(q, v.v) / dot(v.v, v.v);
    return s >= 0 && s <= 1 && r >= 0 && r <= 1;
}

}  // namespace

TEST_CASE("rectangle solid angle: Omega equals the closed forms", "[analytic]") {
    SECTION("on axis: Omega = 4 asin(a b / sqrt((a^2 + 4 d^2)(b^2 + 4 d^2)))") {
        // a x b full sides at distance d; from both sides of the plane.
        struct Case {
            double a, b, d;
        };
        for (const Case c : {Case{2, 1, 0.2}, Case{1, 1, 1}, Case{0.5, 3, 1e-3}, Case{2, 1, 1000},
                             Case{1e-3, 2e-3, 0.01}, Case{100, 50, 0.5}}) {
            const double omega =
                4 * std::asin(c.a * c.b /
                              std::sqrt((c.a * c.a + 4 * c.d * c.d) * (c.b * c.b + 4 * c.d * c.d)));
            for (double side : {1.0, -1.0}) {
                const Vec3 ref(0, 0, side * c.d);
                INFO("a " << c.a << " b " << c.b << " d " << c.d << " side " << side);
                const SphericalRectangle sr(ref, {-c.a / 2, -c.b / 2, 0}, {1, 0, 0}, c.a, {0, 1, 0},
                                            c.b);
                REQUIRE(sr.valid());
                CHECK(sr.solidAngle_sr() == Approx(omega).epsilon(1e-9));
            }
        }
    }
    SECTION("off axis and tilted: inclusion-exclusion of corner solid angles") {
        for (const auto& [name, w] : views()) {
            const double omega = cellOmega(w, 0, 1, 0, 1);
            INFO(name);
            CHECK(sphericalOf(w).solidAngle_sr() == Approx(omega).epsilon(1e-8));
            if (!areaSampled(w, LightSampling::SolidAngle)) {  // and it is the rectangle's pdf
                auto rect = shapeOf(w);
                CHECK(1 / rect->sampleSolidAngle(w.ref, kAnyNormal, 0.5, 0.5,
                                                 LightSampling::SolidAngle)
                              .pdf ==
                      Approx(omega).epsilon(1e-8));
            }
        }
    }
    SECTION("tiny solid angles keep their relative digits") {
        // A 1 mm square 1 km away on its axis: Omega = 1e-12 sr (on-axis formula above).
        const double a = 1e-3, d = 1000;
        const double omega = 4 * std::asin(a * a / ((a * a + 4 * d * d)));
        const SphericalRectangle sr({0, 0, d}, {-a / 2, -a / 2, 0}, {1, 0, 0}, a, {0, 1, 0}, a);
        CHECK(sr.solidAngle_sr() == Approx(omega).epsilon(1e-12));
    }
}

TEST_CASE("rectangle solid angle: samples lie on the rectangle with pdf = pdfSolidAngle",
          "[analytic]") {
    auto all = views();
    // Grazing, 1 mm above the plane, Omega ~ 1e-5 sr (just above the area-sampling threshold).
    all.push_back({"4 m away, 1 mm below the plane",
                   View({-1, 0.2, -0.5}, {2, 0, 0}, {0, 0, 1}, {5, 0.199, 0})});
    Rng rng(5);
    for (const auto& [name, w] : all) {
        auto rect = shapeOf(w);
        const double size = std::max(w.lx, w.ly);
        const Vec3 n = normalize(cross(w.u, w.v));
        for (int i = 0; i < 20000; ++i) {
            const double u1 = rng.uniform(), u2 = rng.uniform();
            const ShapeSample s =
                rect->sampleSolidAngle(w.ref, kAnyNormal, u1, u2, LightSampling::SolidAngle);
            INFO(name << ", u = (" << u1 << ", " << u2 << ")");
            REQUIRE(std::isfinite(s.pdf));
            REQUIRE(s.pdf > 0);
            const Vec3 q = s.point - w.origin;
            REQUIRE(std::abs(dot(q, n)) <= 1e-12 * (size + maxAbsComponent(w.origin)));
            const double sp = dot(q, w.u) / (w.lx * w.lx), tp = dot(q, w.v) / (w.ly * w.ly);
            REQUIRE((sp >= -1e-9 && sp <= 1 + 1e-9 && tp >= -1e-9 && tp <= 1 + 1e-9));
            REQUIRE(rect->pdfSolidAngle(w.ref, kAnyNormal, s.point, s.normal,
                                        LightSampling::SolidAngle) == s.pdf);
        }
    }
}

TEST_CASE("rectangle solid angle: the pdf integrates to 1 over the rectangle's directions",
          "[statistical]") {
    // int pdfSolidAngle(ref, kAnyNormal, hit(w)) dw over the directions that hit the rectangle,
    // estimated with directions from a defensive mixture independent of the sampler under test:
    // half uniform in the cone bounding the rectangle (or the whole sphere when ref is close), half
    // toward points uniform by area on the rectangle grown by 20% (pdf d^2 / (cos A)); weight
    // 1 / mixture pdf (balance heuristic). Checked against 4 standard errors, error below 2%.
    const int n = 400000;
    uint64_t seed = 200;
    for (const auto& [name, w] : views()) {
        auto rect = shapeOf(w);
        const Vec3 normal = normalize(cross(w.u, w.v));
        const Vec3 centre = w.point(0.5, 0.5);
        const double dist = length(centre - w.ref), radius = 0.5 * std::hypot(w.lx, w.ly) * 1.01;
        const bool cone = dist > 2 * radius;
        const double cos_max = cone ? std::sqrt(1 - radius * radius / (dist * dist)) : -1;
        const Frame frame = Frame::fromNormal((centre - w.ref) / dist);
        const View big(w.point(-0.1, -0.1), w.u * 1.2, w.v * 1.2, w.ref);
        const double big_area = 1.44 * w.lx * w.ly;
        auto areaDirPdf = [&](const Vec3& dir) {
            Vec3 p;
            if (!hitRectangle(big, dir, &p)) return 0.0;
            const Vec3 d = p - w.ref;
            return lengthSquared(d) / (std::abs(dot(normal, d)) / length(d)) / big_area;
        };
        Rng rng(seed++);
        Stats s;
        for (int i = 0; i < n; ++i) {
            const double pick = rng.uniform(), u1 = rng.uniform(), u2 = rng.uniform();
            const Vec3 dir = pick < 0.5 ? frame.toWorld(sampleUniformCone(u1, u2, cos_max))
                                        : normalize(big.point(u1, u2) - w.ref);
            const bool in_cone = dot(dir, frame.toWorld({0, 0, 1})) >= cos_max;
            const double mix =
                0.5 * (in_cone ? uniformConePdf(cos_max) : 0.0) + 0.5 * areaDirPdf(dir);
            Vec3 p;
            const bool hit = hitRectangle(w, dir, &p);
            s.add(hit && mix > 0 ? rect->pdfSolidAngle(w.ref, kAnyNormal, p, normal,
                                                       LightSampling::SolidAngle) /
                                       mix
                                 : 0.0);
        }
        INFO(name << ": integral " << s.mean() << " +- " << s.stderr_());
        if (std::getenv("CANDELA_TEST_VERBOSE")) {
            std::printf("%s: integral %.5f +- %.5f\n", name, s.mean(), s.stderr_());
        }
        CHECK(std::abs(s.mean() - 1) < 4 * s.stderr_());
        CHECK(s.stderr_() < 0.02);
    }
}

namespace {

// Pearson's chi-square of samples (s, t) in [0,1]^2 binned on a 12 x 12 grid of the rectangle's
// parameters against expected cell probabilities; cells expected to hold fewer than 5 samples
// are pooled into one bin.
template <class SampleParams>
candela::test::ChiSquare chiSquareOnGrid(const std::vector<double>& expected, int grid, int n,
                                         SampleParams sample) {
    std::vector<double> counts(grid * grid, 0);
    for (int k = 0; k < n; ++k) {
        double sp = 0, tp = 0;
        sample(&sp, &tp);
        const int i = std::clamp(int(sp * grid), 0, grid - 1);
        const int j = std::clamp(int(tp * grid), 0, grid - 1);
        counts[i * grid + j] += 1;
    }
    std::vector<double> obs, exp_p;
    double pooled_obs = 0, pooled_p = 0;
    for (size_t b = 0; b < counts.size(); ++b) {
        if (expected[b] * n < 5) {
            pooled_obs += counts[b];
            pooled_p += expected[b];
        } else {
            obs.push_back(counts[b]);
            exp_p.push_back(expected[b]);
        }
    }
    if (pooled_p * n >= 5) {
        obs.push_back(pooled_obs);
        exp_p.push_back(pooled_p);
    } else if (!obs.empty()) {
        // Too little to stand alone: fold into the last bin so the probabilities sum to 1.
        obs.back() += pooled_obs;
        exp_p.back() += pooled_p;
    }
    REQUIRE(obs.size() >= 4);
    return candela::test::chiSquare(obs, exp_p, n);
}

// The expected fraction of each grid cell: its own solid angle over Omega (corner closed form,
// cross-checked by quadrature below), or its area fraction 1 / grid^2.
std::vector<double> cellProbabilities(const View& w, int grid, bool by_area) {
    const double omega = cellOmega(w, 0, 1, 0, 1);
    std::vector<double> expected(grid * grid, 0);
    for (int i = 0; i < grid; ++i)
        for (int j = 0; j < grid; ++j)
            expected[i * grid + j] = by_area ? 1.0 / (grid * grid)
                                             : cellOmega(w, double(i) / grid, double(i + 1) / grid,
                                                         double(j) / grid, double(j + 1) / grid) /
                                                   omega;
    return expected;
}

}  // namespace

TEST_CASE("rectangle solid angle: samples are uniform in solid angle (chi-square)",
          "[statistical]") {
    // SphericalRectangle's map in every view, far and tiny ones included.
    const int grid = 12, n = 240000;
    uint64_t seed = 300;
    for (const auto& [name, w] : views()) {
        const SphericalRectangle sr = sphericalOf(w);
        REQUIRE(sr.valid());
        Rng rng(seed++);
        const candela::test::ChiSquare chi = chiSquareOnGrid(
            cellProbabilities(w, grid, false), grid, n,
            [&](double* s, double* t) { sr.sample(rng.uniform(), rng.uniform(), s, t); });
        INFO(name << ": chi2 " << chi.statistic << " dof " << chi.dof << " p " << chi.p_value);
        if (std::getenv("CANDELA_TEST_VERBOSE")) {
            std::printf("%s: chi2 %.1f dof %d p %.3f\n", name, chi.statistic, chi.dof, chi.p_value);
        }
        CHECK(chi.p_value > 1e-3);
    }
}

TEST_CASE("rectangle solid angle: the rectangle's samples follow its own strategy (chi-square)",
          "[statistical]") {
    // Rectangle::sampleSolidAngle: uniform in solid angle, or (Economical) uniform by area where
    // the rectangle is small seen from ref; the views include both, and the two views on either
    // side of the switch (R / h just below and just above 0.5), each with both strategies.
    auto all = views();
    all.push_back({"1 x 1 m square, R / h = 0.471",
                   View({-0.5, -0.5, 0}, {1, 0, 0}, {0, 1, 0}, {0.3, -0.2, 1.5})});
    all.push_back({"1 x 1 m square, R / h = 0.544",
                   View({-0.5, -0.5, 0}, {1, 0, 0}, {0, 1, 0}, {0.3, -0.2, 1.3})});
    const int grid = 12, n = 240000;
    uint64_t seed = 400;
    int by_area = 0, cases = 0;
    for (const auto& [name, w] : all)
        for (const LightSampling how : {LightSampling::SolidAngle, LightSampling::Economical}) {
            auto rect = shapeOf(w);
            const bool area = areaSampled(w, how);
            by_area += area;
            ++cases;
            Rng rng(seed++);
            const candela::test::ChiSquare chi = chiSquareOnGrid(
                cellProbabilities(w, grid, area), grid, n, [&](double* s, double* t) {
                    const ShapeSample ss = rect->sampleSolidAngle(w.ref, kAnyNormal, rng.uniform(),
                                                                  rng.uniform(), how);
                    const Vec3 q = ss.point - w.origin;
                    *s = dot(q, w.u) / (w.lx * w.lx);
                    *t = dot(q, w.v) / (w.ly * w.ly);
                });
            INFO(name << (area ? " (area)" : " (solid angle)") << ": chi2 " << chi.statistic
                      << " dof " << chi.dof << " p " << chi.p_value);
            if (std::getenv("CANDELA_TEST_VERBOSE")) {
                std::printf("%s, %s: chi2 %.1f dof %d p %.3f\n", name,
                            area ? "area" : "solid angle", chi.statistic, chi.dof, chi.p_value);
            }
            CHECK(chi.p_value > 1e-3);
        }
    CHECK(by_area >= 2);  // both strategies were exercised
    CHECK(by_area <= cases - 2);
}

TEST_CASE("rectangle Product: samples follow the bilinear density of the corner weights",
          "[statistical]") {
    // LightSampling::Product where the half-diagonal is below half the distance from the plane:
    // by area with density 4 b(s, t) / sum(w) on the rectangle's parameters, b the bilinear
    // interpolation of the corner weights w = max(0.01, cos_r) cos_l / d^2 (cos_r about the
    // receiving normal; |cos_r| for ProductTwoSided, receivers that take light from both sides).
    // The test writes w and the cells' integrals of b out on its own, runs a chi-square test of the
    // samples over a 12 x 12 grid, and checks each sample's pdf per sr against b, d^2 / cos_l and
    // pdfSolidAngle. Receivers facing the light, tilted 60 degrees, nearly edge-on (two corners
    // below the horizon: the 0.01 floor), facing away (every corner floored), and behind the
    // rectangle (a two-sided light seen from its back); the unit square and a rotated 0.3 x 1.7 m
    // rectangle, where s and t have different lengths. Two-sided: the edge-on receiver (its corners
    // on both sides) and the one facing away (|cos_r| at every corner, none floored).
    struct Case {
        const char* name;
        Vec3 origin, edge_u, edge_v, ref, normal;
        bool two_sided = false;
    };
    const Vec3 o(-0.5, -0.5, 0), eu(1, 0, 0), ev(0, 1, 0);  // the unit square, normal +z
    const Vec3 ru = normalize(Vec3(1, 2, -0.5)) * 0.3;
    const Vec3 rv = normalize(cross(ru, Vec3(0.3, -1, 2))) * 1.7;
    const Vec3 rn = normalize(cross(ru, rv)), rc = Vec3(2, 1, 3) + (ru + rv) * 0.5;
    const Case cases[] = {
        {"square, facing it, R / h = 0.471", o, eu, ev, {0.3, -0.2, 1.5}, {0, 0, -1}},
        {"square, tilted 60 degrees, off-axis",
         o,
         eu,
         ev,
         {1.2, 0.4, 2.0},
         normalize(Vec3(-std::sqrt(3.0), 0, -1))},
        {"square, nearly edge-on: corners below the horizon",
         o,
         eu,
         ev,
         {0.1, 0.2, 1.6},
         normalize(Vec3(1, 0, -0.1))},
        {"square, facing away: every corner floored", o, eu, ev, {0.2, 0.1, 1.7}, {0, 0, 1}},
        {"square seen from behind (a two-sided light)",
         o,
         eu,
         ev,
         {-0.3, 0.2, -1.6},
         normalize(Vec3(0.2, 0, 1))},
        {"rotated 0.3 x 1.7 m, tilted receiver", Vec3(2, 1, 3), ru, rv, rc + rn * 2.1 + ru * 0.4,
         normalize(-rn + rv * 0.5)},
        {"two-sided, square nearly edge-on",
         o,
         eu,
         ev,
         {0.1, 0.2, 1.6},
         normalize(Vec3(1, 0, -0.1)),
         true},
        {"two-sided, square facing away", o, eu, ev, {0.2, 0.1, 1.7}, {0, 0, 1}, true},
    };
    const int grid = 12, n = 240000;
    uint64_t seed = 500;
    for (const Case& c : cases) {
        auto rect = makeRectangle(c.origin, c.edge_u, c.edge_v);
        const Vec3 light_normal = normalize(cross(c.edge_u, c.edge_v));
        double w[4];
        const Vec3 corners[4] = {c.origin, c.origin + c.edge_u, c.origin + c.edge_v,
                                 c.origin + c.edge_u + c.edge_v};
        for (int i = 0; i < 4; ++i) {
            const Vec3 d = corners[i] - c.ref;
            const double r = length(d);
            const double cos_r = dot(c.normal, d) / r;
            w[i] = std::max(0.01, c.two_sided ? std::abs(cos_r) : cos_r) *
                   std::abs(dot(light_normal, d)) / (r * r * r);
        }
        const double sum_w = w[0] + w[1] + w[2] + w[3];
        const double area = length(c.edge_u) * length(c.edge_v);
        auto bilinear = [&](double s, double t) {
            return 4 *
                   ((1 - s) * (1 - t) * w[0] + s * (1 - t) * w[1] + (1 - s) * t * w[2] +
                    s * t * w[3]) /
                   sum_w;
        };
        const LightSampling how =
            c.two_sided ? LightSampling::ProductTwoSided : LightSampling::Product;
        const std::vector<double> expected = candela::test::bilinearCellProbabilities(w, grid);
        Rng rng(seed++);
        double worst_pdf = 0;
        const candela::test::ChiSquare chi =
            chiSquareOnGrid(expected, grid, n, [&](double* sp, double* tp) {
                const ShapeSample ss =
                    rect->sampleSolidAngle(c.ref, c.normal, rng.uniform(), rng.uniform(), how);
                const Vec3 q = ss.point - c.origin;
                *sp = dot(q, c.edge_u) / dot(c.edge_u, c.edge_u);
                *tp = dot(q, c.edge_v) / dot(c.edge_v, c.edge_v);
                const Vec3 d = ss.point - c.ref;
                const double d2 = dot(d, d);
                const double pdf_sr = bilinear(*sp, *tp) / area * d2 /
                                      (std::abs(dot(light_normal, d)) / std::sqrt(d2));
                worst_pdf = std::max(worst_pdf, std::abs(ss.pdf - pdf_sr) / pdf_sr);
                const double again = rect->pdfSolidAngle(c.ref, c.normal, ss.point, ss.normal, how);
                worst_pdf = std::max(worst_pdf, std::abs(again - pdf_sr) / pdf_sr);
            });
        INFO(c.name << ": chi2 " << chi.statistic << " dof " << chi.dof << " p " << chi.p_value
                    << ", worst pdf error " << worst_pdf);
        CHECK(chi.p_value > 1e-3);
        CHECK(worst_pdf < 1e-9);
    }
    const Vec3 ref(0.3, -0.2, 1.3);
    auto rect = makeRectangle(o, eu, ev);
    {  // Not small seen from ref (R / h = 0.544): uniform in solid angle.
        const double omega = omegaClosedForm(-0.8, 0.2, -0.3, 0.7, 1.3);
        const ShapeSample ss =
            rect->sampleSolidAngle(ref, {0, 0, -1}, 0.3, 0.8, LightSampling::Product);
        CHECK(ss.pdf == Approx(1 / omega).epsilon(1e-9));
        CHECK(rect->pdfSolidAngle(ref, {0, 0, -1}, {0.1, 0.1, 0}, {0, 0, 1},
                                  LightSampling::Product) == Approx(1 / omega).epsilon(1e-9));
    }
}

TEST_CASE("rectangle solid angle: the corner closed form agrees with quadrature", "[analytic]") {
    // Omega = int |z0| / r^3 dA over the rectangle (the area-to-solid-angle Jacobian), by the
    // midpoint rule on 800 x 400 cells; the panel 0.2 m above the sensor.
    const View w({-1, 0.2, -0.5}, {2, 0, 0}, {0, 0, 1}, {0.3, 0, 0.1});
    const int nu = 800, nv = 400;
    double sum = 0;
    for (int i = 0; i < nu; ++i)
        for (int j = 0; j < nv; ++j) {
            const Vec3 d = w.point((i + 0.5) / nu, (j + 0.5) / nv) - w.ref;
            const double r = length(d);
            sum += w.h / (r * r * r);
        }
    sum *= (w.lx / nu) * (w.ly / nv);
    CHECK(sum == Approx(cellOmega(w, 0, 1, 0, 1)).epsilon(1e-4));
}

TEST_CASE("rectangle solid angle: the strategy is chosen from ref and the shape only",
          "[analytic]") {
    auto rect = makeRectangle({0, 0, 0}, {1, 0, 0}, {0, 1, 0});
    SECTION("ref in the plane: area sampling, pdf 0 (edge-on)") {
        const ShapeSample s =
            rect->sampleSolidAngle({3, 0.5, 0}, kAnyNormal, 0.2, 0.9, LightSampling::SolidAngle);
        CHECK(s.pdf == 0.0);
        CHECK(rect->pdfSolidAngle({3, 0.5, 0}, kAnyNormal, {0.5, 0.5, 0}, {0, 0, 1},
                                  LightSampling::SolidAngle) == 0.0);
    }
    SECTION("Economical, small seen from ref (half-diagonal < h / 2): area, d^2 / (cos A)") {
        // The unit square's half-diagonal is 0.7071: h = 1.5 is below the switch, 1.3 above.
        const LightSampling economical = LightSampling::Economical;
        const Vec3 below(0.3, 0.6, 1.5), above(0.3, 0.6, 1.3);
        const ShapeSample s = rect->sampleSolidAngle(below, kAnyNormal, 0.25, 0.75, economical);
        const Vec3 d = s.point - below;
        const double area_pdf = lengthSquared(d) / (std::abs(d.z) / length(d));
        CHECK(s.pdf == Approx(area_pdf).epsilon(1e-12));
        CHECK(rect->pdfSolidAngle(below, kAnyNormal, s.point, s.normal, economical) ==
              Approx(s.pdf).epsilon(1e-12));
        CHECK(s.point.x == Approx(0.25));  // the area map: origin + u1 edge_u + u2 edge_v
        // Omega of [0,1]^2 at height h from above the point (x, y): inclusion-exclusion.
        auto omegaAt = [](double h) {
            return cornerOmega(0.7, 0.4, h) + cornerOmega(0.3, 0.4, h) + cornerOmega(0.7, 0.6, h) +
                   cornerOmega(0.3, 0.6, h);
        };
        CHECK(1 / rect->sampleSolidAngle(above, kAnyNormal, 0.25, 0.75, economical).pdf ==
              Approx(omegaAt(1.3)).epsilon(1e-9));
        CHECK(1 / rect->pdfSolidAngle(above, kAnyNormal, {0.5, 0.5, 0}, {0, 0, 1}, economical) ==
              Approx(omegaAt(1.3)).epsilon(1e-9));
        // SolidAngle keeps the solid angle however small: R / h = 0.07 here.
        const Vec3 far(0.3, 0.6, 10);
        CHECK(1 / rect->sampleSolidAngle(far, kAnyNormal, 0.25, 0.75, LightSampling::SolidAngle)
                      .pdf ==
              Approx(omegaAt(10)).epsilon(1e-9));
        CHECK(1 / rect->pdfSolidAngle(far, kAnyNormal, {0.5, 0.5, 0}, {0, 0, 1},
                                      LightSampling::SolidAngle) ==
              Approx(omegaAt(10)).epsilon(1e-9));
        CHECK(1 / rect->sampleSolidAngle(below, kAnyNormal, 0.25, 0.75, LightSampling::SolidAngle)
                      .pdf ==
              Approx(omegaAt(1.5)).epsilon(1e-9));
    }
    SECTION("Omega below 1e-6 sr though not small by R / h (grazing, 1 km away): area sampling") {
        const Vec3 ref(1000, 0.5, 1e-3);  // h = 1 mm: R / h = 707, Omega ~ 1e-15 sr
        const ShapeSample s =
            rect->sampleSolidAngle(ref, kAnyNormal, 0.5, 0.5, LightSampling::SolidAngle);
        const Vec3 d = s.point - ref;
        CHECK(s.pdf == Approx(lengthSquared(d) / (std::abs(d.z) / length(d))).epsilon(1e-9));
        CHECK(rect->pdfSolidAngle(ref, kAnyNormal, s.point, s.normal, LightSampling::SolidAngle) ==
              s.pdf);
    }
    SECTION("tiny solid angle (a 1 mm square 10 m away): area sampling, pdf d^2 / (cos A)") {
        auto tiny = makeRectangle({0, 0, 0}, {1e-3, 0, 0}, {0, 1e-3, 0});
        const Vec3 ref(3, 4, 8);
        const ShapeSample s =
            tiny->sampleSolidAngle(ref, kAnyNormal, 0.25, 0.75, LightSampling::SolidAngle);
        const Vec3 d = s.point - ref;
        const double area_pdf = lengthSquared(d) / (std::abs(d.z) / length(d)) / 1e-6;
        CHECK(s.pdf == Approx(area_pdf).epsilon(1e-12));
        CHECK(tiny->pdfSolidAngle(ref, kAnyNormal, s.point, s.normal, LightSampling::SolidAngle) ==
              Approx(s.pdf).epsilon(1e-12));
        CHECK(s.point.x == Approx(0.25e-3));  // the area map: origin + u1 edge_u + u2 edge_v
    }
    SECTION("a skewed parallelogram keeps area sampling") {
        auto skew = makeRectangle({0, 0, 0}, {2, 0, 0}, {1, 3, 0});
        const Vec3 ref(0.5, 0.5, 0.3);
        const ShapeSample s =
            skew->sampleSolidAngle(ref, kAnyNormal, 0.4, 0.6, LightSampling::SolidAngle);
        CHECK(s.point.x == Approx(0.8 + 0.6));
        const Vec3 d = s.point - ref;
        CHECK(s.pdf == Approx(lengthSquared(d) / (std::abs(d.z) / length(d)) / 6).epsilon(1e-12));
    }
    SECTION("the same ref always gives the same pdf, for every point") {
        const Vec3 ref(0.2, 0.7, -0.4);
        const double pdf = rect->pdfSolidAngle(ref, kAnyNormal, {0.1, 0.1, 0}, {0, 0, 1},
                                               LightSampling::SolidAngle);
        CHECK(rect->pdfSolidAngle(ref, kAnyNormal, {0.9, 0.3, 0}, {0, 0, 1},
                                  LightSampling::SolidAngle) == pdf);
        CHECK(rect->sampleSolidAngle(ref, kAnyNormal, 0.01, 0.99, LightSampling::SolidAngle).pdf ==
              pdf);
    }
}

TEST_CASE("rectangle solid angle: lower noise under a close, large panel", "[statistical]") {
    // Illuminance under a Lambertian 2 m x 1 m panel of radiance L, 0.2 m above a sensor facing
    // it, by light sampling alone: E = L int cos dw = sum L cos / pdf. Closed form (view factor
    // from a point below a corner of an a x b rectangle at height h, four quadrants):
    //   E / L = 4 * 0.5 [A / sqrt(1+A^2) atan(B / sqrt(1+A^2)) + B / sqrt(1+B^2) atan(A / ...)]
    // with A = a / h, B = b / h for a = 1, b = 0.5 (Howell's catalogue, configuration B-3).
    const double L = 1.0, h = 0.2;
    auto quadrant = [&](double a, double b) {
        const double A = a / h, B = b / h;
        return 0.5 * (A / std::sqrt(1 + A * A) * std::atan(B / std::sqrt(1 + A * A)) +
                      B / std::sqrt(1 + B * B) * std::atan(A / std::sqrt(1 + B * B)));
    };
    const double expected = 4 * L * quadrant(1.0, 0.5);
    auto panel = makeRectangle({-1, h, -0.5}, {2, 0, 0}, {0, 0, 1});
    const Vec3 ref(0, 0, 0), n(0, 1, 0);
    const int spp = 4096;
    auto estimate = [&](bool solid_angle) {
        Rng rng(77);
        Stats s;
        for (int i = 0; i < spp; ++i) {
            const double u1 = rng.uniform(), u2 = rng.uniform();
            const ShapeSample ss =
                solid_angle
                    ? panel->sampleSolidAngle(ref, kAnyNormal, u1, u2, LightSampling::SolidAngle)
                    : panel->Shape::sampleSolidAngle(ref, kAnyNormal, u1, u2,
                                                     LightSampling::SolidAngle);
            const Vec3 wi = normalize(ss.point - ref);
            s.add(ss.pdf > 0 ? L * std::max(0.0, dot(wi, n)) / ss.pdf : 0.0);
        }
        return s;
    };
    const Stats area = estimate(false), sphere = estimate(true);
    INFO("E/L closed form " << expected << "; area sampling " << area.mean() << " +- "
                            << area.stderr_() << "; solid angle " << sphere.mean() << " +- "
                            << sphere.stderr_());
    if (std::getenv("CANDELA_TEST_VERBOSE")) {
        std::printf("E/L = %.6f; area sampling %.6f +- %.6f; solid-angle %.6f +- %.6f (%d spp)\n",
                    expected, area.mean(), area.stderr_(), sphere.mean(), sphere.stderr_(), spp);
    }
    CHECK(std::abs(area.mean() - expected) < 4 * area.stderr_());
    CHECK(std::abs(sphere.mean() - expected) < 4 * sphere.stderr_());
    CHECK(sphere.stderr_() < 0.5 * area.stderr_());
}

// The estimators inside the path tracer: the MIS pairing of light and BSDF sampling (the pdf of a
// BSDF-sampled hit on an emitter is exactly the density light sampling gives that point), Russian
// roulette (unbiased), the exact delta-light term of sensors (not counted twice), fewer than four
// active wavelength lanes, and determinism. Monte Carlo checks: within 4 standard errors.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>

#include "geometry/embree_scene.h"
#include "geometry/shape.h"
#include "path_estimates.h"
#include "spectral/constants.h"
#include "spectral/observer.h"
#include "transport/path_tracer.h"
#include "transport/scene.h"
#include "transport/sensor.h"

using namespace candela;
using candela::test::Estimate;
using candela::test::irradianceAt550;

namespace {

// The receiving normal the shapes' sampling takes: only LightSampling::Product reads it.
const Vec3 kAnyNormal(0, 0, 1);

SpectralSettings visible(int lanes = 4) { return SpectralSettings{360, 830, lanes}; }

const Material* diffuse(Scene& s, double albedo) {
    return s.addMaterial(std::make_unique<DiffuseMaterial>(Spectrum::constant(albedo), 360, 830));
}

Estimate irradiance(const Scene& scene, const Vec3& p, const Vec3& n, int spp, uint64_t seed,
                    const PathSettings& ps, bool skip_delta = false) {
    return irradianceAt550(scene, p, n, spp, seed, 0xE5, ps, skip_delta);
}

}  // namespace

TEST_CASE("MIS pairing: the pdf of a BSDF-sampled hit equals the light-sampling density there",
          "[analytic]") {
    // For every emitter shape: sample a point by light sampling from a reference point, trace the
    // ray toward it, and evaluate AreaLight::pdf at the hit exactly as the path tracer does
    // (previous vertex, Embree hit point, Embree geometric normal). Spheres seen from outside use
    // cone sampling, so every sample is on the near side; the far side has density 0. Both light
    // samplings (the rectangle, R / h = 0.47 from ref, is sampled by area with Economical and
    // both Products; their densities themselves are checked in test_rectangle_solid_angle.cpp;
    // here they take ref's normal n in both calls: one the rectangle is in front of, one it
    // straddles, with its corners x = -2 behind).
    Scene scene(visible());
    const Emission e{Spectrum::constant(1.0), true};
    TriangleMesh tet;
    tet.positions = {{3, 0, 0}, {4, 0, 0}, {3, 1, 0}, {3, 0, 1}};
    tet.indices = {0, 2, 1, 0, 1, 3, 0, 3, 2, 1, 2, 3};
    const unsigned ids[] = {
        scene.addShape(makeSphere({0, 2, 0}, 0.5, false), nullptr, e),
        scene.addShape(makeRectangle({-2, 1, -1}, {1, 0, 0}, {0, 0, 1}), nullptr, e),
        scene.addShape(makeDisk({0, 1, -3}, {0.3, -1, 0.2}, 0.7), nullptr, e),
        scene.addShape(makeMesh(tet, "tetrahedron"), nullptr, e),
    };
    scene.commit();
    const Vec3 ref(0.1, -0.5, 0.2);
    Rng rng(3, 3, 3);
    for (const Vec3& n : {Vec3(0, 1, 0), normalize(Vec3(1, 1, 0))})
        for (unsigned id : ids)
            for (const LightSampling how :
                 {LightSampling::SolidAngle, LightSampling::Economical, LightSampling::Product,
                  LightSampling::ProductTwoSided}) {
                const Scene::ShapeEntry& entry = scene.shape(id);
                REQUIRE(entry.light);
                int checked = 0;
                double rect_pdf_low = INFINITY,
                       rect_pdf_high = 0;  // SolidAngle: the same 1 / Omega
                for (int k = 0; k < 400; ++k) {
                    const LightSample s = entry.light->sample(
                        ref, n, SampledWavelengths::fixed(550), rng.uniform(), rng.uniform(), how);
                    if (!(s.pdf > 0)) continue;
                    Ray ray;
                    ray.origin = ref;
                    ray.direction = s.wi;
                    SurfaceHit hit;
                    REQUIRE(scene.embree().intersect(ray, &hit));
                    if (hit.shape_id != id) continue;  // another emitter in the way
                    // The mesh can be hit first on a near face while the sample lies on a far face.
                    if (std::abs(hit.t - s.distance) > 1e-6 * s.distance) {
                        CHECK(id == ids[3]);
                        continue;
                    }
                    INFO("shape " << id << " sample " << k << " strategy "
                                  << static_cast<int>(how));
                    CHECK(entry.light->pdf(ref, n, hit.point, hit.normal, how) ==
                          Approx(s.pdf).epsilon(1e-6));
                    if (id == ids[1]) {
                        // The unit square in the plane y = 1: by area, pdf = d^2 / (A |cos
                        // theta_l|).
                        const double pdf_by_area_per_sr =
                            s.distance * s.distance / std::abs(s.wi.y);
                        if (how == LightSampling::Economical)
                            CHECK(s.pdf == Approx(pdf_by_area_per_sr));
                        rect_pdf_low = std::min(rect_pdf_low, s.pdf);
                        rect_pdf_high = std::max(rect_pdf_high, s.pdf);
                    }
                    ++checked;
                }
                CHECK(checked > 100);
                if (id == ids[1] && how == LightSampling::SolidAngle) {
                    // 1 / Omega of the square x in [-2, -1], z in [-1, 0] at h = 1.5 from ref, by
                    // the corner formula Omega = sum +-atan(a b / (h sqrt(a^2 + b^2 + h^2))) over
                    // the corners (a, b) relative to ref's foot on the plane.
                    const double h = 1.5;
                    auto corner = [&](double a, double b) {
                        return std::atan(a * b / (h * std::sqrt(a * a + b * b + h * h)));
                    };
                    const double x1 = -2.1, x2 = -1.1, z1 = -1.2, z2 = -0.2;
                    const double omega_sr =
                        corner(x2, z2) - corner(x1, z2) - corner(x2, z1) + corner(x1, z1);
                    CHECK(rect_pdf_low == Approx(1.0 / omega_sr).epsilon(1e-9));
                    CHECK(rect_pdf_high == Approx(1.0 / omega_sr).epsilon(1e-9));
                }
            }
    SECTION("sphere: the far side of an outside sphere has density 0, an inside sphere uses area") {
        auto sphere = makeSphere({0, 2, 0}, 0.5, false);
        CHECK(sphere->pdfSolidAngle(ref, kAnyNormal, {0, 2.5, 0}, {0, 1, 0},
                                    LightSampling::SolidAngle) == 0.0);
        CHECK(sphere->pdfSolidAngle(ref, kAnyNormal, {0, 1.5, 0}, {0, -1, 0},
                                    LightSampling::SolidAngle) > 0.0);
        auto room = makeSphere({0, 0, 0}, 2.0, true);
        const ShapeSample s = room->sampleSolidAngle({0.1, 0.2, 0.3}, kAnyNormal, 0.3, 0.6,
                                                     LightSampling::SolidAngle);
        CHECK(room->pdfSolidAngle({0.1, 0.2, 0.3}, kAnyNormal, s.point, s.normal,
                                  LightSampling::SolidAngle) == Approx(s.pdf).epsilon(1e-9));
    }
}

TEST_CASE("Russian roulette is unbiased: any start depth gives L = Le / (1 - rho)",
          "[statistical]") {
    // Emissive diffuse room (see test_emitters.cpp): the radiance is Le / (1 - rho) exactly.
    // Roulette from the first bounce, from the third (default) and never must all agree with it.
    // Within 4 standard errors, and the standard error must be at most 0.15% of E: the window is
    // then at most 0.6%, so a roulette that biases E by 1% lies 6.7 standard errors or more away
    // and fails unless the noise hides 2.7 of them (4 sigma with no cap let a 6% bias pass at 3000
    // samples). With these seeds, expected values 1% high or 1% low fail in all three runs.
    // Roulette is the noise: about 0.8 E per sample from the first bounce and 0.7 E from the
    // third, hence 400000 samples (0.13% and 0.12%); without it only light sampling is noise
    // (0.05 E per sample), so 3000 do (0.09%). max_depth 200 stands for "no limit" (the truncated
    // tail is rho^201 ~ 3e-20 of E) and keeps the no-roulette paths from running to float
    // underflow.
    const double Le = 1.0, rho = 0.8;
    Scene scene(visible());
    scene.addShape(makeSphere({0, 0, 0}, 1.0, true), diffuse(scene, rho),
                   Emission{Spectrum::constant(Le), false});
    scene.commit();
    const double expected = kPi * Le / (1 - rho);
    const struct { int roulette_depth, spp; } runs[] = {{0, 400000}, {3, 400000}, {1000, 3000}};
    for (const auto& run : runs) {
        PathSettings ps;
        ps.max_depth = 200;
        ps.roulette_depth = run.roulette_depth;
        const Estimate e = irradiance(scene, {0.1, 0, 0}, {0, 1, 0}, run.spp, 21, ps);
        INFO("roulette from " << run.roulette_depth << ": E = " << e.mean << " +- " << e.stderr_
                              << ", expected " << expected);
        CHECK(e.stderr_ > 0);
        CHECK(e.stderr_ <= 0.0015 * expected);
        CHECK(std::abs(e.mean - expected) <= 4 * e.stderr_);
    }
}

TEST_CASE("sensors: the exact delta-light term is not counted twice", "[statistical]") {
    // A point source of I W/sr/nm at height H over an infinite diffuse plane (albedo rho); a
    // sensor at height h below it.
    //  - Facing up: only the source, E = I / (H - h)^2 (inverse square), exactly.
    //  - Facing down: only the plane, whose radiance at radius s is rho I H / (pi (H^2+s^2)^1.5):
    //    E = int L cos dw = 2 rho I H h^2 int_0^inf s ds / ((H^2+s^2)^1.5 (h^2+s^2)^2).
    //  - Tilted 60 deg: both; the sensor path (exact delta + path tracing without it) must
    //    agree with plain path tracing that samples the delta light by NEE.
    const double I = 2.0, H = 2.0, h = 1.0, rho = 0.5;
    Scene scene(visible());
    scene.addShape(makeRectangle({-1e4, 0, -1e4}, {0, 0, 2e4}, {2e4, 0, 0}), diffuse(scene, rho));
    scene.addLight(std::make_unique<PointLight>(Vec3(0, H, 0), Spectrum::constant(I),
                                                makeIsotropicDistribution(), 360, 830));
    scene.commit();
    // The integral by the substitution s = tan(t) spread over [0, pi/2), midpoint rule.
    double integral = 0;
    const int steps = 200000;
    for (int i = 0; i < steps; ++i) {
        const double t = (i + 0.5) * (kPi / 2) / steps, s = std::tan(t),
                     ds = (1 + s * s) * (kPi / 2) / steps;
        integral += s / (std::pow(H * H + s * s, 1.5) * std::pow(h * h + s * s, 2)) * ds;
    }
    const double E_down = 2 * rho * I * H * h * h * integral;
    const double E_up = I / ((H - h) * (H - h));
    SensorSettings settings;
    settings.spp = 2000;
    settings.seed = 17;
    auto measure = [&](const Vec3& normal) {
        SensorSpec s;
        s.name = "meter";
        s.normal = normalize(normal);
        s.points = {{0, h, 0}};
        const SensorResult r = evaluateSensors(scene, {s}, settings).at(0);
        return Estimate{r.radiometric[0] / 470.0, r.radiometric_stderr[0] / 470.0};  // flat: per nm
    };
    const Estimate up = measure({0, 1, 0});
    INFO("up: " << up.mean << " +- " << up.stderr_ << ", expected " << E_up);
    CHECK(up.mean == Approx(E_up).epsilon(1e-4));
    const Estimate down = measure({0, -1, 0});
    INFO("down: " << down.mean << " +- " << down.stderr_ << ", expected " << E_down);
    CHECK(std::abs(down.mean - E_down) <= 4 * down.stderr_);
    const Vec3 tilt(std::sin(kPi / 3), std::cos(kPi / 3), 0);
    const Estimate exact = measure(tilt);
    const Estimate sampled = irradiance(scene, {0, h, 0}, tilt, 2000, 23, PathSettings{}, false);
    const double se = std::hypot(exact.stderr_, sampled.stderr_);
    INFO("tilted: sensor " << exact.mean << " +- " << exact.stderr_ << ", NEE " << sampled.mean
                           << " +- " << sampled.stderr_);
    CHECK(std::abs(exact.mean - sampled.mean) <= 4 * se);
    // The direct part alone is I cos(60) / (H - h)^2; the rest is the plane.
    CHECK(exact.mean > E_up * 0.5);
}

TEST_CASE("fewer active wavelength lanes: totals stay unbiased", "[statistical]") {
    // Dome of 1 W/m2/sr/nm over 360-830 nm, sensor facing up with nothing in the way: the
    // transport is exact (E = pi per nm), only the wavelength estimate is noisy.
    //   E = 470 pi W/m2;  E_v = pi K_m int V dl lx.
    for (int lanes = 1; lanes <= 4; ++lanes) {
        Scene scene(visible(lanes));
        scene.addLight(std::make_unique<DomeLight>(Spectrum::constant(1.0), 360, 830));
        scene.commit();
        SensorSpec s;
        s.name = "sky";
        s.normal = {0, 1, 0};
        s.points = {{0, 0, 0}};
        SensorSettings settings;
        settings.spp = 2000;
        settings.seed = lanes;
        const SensorResult r = evaluateSensors(scene, {s}, settings).at(0);
        const double E = 470 * kPi, Ev = kPi * kLuminousEfficacyMax_lm_W * cie1931().y_integral_nm;
        INFO(lanes << " lanes: E = " << r.radiometric[0] << " +- " << r.radiometric_stderr[0]
                   << ", Ev = " << r.photometric[0] << " +- " << r.photometric_stderr[0]);
        CHECK(std::abs(r.radiometric[0] - E) <= 4 * r.radiometric_stderr[0] + 1e-5 * E);
        CHECK(std::abs(r.photometric[0] - Ev) <= 4 * r.photometric_stderr[0] + 1e-3 * Ev);
        for (size_t b = 0; b < r.spectral[0].size(); ++b) CHECK(r.spectral[0][b] > 0);
    }
}

TEST_CASE("sensors are deterministic: same seed, same numbers with 1 and 2 threads",
          "[statistical]") {
    Scene scene(visible());
    scene.addShape(makeRectangle({-5, 0, -5}, {0, 0, 10}, {10, 0, 0}), diffuse(scene, 0.5));
    scene.addShape(makeSphere({0, 2, 0}, 0.3, false), diffuse(scene, 0.2),
                   Emission{Spectrum::constant(1.0), false});
    scene.addLight(std::make_unique<DomeLight>(Spectrum::constant(0.1), 360, 830));
    scene.commit();
    SensorSpec s;
    s.name = "grid";
    s.normal = {0, 1, 0};
    s.grid = SensorGrid{{-1, 0.01, -1}, {2, 0, 0}, {0, 0, 2}, 4, 4};
    s.points = gridCellCentres(*s.grid);
    SensorSettings settings;
    settings.spp = 16;
    settings.seed = 77;
    settings.threads = 1;
    const SensorResult one = evaluateSensors(scene, {s}, settings).at(0);
    settings.threads = 2;
    const SensorResult two = evaluateSensors(scene, {s}, settings).at(0);
    for (size_t i = 0; i < s.points.size(); ++i) {
        REQUIRE(one.radiometric[i] == two.radiometric[i]);
        REQUIRE(one.photometric[i] == two.photometric[i]);
        REQUIRE(one.spectral[i] == two.spectral[i]);
    }
}

TEST_CASE("light sampling by bounce: Product before two diffuse bounces, plain area behind",
          "[analytic]") {
    // Sensors 1 m above a grey floor, facing it, beside a grey wall, under a 1 x 1 m panel 2 m up
    // (R / h < 0.5 from the floor and the wall's lower part). The default rule against Product
    // at every vertex: with max_depth 2 only the vertices one bounce in (the floor, the wall)
    // sample the panel, so the two must agree to the bit; with max_depth 3 the vertices two
    // bounces in sample it too, by plain area under the default, and the results must differ.
    // Fails if plain area started a bounce early or Product ran a bounce late.
    Scene scene(visible());
    const Material* grey = diffuse(scene, 0.5);
    scene.addShape(makeRectangle({-5, 0, -5}, {0, 0, 10}, {10, 0, 0}), grey);
    scene.addShape(makeRectangle({3, 0, -5}, {0, 3, 0}, {0, 0, 10}), grey);
    scene.addShape(makeRectangle({-0.5, 2, -0.5}, {1, 0, 0}, {0, 0, 1}), nullptr,
                   Emission{Spectrum::constant(1.0), false});
    scene.commit();
    SensorSpec s;
    s.name = "down";
    s.normal = {0, -1, 0};
    s.points = {{0, 1, 0}, {0.5, 1, 0}, {2, 1, 0.5}};
    for (const int depth : {2, 3}) {
        std::vector<double> results[2];
        for (int k = 0; k < 2; ++k) {
            SensorSettings settings;
            settings.spp = 256;
            settings.seed = 7;
            settings.path.max_depth = depth;
            if (k == 1) settings.path.behind_diffuse = LightSampling::Product;
            results[k] = evaluateSensors(scene, {s}, settings).at(0).radiometric;
        }
        INFO("max_depth " << depth << ": " << results[0][0] << " against " << results[1][0]);
        CHECK(results[0][0] > 0);
        CHECK((results[0] == results[1]) == (depth == 2));
    }
}

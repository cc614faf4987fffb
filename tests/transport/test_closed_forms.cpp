// Transport validated against closed-form radiometry. Monte Carlo results are checked against
// their own standard error (within 4 sigma, fixed seeds); deterministic parts to rounding.
#include <catch2/catch.hpp>
#include <cmath>

#include "geometry/shape.h"
#include "spectral/constants.h"
#include "spectral/observer.h"
#include "transport/path_tracer.h"
#include "transport/renderer.h"
#include "transport/scene.h"
#include "transport/sensor.h"

using namespace candela;

namespace {

SpectralSettings visible() { return SpectralSettings{360, 830, 4}; }

const Material* diffuse(Scene& s, double albedo) {
    return s.addMaterial(std::make_unique<DiffuseMaterial>(Spectrum::constant(albedo), 360, 830));
}

SensorResult measureOne(const Scene& scene, SensorSpec spec, int spp, int max_depth = 16,
                        uint64_t seed = 1) {
    SensorSettings settings;
    settings.spp = spp;
    settings.seed = seed;
    settings.path.max_depth = max_depth;
    return evaluateSensors(scene, {spec}, settings).at(0);
}

}  // namespace

TEST_CASE("white furnace: albedo 1 under a dome of radiance 1 reflects radiance 1", "[analytic]") {
    // The seed's identity: L_o = int (albedo/pi) L_i cos dw = albedo for L_i = 1 (int cos dw = pi).
    for (double albedo : {1.0, 0.5}) {
        Scene scene(visible());
        scene.addShape(makeSphere({0, 0, 0}, 1.0, false), diffuse(scene, albedo));
        scene.addLight(std::make_unique<DomeLight>(Spectrum::constant(1.0), 360, 830));
        scene.commit();
        const PathTracer tracer(scene, PathSettings{});
        auto rng = Sampler::independent(7, 0, 0);
        for (double lambda : {380.0, 455.5, 555.0, 700.0, 829.0}) {
            const SampledWavelengths wl = SampledWavelengths::fixed(lambda);
            for (int k = 0; k < 200; ++k) {
                Ray ray;
                ray.origin = {0, 0, 5};
                // Aim at random points of the sphere's disc as seen from +z.
                const double r = 0.95 * std::sqrt(rng.get1D()), phi = 2 * kPi * rng.get1D();
                ray.direction =
                    normalize(Vec3(r * std::cos(phi), r * std::sin(phi), 0) - ray.origin);
                const SampledSpectrum L = tracer.radiance(ray, wl, rng);
                for (int i = 0; i < SampledSpectrum::N; ++i)
                    REQUIRE(L[i] == Approx(albedo).epsilon(1e-5));
            }
        }
    }
}

TEST_CASE("white furnace through the film: totals match, no pixel brighter than the dome",
          "[statistical]") {
    // Radiance 1 W/m2/sr/nm everywhere in view: 470 W/m2/sr over 360-830 nm and
    // K_m int y-bar dl = 683.002 x 106.857 cd/m2. Each pixel's totals are Monte Carlo estimates
    // over wavelength, so the image mean is checked against the pixels' own standard error.
    Scene scene(visible());
    scene.addShape(makeSphere({0, 0, 0}, 1.0, false), diffuse(scene, 1.0));
    scene.addLight(std::make_unique<DomeLight>(Spectrum::constant(1.0), 360, 830));
    scene.commit();
    const PerspectiveCamera camera({0, 0, 4}, {0, 0, 0}, {0, 1, 0}, 40, 16, 16);
    const SpectralEstimator estimator(360, 830, 10);
    Film film(16, 16, estimator);
    renderCamera(scene, camera, PathSettings{}, 16, 3, 0, film);
    const int n = 16 * 16;
    for (int slot : {int(SpectralEstimator::kRadiometric), int(SpectralEstimator::kPhotometric),
                     int(SpectralEstimator::kY)}) {
        double sum = 0, sum2 = 0;
        for (int y = 0; y < 16; ++y)
            for (int x = 0; x < 16; ++x) {
                const double v = film.value(x, y, slot);
                sum += v, sum2 += v * v;
            }
        const double mean = sum / n, se = std::sqrt((sum2 / n - mean * mean) / (n - 1));
        const double expected = slot == SpectralEstimator::kRadiometric ? 470.0
                                : slot == SpectralEstimator::kY
                                    ? 1.0
                                    : kLuminousEfficacyMax_lm_W * cie1931().y_integral_nm;
        INFO("slot " << slot << " mean " << mean << " +- " << se << " expected " << expected);
        CHECK(std::abs(mean - expected) < 4 * se);
    }
    // Energy conservation per wavelength: a pixel's spectral value never exceeds the dome's,
    // checked at fixed wavelengths where the estimate carries no wavelength noise.
    const PathTracer tracer(scene, PathSettings{});
    auto rng = Sampler::independent(5, 5, 5);
    for (int k = 0; k < 500; ++k) {
        const Ray ray = camera.generateRay(16 * rng.get1D(), 16 * rng.get1D());
        const SampledSpectrum L =
            tracer.radiance(ray, SampledWavelengths::fixed(360 + 470 * rng.get1D()), rng);
        REQUIRE(L.maxValue() <= 1.0f + 1e-5f);
    }
}

TEST_CASE("Lambert's law: distant light on a diffuse plane gives L = rho E cos(theta) / pi",
          "[analytic]") {
    const double E = 2.0, rho = 0.6;  // W/m2/nm on a plane facing the light
    for (double theta_deg : {0.0, 30.0, 60.0}) {
        Scene scene(visible());
        scene.addShape(makeRectangle({-50, 0, -50}, {0, 0, 100}, {100, 0, 0}), diffuse(scene, rho));
        const double t = theta_deg * kPi / 180;
        scene.addLight(std::make_unique<DistantLight>(Vec3(std::sin(t), -std::cos(t), 0),
                                                      Spectrum::constant(E), 360, 830));
        scene.commit();
        const PathTracer tracer(scene, PathSettings{});
        auto rng = Sampler::independent(1, 2, 3);
        Ray ray;
        ray.origin = {0.3, 2, 0.1};
        ray.direction = normalize(Vec3(0.1, -1, 0.2));
        const SampledSpectrum L = tracer.radiance(ray, SampledWavelengths::fixed(550), rng);
        CHECK(L[0] == Approx(rho * E * std::cos(t) / kPi).epsilon(1e-5));
    }
}

TEST_CASE("inverse square and cosine: a point source gives E = I cos(theta) / d^2", "[analytic]") {
    Scene scene(visible());
    // An isotropic source of 4 pi W/nm, i.e. I = flux / 4 pi = 1 W/sr/nm (the loader's flux
    // -> intensity step is pinned in tests/scene_io/test_scene_loader.cpp).
    const double flux_W_nm = 4 * kPi;
    scene.addLight(std::make_unique<PointLight>(Vec3(0, 3, 0),
                                                Spectrum::constant(flux_W_nm / (4 * kPi)),
                                                makeIsotropicDistribution(), 360, 830));
    scene.commit();
    SensorSpec s;
    s.name = "floor";
    s.normal = {0, 1, 0};
    s.points = {{0, 0, 0}, {1, 0, 0}, {3, 0, 0}, {0, 1.5, 2}, {0, -1, 0}};
    const SensorResult r = measureOne(scene, s, 4);
    for (size_t i = 0; i < s.points.size(); ++i) {
        const Vec3 d = Vec3(0, 3, 0) - s.points[i];
        const double cos_t = d.y / length(d);
        const double E_nm = 1.0 * cos_t / lengthSquared(d);  // W/m2/nm at every wavelength
        CHECK(r.radiometric[i] == Approx(E_nm * 470.0).epsilon(1e-4));
        CHECK(r.photometric[i] ==
              Approx(E_nm * kLuminousEfficacyMax_lm_W * cie1931().y_integral_nm).epsilon(1e-3));
        CHECK(r.photometric_stderr[i] == 0.0);  // computed exactly, not sampled
        for (double v : r.spectral[i]) CHECK(v == Approx(E_nm).epsilon(1e-4));
    }
}

// The illuminance under a Lambertian rectangle (L pi F, Howell's factor) is a case of the
// validation list ("view factor", validation/cases_radiometry.cpp), run by tests/validation.

TEST_CASE("integrating sphere: E = flux / (4 pi R^2 (1 - rho)) on the wall", "[statistical]") {
    // All interreflections: E_total = E_direct + rho E_total (uniform wall radiance rho E / pi).
    const double R = 1.0, flux_W_nm = 1.0;
    for (double rho : {0.5, 0.8}) {
        Scene scene(visible());
        scene.addShape(makeSphere({0, 0, 0}, R, true), diffuse(scene, rho));
        scene.addLight(std::make_unique<PointLight>(Vec3(0, 0, 0),
                                                    Spectrum::constant(flux_W_nm / (4 * kPi)),
                                                    makeIsotropicDistribution(), 360, 830));
        scene.commit();
        SensorSpec s;
        s.name = "wall";
        const double r_sensor = R * (1 - 1e-4);
        s.normal = {0, -1, 0};
        s.points = {{0, r_sensor, 0}};
        const SensorResult r = measureOne(scene, s, 2048, 100000);
        // The sensor sits 1e-4 R inside the wall: its direct part is flux/(4 pi r^2).
        const double direct = flux_W_nm / (4 * kPi * r_sensor * r_sensor);
        const double indirect = flux_W_nm / (4 * kPi * R * R) * rho / (1 - rho);
        const double expected = (direct + indirect) * 470.0;
        INFO("rho " << rho << " E = " << r.radiometric[0] << " +- " << r.radiometric_stderr[0]
                    << " expected " << expected);
        CHECK(std::abs(r.radiometric[0] - expected) < 4 * r.radiometric_stderr[0]);
        CHECK(r.radiometric_stderr[0] < 0.03 * expected);
    }
}

TEST_CASE("determinism: same seed, same image with 1 and 2 threads", "[statistical]") {
    Scene scene(visible());
    scene.addShape(makeSphere({0, 0, 0}, 1.0, false), diffuse(scene, 0.7));
    scene.addShape(makeRectangle({-5, -1, -5}, {0, 0, 10}, {10, 0, 0}), diffuse(scene, 0.5));
    scene.addLight(std::make_unique<PointLight>(Vec3(1, 3, 1), Spectrum::constant(1.0),
                                                makeIsotropicDistribution(), 360, 830));
    scene.addLight(std::make_unique<DomeLight>(Spectrum::constant(0.1), 360, 830));
    scene.commit();
    const PerspectiveCamera camera({0, 1, 5}, {0, 0, 0}, {0, 1, 0}, 45, 24, 20);
    const SpectralEstimator estimator(360, 830, 10);
    Film one(24, 20, estimator), two(24, 20, estimator);
    renderCamera(scene, camera, PathSettings{}, 4, 42, 1, one);
    renderCamera(scene, camera, PathSettings{}, 4, 42, 2, two);
    for (int y = 0; y < 20; ++y)
        for (int x = 0; x < 24; ++x)
            for (int i = 0; i < Film::kTotals + one.binning().count(); ++i)
                REQUIRE(one.value(x, y, i) == two.value(x, y, i));
}

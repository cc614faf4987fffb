// Transport validated against closed-form radiometry. Monte Carlo results are checked against
// their own standard error (within 4 sigma, fixed seeds); deterministic parts to rounding.
#include <catch2/catch.hpp>
#include <cmath>

#include "geometry/shape.h"
#include "path_estimates.h"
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

TEST_CASE("light seen after a diffuse bounce: every light sampling gives the floor's closed form",
          "[statistical]") {
    // A 2 x 2 m Lambertian panel (L = 1 W/m2/sr/nm, facing down, absorbing) 3 m above a 20 x 20 m
    // floor of albedo rho; an irradiance sensor 1.2 m up faces the floor, so everything it gets
    // has been reflected once. The floor's vertices are behind one diffuse bounce (the sensor's
    // virtual white). With LightSampling::Economical from the first bounce on
    // (behind_diffuse_bounces = 1) they sample the panel by plain area where R / h < 0.5 (h = 3 m,
    // the half-diagonal 1.41 m: all of the floor); with the default (Economical from the second
    // bounce on) by Product, the area density shaped by the floor's cosine and the panel's
    // d^2 / cos; with SolidAngle uniformly in its solid angle. BSDF rays from them that hit the
    // panel take MIS weights against that same strategy (a mismatch would bias the estimate).
    // Expected value, by quadrature and not by the code under test:
    //   E_floor(x) = L pi F(x), F from a differential area to a parallel rectangle with a corner
    //   above it (Howell's catalogue of configuration factors),
    //   G(a, b) = (1 / 2 pi) [a' atan(b / s_a) + b' atan(a / s_b)], a' = a / s_a,
    //   s_a = sqrt(a^2 + h^2), summed with signs over the panel's corners (itself checked against
    //   a quadrature of h^2 / r^4 over the panel below);
    //   E_sensor = int rho / pi E_floor(x) cos_s cos_x / d^2 dA = int rho / pi E_floor hs^2 / d^4.
    // Two more estimates see the panel from vertices that are not behind a diffuse bounce (R / h
    // = 0.47 there too): an irradiance sensor on the floor facing up (E = E_floor) and a
    // camera-like ray onto the floor (L = rho E_floor / pi). They run under the first setting,
    // where those vertices sample by Product and the later ones by plain area: a light hit
    // after the first bounce that took its MIS pdf from the wrong vertex's strategy or normal,
    // or a sensor's point sampled like a vertex one bounce in, would bias them.
    const double L_nm = 1.0, rho = 0.5, h = 3.0, hs = 1.2, half = 10.0, a = 1.0;
    const Vec3 sensor(0.4, hs, 0.3);
    auto cornerG = [&](double a, double b) {
        const double sa = std::hypot(a, h), sb = std::hypot(b, h);
        return (a / sa * std::atan(b / sa) + b / sb * std::atan(a / sb)) / (2 * kPi);
    };
    auto floorIrradiance = [&](double x, double z) {
        const double f = cornerG(a - x, a - z) - cornerG(-a - x, a - z) - cornerG(a - x, -a - z) +
                         cornerG(-a - x, -a - z);
        return L_nm * kPi * f;
    };
    // E_sensor by the midpoint rule over cells x cells squares of the floor.
    auto sensorIrradiance_nm = [&](int cells) {
        const double step = 2 * half / cells;
        double sum = 0;
        for (int i = 0; i < cells; ++i)
            for (int k = 0; k < cells; ++k) {
                const double x = -half + (i + 0.5) * step, z = -half + (k + 0.5) * step;
                const double d2 =
                    (x - sensor.x) * (x - sensor.x) + hs * hs + (z - sensor.z) * (z - sensor.z);
                sum += rho / kPi * floorIrradiance(x, z) * hs * hs / (d2 * d2) * step * step;
            }
        return sum;
    };
    // 800 cells of 2.5 cm on a kernel 1.2 m wide; halving them moves the result by well under
    // the 1e-4 the checks below allow (the midpoint rule's error falls as the cell size squared).
    const double expected_nm = sensorIrradiance_nm(800);
    CHECK(sensorIrradiance_nm(400) == Approx(expected_nm).epsilon(1e-4));
    const double expected = expected_nm * 470.0;  // W/m2 over 360-830 nm (flat spectrum)
    // The corner formula against E = L int h^2 / r^4 dA over the panel (midpoint rule, 400^2
    // cells), at a point off the panel's axis.
    {
        const double px = 0.37, pz = -0.81;
        const int n = 400;
        double e = 0;
        for (int i = 0; i < n; ++i)
            for (int k = 0; k < n; ++k) {
                const double dx = -a + (i + 0.5) * 2 * a / n - px,
                             dz = -a + (k + 0.5) * 2 * a / n - pz;
                const double r2 = dx * dx + dz * dz + h * h;
                e += L_nm * h * h / (r2 * r2) * (2 * a / n) * (2 * a / n);
            }
        CHECK(floorIrradiance(px, pz) == Approx(e).epsilon(1e-5));
    }

    Scene scene(visible());
    scene.addShape(makeRectangle({-half, 0, -half}, {0, 0, 2 * half}, {2 * half, 0, 0}),
                   diffuse(scene, rho));
    scene.addShape(makeRectangle({-a, h, -a}, {2 * a, 0, 0}, {0, 0, 2 * a}), nullptr,
                   Emission{Spectrum::constant(L_nm), false});
    scene.commit();
    SensorSpec s;
    s.name = "below";
    s.normal = {0, -1, 0};
    s.points = {sensor};
    SensorSpec up;
    up.name = "on the floor";
    up.normal = {0, 1, 0};
    const Vec3 on_floor(0.3, 0, 0.2);
    up.points = {on_floor};
    const double expected_up = floorIrradiance(on_floor.x, on_floor.z) * 470.0;
    Ray onto_floor;
    onto_floor.origin = {on_floor.x, 2.0, on_floor.z};
    onto_floor.direction = {0, -1, 0};
    const double expected_L_nm = rho / kPi * floorIrradiance(on_floor.x, on_floor.z);
    struct Setting {
        const char* name;
        LightSampling before, behind;
        int bounces;
    };
    const Setting settings_tried[] = {
        {"economical from the first bounce", LightSampling::Product, LightSampling::Economical, 1},
        {"the default", LightSampling::Product, LightSampling::Economical, 2},
        {"solid angle", LightSampling::SolidAngle, LightSampling::SolidAngle, 1},
        {"product from the first bounce", LightSampling::Product, LightSampling::Product, 1}};
    double estimates[4];
    int j = 0;
    for (const Setting& tried : settings_tried) {
        SensorSettings settings;
        settings.spp = 65536;  // a standard error of 0.02%: an MIS mismatch biases by 0.2%
        settings.seed = 3;
        settings.path.max_depth = 16;
        settings.path.before_diffuse = tried.before;
        settings.path.behind_diffuse = tried.behind;
        settings.path.behind_diffuse_bounces = tried.bounces;
        const bool first = j == 0;
        const std::vector<SensorResult> results = evaluateSensors(
            scene, first ? std::vector<SensorSpec>{s, up} : std::vector<SensorSpec>{s}, settings);
        const SensorResult& r = results.at(0);
        INFO(tried.name << ": E = " << r.radiometric[0] << " +- " << r.radiometric_stderr[0]
                        << " expected " << expected);
        CHECK(std::abs(r.radiometric[0] - expected) <
              4 * r.radiometric_stderr[0] + 1e-4 * expected);
        CHECK(r.radiometric_stderr[0] < 5e-4 * expected);  // small enough to see a 0.2% bias
        estimates[j++] = r.radiometric[0];
        if (!first) continue;
        const SensorResult& r_up = results.at(1);
        INFO("on the floor: E = " << r_up.radiometric[0] << " +- " << r_up.radiometric_stderr[0]
                                  << " expected " << expected_up);
        CHECK(std::abs(r_up.radiometric[0] - expected_up) <
              4 * r_up.radiometric_stderr[0] + 1e-5 * expected_up);
        CHECK(r_up.radiometric_stderr[0] < 1e-4 * expected_up);
        const test::Estimate L =
            test::radianceAt550(scene, onto_floor, 1 << 20, 5, 0, settings.path);
        INFO("onto the floor: L = " << L.mean << " +- " << L.stderr_ << " expected "
                                    << expected_L_nm);
        CHECK(std::abs(L.mean - expected_L_nm) < 4 * L.stderr_ + 1e-5 * expected_L_nm);
        CHECK(L.stderr_ < 2e-4 * expected_L_nm);
    }
    // The three strategies drew different samples at the floor.
    CHECK(estimates[0] != estimates[1]);
    CHECK(estimates[1] != estimates[2]);
    CHECK(estimates[0] != estimates[2]);
    // Only the floor's vertices, one bounce in, sample the panel here (its rays end on the
    // panel or escape): the default samples them by Product, to the bit.
    CHECK(estimates[1] == estimates[3]);
}

TEST_CASE("a tilted sensor whose horizon cuts a panel: E = L int max(cos_r, 0) cos_l / d^2 dA",
          "[statistical]") {
    // A 2 x 2 m panel (L = 1 W/m2/sr/nm, facing down) 3 m above a sensor in an empty black world,
    // the sensor's normal tilted 80 degrees from the vertical, so its horizon crosses the panel
    // at x = -0.03, near its middle: the receiver's cosine is not the light's, and is 0 over
    // about half the panel (R / h = 0.47: LightSampling::Product at the sensor's own point, the
    // default).
    // Expected value by the midpoint rule over 1000 x 1000 cells of the panel, written here.
    const double h = 3.0, a = 1.0, tilt = 80.0 * kPi / 180.0;
    const Vec3 p(0.5, 0, 0.2), n(std::sin(tilt), std::cos(tilt), 0);
    auto irradiance_nm = [&](int cells) {
        double sum = 0;
        for (int i = 0; i < cells; ++i)
            for (int k = 0; k < cells; ++k) {
                const Vec3 q(-a + (i + 0.5) * 2 * a / cells, h, -a + (k + 0.5) * 2 * a / cells);
                const Vec3 d = q - p;
                const double r2 = dot(d, d), r = std::sqrt(r2);
                sum += std::max(0.0, dot(n, d) / r) * (d.y / r) / r2 * (2 * a / cells) *
                       (2 * a / cells);
            }
        return sum;
    };
    const double e_nm = irradiance_nm(1000);
    // The kink along the horizon limits the rule to first order in the cell size: halving the
    // cells moves it by well under the 1e-5 allowed below.
    CHECK(irradiance_nm(500) == Approx(e_nm).epsilon(1e-5));
    const double expected = e_nm * 470.0;  // W/m2 over 360-830 nm
    Scene scene(visible());
    scene.addShape(makeRectangle({-a, h, -a}, {2 * a, 0, 0}, {0, 0, 2 * a}), nullptr,
                   Emission{Spectrum::constant(1.0), false});
    scene.commit();
    SensorSpec s;
    s.name = "tilted";
    s.normal = n;
    s.points = {p};
    for (const LightSampling how : {LightSampling::Product, LightSampling::SolidAngle}) {
        SensorSettings settings;
        settings.spp = 16384;
        settings.seed = 4;
        settings.path.before_diffuse = how;
        const SensorResult r = evaluateSensors(scene, {s}, settings).at(0);
        INFO((how == LightSampling::Product ? "product" : "solid angle")
             << ": E = " << r.radiometric[0] << " +- " << r.radiometric_stderr[0] << " expected "
             << expected);
        CHECK(std::abs(r.radiometric[0] - expected) <
              4 * r.radiometric_stderr[0] + 1e-5 * expected);
        CHECK(r.radiometric_stderr[0] < 1e-3 * expected);
    }
}

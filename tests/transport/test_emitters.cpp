// Area emitters (sphere, disk, rectangle) and the dome validated against closed-form
// irradiance. Monte Carlo results are checked against their own standard error (within 4 sigma,
// fixed seeds) at one fixed wavelength, so the only noise is that of the light transport.
#include <catch2/catch.hpp>
#include <cmath>

#include "geometry/shape.h"
#include "path_estimates.h"
#include "spectral/constants.h"
#include "transport/path_tracer.h"
#include "transport/scene.h"
#include "transport/sensor.h"
#include "validation/closed_forms.h"

using namespace candela;
using candela::test::Estimate;
using candela::test::irradianceAt550;
using candela::test::radianceAt550;

namespace {

SpectralSettings visible() { return SpectralSettings{360, 830, 4}; }

const Material* diffuse(Scene& s, double albedo) {
    return s.addMaterial(std::make_unique<DiffuseMaterial>(Spectrum::constant(albedo), 360, 830));
}

Emission lambertian(double radiance_W_m2_sr_nm, bool two_sided = false) {
    return Emission{Spectrum::constant(radiance_W_m2_sr_nm), two_sided};
}

PathSettings depth(int max_depth) {
    PathSettings settings;
    settings.max_depth = max_depth;
    return settings;
}

// Irradiance (W/m2/nm) and radiance (W/m2/sr/nm) at 550 nm with their standard errors.
Estimate irradiance(const Scene& scene, const Vec3& p, const Vec3& n, int spp, uint64_t seed = 1,
                    int max_depth = 16) {
    return irradianceAt550(scene, p, n, spp, seed, 0xE417, depth(max_depth));
}

Estimate radiance(const Scene& scene, const Ray& ray, int spp, uint64_t seed = 1,
                  int max_depth = 16) {
    return radianceAt550(scene, ray, spp, seed, 0x4AD, depth(max_depth));
}

// |estimate - expected| within 4 standard errors (plus float rounding, for zero-variance cases).
bool within4Sigma(const Estimate& e, double expected) {
    return std::abs(e.mean - expected) <= 4 * e.stderr_ + 1e-5 * std::abs(expected) + 1e-12;
}

// View factor from a differential area to a parallel rectangle a x b at distance c, the area
// element below one corner (Howell's B-3, validation/closed_forms.h).
double cornerViewFactor(double a, double b, double c) {
    return validation::cornerParallel(a / c, b / c);
}

Vec3 tilted(double theta_deg) {
    const double t = theta_deg * kPi / 180;
    return {std::sin(t), std::cos(t), 0};
}

}  // namespace

TEST_CASE("sphere emitter: E = pi L (r/d)^2 cos(theta) while above the horizon", "[statistical]") {
    // A Lambertian sphere of radiance L is a source of intensity I = L pi r^2 in every direction
    // (its projected area), and while it stays entirely above the receiver's horizon
    // (theta + asin(r/d) < 90 deg) the view factor is exactly (r/d)^2 cos(theta)
    // (Howell's catalogue, B-20: differential element to a sphere).
    struct Case {
        double r, d;
    };
    const double L = 1.5;
    for (Case c : {Case{0.3, 2.0}, Case{0.8, 1.0}, Case{0.05, 3.0}}) {
        Scene scene(visible());
        scene.addShape(makeSphere({0, c.d, 0}, c.r, false), nullptr, lambertian(L));
        scene.commit();
        const double half_angle_deg = std::asin(c.r / c.d) * 180 / kPi;
        for (double theta : {0.0, 30.0, 75.0}) {
            if (theta + half_angle_deg >= 89.0) continue;
            const Estimate e = irradiance(scene, {0, 0, 0}, tilted(theta), 1000);
            const double expected =
                kPi * L * (c.r / c.d) * (c.r / c.d) * std::cos(theta * kPi / 180);
            INFO("r " << c.r << " d " << c.d << " theta " << theta << ": E = " << e.mean << " +- "
                      << e.stderr_ << ", expected " << expected);
            CHECK(within4Sigma(e, expected));
            CHECK(e.stderr_ < 0.02 * expected);
        }
    }
}

TEST_CASE("disk emitter: coaxial parallel disk gives E = pi L R^2 / (h^2 + R^2)", "[statistical]") {
    // Differential element to a parallel coaxial disk: F = R^2 / (h^2 + R^2) (Howell, B-13).
    const double L = 2.0;
    struct Case {
        double R, h;
    };
    for (Case c : {Case{0.5, 1.0}, Case{3.0, 0.5}, Case{0.1, 2.0}}) {
        Scene scene(visible());
        scene.addShape(makeDisk({0, c.h, 0}, {0, -1, 0}, c.R), nullptr, lambertian(L));
        scene.commit();
        const Estimate e = irradiance(scene, {0, 0, 0}, {0, 1, 0}, 1000);
        const double expected = kPi * L * c.R * c.R / (c.h * c.h + c.R * c.R);
        INFO("R " << c.R << " h " << c.h << ": E = " << e.mean << " +- " << e.stderr_
                  << ", expected " << expected);
        CHECK(within4Sigma(e, expected));
        CHECK(e.stderr_ < 0.02 * expected);
    }
    SECTION("one-sided: a disk facing away gives exactly nothing") {
        Scene scene(visible());
        scene.addShape(makeDisk({0, 1, 0}, {0, 1, 0}, 0.5), nullptr, lambertian(L));
        scene.commit();
        const Estimate e = irradiance(scene, {0, 0, 0}, {0, 1, 0}, 200);
        CHECK(e.mean == 0.0);
    }
}

TEST_CASE("rectangle emitter: two-sided reads the same on both sides, one-sided nothing behind",
          "[statistical]") {
    // 1 m x 1 m at height 1, normal edge_u x edge_v = -y (facing down). Sensors 1 m below and
    // 1 m above, both facing it: E = pi L 4 F_corner(0.5, 0.5, 1) (Howell, B-3, by symmetry).
    const double L = 1.0;
    const double expected = kPi * L * 4 * cornerViewFactor(0.5, 0.5, 1.0);
    for (bool two_sided : {false, true}) {
        Scene scene(visible());
        scene.addShape(makeRectangle({-0.5, 1, -0.5}, {1, 0, 0}, {0, 0, 1}), nullptr,
                       lambertian(L, two_sided));
        scene.commit();
        const Estimate below = irradiance(scene, {0, 0, 0}, {0, 1, 0}, 2000, 1);
        const Estimate above = irradiance(scene, {0, 2, 0}, {0, -1, 0}, 2000, 2);
        INFO("two_sided " << two_sided << ": below " << below.mean << " +- " << below.stderr_
                          << ", above " << above.mean << " +- " << above.stderr_ << ", expected "
                          << expected);
        CHECK(within4Sigma(below, expected));
        if (two_sided) {
            CHECK(within4Sigma(above, expected));
        } else {
            CHECK(above.mean == 0.0);
        }
    }
}

TEST_CASE("flat one-sided emitters sample nothing behind or in their plane", "[analytic]") {
    // A disk and a rectangle facing +z, one-sided and two-sided; sample() from points in front,
    // behind and in the plane. Behind or in the plane every direction to a one-sided emitter
    // leaves its back, so no sample carries radiance (pdf 0); the two-sided one still gives L.
    const SampledWavelengths wl = SampledWavelengths::fixed(550.0);
    const auto disk = makeDisk({0, 0, 0}, {0, 0, 1}, 0.5);
    const auto rect = makeRectangle({-0.5, -0.5, 0}, {1, 0, 0}, {0, 1, 0});
    for (const Shape* shape : {disk.get(), rect.get()}) {
        const AreaLight one(*shape, Spectrum::constant(2.0), false, 360, 830);
        const AreaLight two(*shape, Spectrum::constant(2.0), true, 360, 830);
        for (double u : {0.1, 0.5, 0.9}) {
            const LightSample front =
                one.sample({0.1, 0.2, 1.5}, {0, 0, -1}, wl, u, 0.3, LightSampling::SolidAngle);
            CHECK(front.pdf > 0);
            CHECK(front.radiance[0] == Approx(2.0));
            for (const Vec3 p : {Vec3(0.1, 0.2, -1.5), Vec3(3, 0.2, 0)}) {
                const LightSample back =
                    one.sample(p, {0, 0, 1}, wl, u, 0.3, LightSampling::SolidAngle);
                CHECK((back.pdf == 0 || back.radiance.isZero()));
            }
            const LightSample back2 =
                two.sample({0.1, 0.2, -1.5}, {0, 0, 1}, wl, u, 0.3, LightSampling::SolidAngle);
            CHECK(back2.pdf > 0);
            CHECK(back2.radiance[0] == Approx(2.0));
        }
    }
}

TEST_CASE("flux closure: E integrated over an enclosing sphere is pi L A per emitting side",
          "[statistical]") {
    // A Lambertian emitter of radiance L and area A emits Phi = pi L A per side (int cos dw = pi),
    // so a two-sided one emits twice that. (The scene loader's inverse, flux -> radiance, is
    // tested through loadScene in tests/scene_io/test_emitter_flux.cpp.) The flux through a sphere
    // of radius Rs around it is 4 pi Rs^2 <E>, E measured facing inward; <E> is estimated with
    // sensor points uniform on the sphere (one sample each), an unbiased estimate of the surface
    // integral whose standard error the points give.
    const double L_nm = 0.8;  // W/m2/sr/nm, flat over 360-830 nm: L = 470 L_nm W/m2/sr
    const double a = 0.5, b = 0.4, area = a * b, Rs = 1.5;
    for (bool two_sided : {false, true}) {
        const double flux_W = kPi * 470.0 * L_nm * area * (two_sided ? 2 : 1);  // 236.2 or 472.5
        Scene scene(visible());
        scene.addShape(makeRectangle({-a / 2, 0, -b / 2}, {0, 0, b}, {a, 0, 0}), nullptr,
                       lambertian(L_nm, two_sided));
        scene.commit();
        Rng rng(11, 0, 0);
        const int n = 3000;
        std::vector<Vec3> pts;
        for (int i = 0; i < n; ++i) {
            const double z = 1 - 2 * rng.uniform(), phi = 2 * kPi * rng.uniform();
            const double s = std::sqrt(std::max(0.0, 1 - z * z));
            pts.push_back(Vec3(s * std::cos(phi), z, s * std::sin(phi)) * Rs);
        }
        // Per-point inward normals: one SensorSpec per point would be slow to build; the
        // sensor API takes one normal per sensor, so group points by their own normal.
        std::vector<SensorSpec> specs;
        for (const Vec3& p : pts) {
            SensorSpec s;
            s.name = "shell";
            s.normal = -normalize(p);
            s.points = {p};
            specs.push_back(s);
        }
        SensorSettings settings;
        settings.spp = 1;
        settings.seed = 5;
        const std::vector<SensorResult> r = evaluateSensors(scene, specs, settings);
        double sum = 0, sum2 = 0;
        for (const SensorResult& x : r)
            sum += x.radiometric[0], sum2 += x.radiometric[0] * x.radiometric[0];
        const double mean = sum / n, se = std::sqrt((sum2 / n - mean * mean) / (n - 1));
        const Estimate phi{4 * kPi * Rs * Rs * mean, 4 * kPi * Rs * Rs * se};
        INFO("two_sided " << two_sided << ": flux " << phi.mean << " +- " << phi.stderr_
                          << " W, expected " << flux_W);
        CHECK(within4Sigma(phi, flux_W));
        CHECK(phi.stderr_ < 0.05 * flux_W);
    }
}

TEST_CASE("MIS: a diffuse plane under a sphere emitter has L = rho E / pi, small or large emitter",
          "[statistical]") {
    // Small and far: light sampling carries the estimate. Large and close: BSDF sampling hits
    // the emitter most of the time. Both must give rho/pi * pi Le (r/d)^2 at the point below.
    const double Le = 1.0, rho = 0.5;
    struct Case {
        double r, d;
    };
    for (Case c : {Case{0.05, 2.0}, Case{0.9, 1.0}}) {
        Scene scene(visible());
        scene.addShape(makeRectangle({-50, 0, -50}, {0, 0, 100}, {100, 0, 0}), diffuse(scene, rho));
        scene.addShape(makeSphere({0, c.d, 0}, c.r, false), nullptr, lambertian(Le));
        scene.commit();
        Ray ray;
        ray.origin = {3, 0.5, 0};
        ray.direction = normalize(Vec3(0, 0, 0) - ray.origin);
        const Estimate e = radiance(scene, ray, 2000);
        const double expected = rho * Le * (c.r / c.d) * (c.r / c.d);
        INFO("r " << c.r << " d " << c.d << ": L = " << e.mean << " +- " << e.stderr_
                  << ", expected " << expected);
        CHECK(within4Sigma(e, expected));
        CHECK(e.stderr_ < 0.03 * expected);
    }
}

TEST_CASE("closed emissive diffuse room: radiance Le / (1 - rho) everywhere", "[statistical]") {
    // Every wall emits Le and reflects rho: L = Le + rho L, so L = Le / (1 - rho) and
    // E = pi Le / (1 - rho) at any point facing any way. Emitters carry a material here, so light
    // sampling, BSDF hits on emitters and interreflection all meet; counting a strategy twice or
    // leaking through edges would show.
    const double Le = 1.0, rho = 0.5, L = Le / (1 - rho);
    SECTION("inside sphere") {
        Scene scene(visible());
        scene.addShape(makeSphere({0, 0, 0}, 1.0, true), diffuse(scene, rho), lambertian(Le));
        scene.commit();
        Ray ray;
        ray.origin = {0.2, -0.1, 0.3};
        ray.direction = normalize(Vec3(1, 2, 3));
        const Estimate l = radiance(scene, ray, 2000);
        INFO("L = " << l.mean << " +- " << l.stderr_);
        CHECK(within4Sigma(l, L));
        for (Vec3 p : {Vec3(0, 0, 0), Vec3(0, -0.999, 0), Vec3(0.5, 0.5, 0)}) {
            const Estimate e = irradiance(scene, p, {0.3, 1, 0.2}, 2000);
            INFO("p " << p.x << "," << p.y << "," << p.z << ": E = " << e.mean << " +- "
                      << e.stderr_);
            CHECK(within4Sigma(e, kPi * L));
        }
    }
    SECTION("box of six rectangles") {
        Scene scene(visible());
        const Material* m = diffuse(scene, rho);
        struct Face {
            Vec3 o, u, v;
        };
        const Face faces[6] = {
            {{0, 0, 0}, {0, 0, 1}, {1, 0, 0}}, {{0, 1, 0}, {1, 0, 0}, {0, 0, 1}},
            {{0, 0, 0}, {0, 1, 0}, {0, 0, 1}}, {{1, 0, 0}, {0, 0, 1}, {0, 1, 0}},
            {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}, {{0, 0, 1}, {0, 1, 0}, {1, 0, 0}}};
        for (const Face& f : faces) {
            auto shape = makeRectangle(f.o, f.u, f.v);
            const ShapeSample s = shape->sampleArea(0.5, 0.5);
            REQUIRE(dot(s.normal, Vec3(0.5, 0.5, 0.5) - s.point) > 0);  // normals face inward
            scene.addShape(std::move(shape), m, lambertian(Le));
        }
        scene.commit();
        Ray ray;
        ray.origin = {0.5, 0.5, 0.5};
        ray.direction = normalize(Vec3(1, 0.7, 0.2));
        const Estimate l = radiance(scene, ray, 2000);
        INFO("L = " << l.mean << " +- " << l.stderr_);
        CHECK(within4Sigma(l, L));
        for (Vec3 p : {Vec3(0.5, 0.5, 0.5), Vec3(0.5, 1e-4, 0.5), Vec3(0.02, 0.03, 0.97)}) {
            const Estimate e = irradiance(scene, p, {0.2, 1, -0.4}, 2000);
            INFO("p " << p.x << "," << p.y << "," << p.z << ": E = " << e.mean << " +- "
                      << e.stderr_);
            CHECK(within4Sigma(e, kPi * L));
        }
    }
}

TEST_CASE("dome over a diffuse plane: E = pi L facing up, pi rho L facing down", "[analytic]") {
    // The plane sees the upper hemisphere of the dome: E = pi L, so its radiance is rho L. A
    // sensor just above it facing down sees that radiance over its whole hemisphere: E = pi rho L.
    // With cosine light sampling of the dome and cosine BSDF sampling the MIS weights are 1/2 and
    // 1/2, so every sample is exact: no noise at all.
    const double L = 0.7, rho = 0.6;
    Scene scene(visible());
    scene.addShape(makeRectangle({-1e4, 0, -1e4}, {0, 0, 2e4}, {2e4, 0, 0}), diffuse(scene, rho));
    scene.addLight(std::make_unique<DomeLight>(Spectrum::constant(L), 360, 830));
    scene.commit();
    const Estimate up = irradiance(scene, {0.3, 0, 0.2}, {0, 1, 0}, 200);
    CHECK(up.mean == Approx(kPi * L).epsilon(1e-5));
    CHECK(up.stderr_ < 1e-5 * kPi * L);
    const Estimate down = irradiance(scene, {0.3, 1e-3, 0.2}, {0, -1, 0}, 200);
    CHECK(down.mean == Approx(kPi * rho * L).epsilon(1e-4));
    Ray ray;
    ray.origin = {0, 1, 0};
    ray.direction = normalize(Vec3(0.3, -1, 0.1));
    const Estimate seen = radiance(scene, ray, 200);
    CHECK(seen.mean == Approx(rho * L).epsilon(1e-5));
}

TEST_CASE("max_depth truncates the interreflection series exactly", "[statistical]") {
    // Inside an emissive sphere (Le, albedo rho) every bounce adds rho^k Le uniformly.
    // max_depth counts scattering events. A camera ray with max_depth k reads
    // Le (1 + rho + ... + rho^k); an irradiance sensor is a virtual Lambertian, itself one
    // scattering event, so with max_depth k it reads pi Le (1 + rho + ... + rho^(k-1)).
    const double Le = 1.0, rho = 0.6;
    Scene scene(visible());
    scene.addShape(makeSphere({0, 0, 0}, 1.0, true), diffuse(scene, rho), lambertian(Le));
    scene.commit();
    Ray ray;
    ray.origin = {0.1, 0.2, 0.3};
    ray.direction = normalize(Vec3(-1, 0.5, 0.25));
    double series = 0;
    for (int k = 0; k <= 4; ++k) {
        series += std::pow(rho, k);  // 1 + rho + ... + rho^k
        // Inside a sphere light and BSDF sampling have the same pdf (cos / pi), so every sample
        // is nearly exact and the standard error tiny: a 1e-4 relative allowance covers a
        // residual ~2e-5 deficit seen in a few percent of samples (see the review notes).
        const Estimate l = radiance(scene, ray, 2000, 3, k);
        INFO("max_depth " << k << ": L = " << l.mean << " +- " << l.stderr_ << ", expected "
                          << Le * series);
        CHECK(std::abs(l.mean - Le * series) <= 4 * l.stderr_ + 1e-4 * Le * series);
        if (k >= 1) {
            const double expected = kPi * Le * (series - std::pow(rho, k));
            const Estimate e = irradiance(scene, {0, 0, 0}, {0, 0, 1}, 2000, 4, k);
            INFO("max_depth " << k << ": E = " << e.mean << " +- " << e.stderr_ << ", expected "
                              << expected);
            CHECK(within4Sigma(e, expected));
        }
    }
    SECTION("point light in an integrating sphere: E_direct (1 + rho + ... + rho^(k-1))") {
        // Direct E_d = Phi / (4 pi R^2) on the wall (sensors add it exactly); each bounce
        // multiplies by rho (sphere-to-sphere view factor 1).
        Scene room(visible());
        room.addShape(makeSphere({0, 0, 0}, 1.0, true), diffuse(room, rho));
        room.addLight(std::make_unique<PointLight>(Vec3(0, 0, 0),
                                                   Spectrum::constant(1.0 / (4 * kPi)),
                                                   makeIsotropicDistribution(), 360, 830));
        room.commit();
        SensorSpec s;
        s.name = "wall";
        s.normal = {0, -1, 0};
        s.points = {{0, 1 - 1e-6, 0}};
        double geometric = 0;
        for (int k = 1; k <= 3; ++k) {
            geometric += std::pow(rho, k - 1);
            SensorSettings settings;
            settings.spp = 3000;
            settings.seed = 9;
            settings.path.max_depth = k;
            const SensorResult r = evaluateSensors(room, {s}, settings).at(0);
            const double E_direct = 1.0 / (4 * kPi) * 470.0;  // W/m2 over 360-830 nm
            const Estimate e{r.radiometric[0], r.radiometric_stderr[0]};
            INFO("max_depth " << k << ": E = " << e.mean << " +- " << e.stderr_ << ", expected "
                              << E_direct * geometric);
            CHECK(std::abs(e.mean - E_direct * geometric) <= 4 * e.stderr_ + 1e-4 * E_direct);
        }
    }
}

TEST_CASE("shadow rays to an area light far from the world origin are not blocked by the light",
          "[statistical]") {
    // The same 2 m x 2 m emitter 1 m above a sensor, with the whole set-up moved to site
    // coordinates (a building model placed a kilometre from the origin). The irradiance must not
    // depend on where the scene sits: E = pi L 4 F_corner(1, 1, 1). (Ray origins are offset by
    // 1e-5 of the coordinates, 1 cm at 1 km, which moves the sensor 1% closer: within the noise.)
    // Before the fix in spawnRay the light's own surface blocked most shadow rays: E fell to a
    // third at 1 km, and by ~10% even at the origin for lights closer than about 1 m.
    const double L = 1.0;
    const double expected = kPi * L * 4 * cornerViewFactor(1, 1, 1);
    for (double offset : {0.0, 1e3}) {
        const Vec3 T(offset, offset * 0.5, -offset);
        Scene scene(visible());
        scene.addShape(makeRectangle(T + Vec3(-1, 1, -1), {2, 0, 0}, {0, 0, 2}), nullptr,
                       lambertian(L));
        scene.commit();
        const Estimate e = irradiance(scene, T, {0, 1, 0}, 2000);
        INFO("offset " << offset << ": E = " << e.mean << " +- " << e.stderr_ << ", expected "
                       << expected);
        CHECK(within4Sigma(e, expected));
    }
}

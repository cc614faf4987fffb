// The image environment light (transport/environment_light.h) against closed forms, at 560 nm
// where CIE D65 is 1 by its definition (CIE 15:2004 table T.1 normalises D65 to 100 at 560 nm),
// so a map pixel of rgb (g, g, g) radiates g k W/m2/sr/nm there: the uplift of a grey is the flat
// reflectance g / 2m... times 2m (spectral/rgb_illuminant_table.h), exactly.
// Monte Carlo results: fixed seeds, within 4 standard errors of the closed form.
#include <catch2/catch.hpp>
#include <cmath>
#include <random>

#include "geometry/equal_area_sphere.h"
#include "geometry/sampling.h"
#include "geometry/shape.h"
#include "materials/diffuse.h"
#include "spectral/constants.h"
#include "transport/environment_light.h"
#include "transport/path_tracer.h"
#include "transport/sampler.h"
#include "transport/scene.h"

using namespace candela;

namespace {

constexpr double kLambda_nm = 560.0;

struct Est {
    double mean = 0, stderr_ = 0;
};
template <class F>
Est meanOf(int n, F f) {
    double s = 0, s2 = 0;
    for (int k = 0; k < n; ++k) {
        const double x = f(k);
        s += x, s2 += x * x;
    }
    const double m = s / n;
    return {m, std::sqrt(std::max(0.0, s2 / n - m * m) / (n - 1))};
}

// A grey image: value(x, y) in every channel.
template <class F>
EnvironmentImage greyImage(int w, int h, F value) {
    EnvironmentImage im;
    im.width = w, im.height = h;
    im.rgb.resize(static_cast<size_t>(w) * h * 3);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
            for (int c = 0; c < 3; ++c)
                im.rgb[(static_cast<size_t>(y) * w + x) * 3 + c] = value(x, y);
    return im;
}

std::unique_ptr<EnvironmentLight> makeEnv(EnvironmentImage im, EnvironmentMapping m,
                                          const EnvironmentFrame& f, double k) {
    return std::make_unique<EnvironmentLight>(std::move(im), m, f, k, 360, 830);
}

Est irradiance(const Scene& scene, const Vec3& p, const Vec3& n, int spp, uint64_t seed) {
    const PathTracer tracer(scene, PathSettings{});
    const SampledWavelengths wl = SampledWavelengths::fixed(kLambda_nm);
    return meanOf(spp, [&](int k) {
        auto rng = Sampler::independent(seed, 0, static_cast<uint64_t>(k));
        return static_cast<double>(tracer.irradiance(p, normalize(n), wl, rng, false)[0]);
    });
}

const EnvironmentFrame kYUp = environmentFrameFromUp({0, 1, 0}, 0);

}  // namespace

TEST_CASE("environment frame: documented directions of the latlong image", "[analytic]") {
    // up +y, rotate 0 (Mitsuba 3's convention): left edge -z, a quarter across +x, middle +z,
    // three quarters -x; top row +y. An 8 x 4 map, pixel value = its index, read back by lookup.
    const auto light = makeEnv(greyImage(8, 4, [](int x, int y) { return float(y * 8 + x + 1); }),
                               EnvironmentMapping::LatLong, kYUp, 1.0);
    const SampledWavelengths wl = SampledWavelengths::fixed(kLambda_nm);
    auto pixelValue = [&](const Vec3& d) { return light->radiance(normalize(d), wl)[0]; };
    // Just above the horizon (row 1), a little to the right of each named direction.
    CHECK(pixelValue({0.1, 0.2, -1}) == Approx(1 * 8 + 0 + 1));    // -z: column 0
    CHECK(pixelValue({1, 0.2, 0.1}) == Approx(1 * 8 + 2 + 1));     // +x: column 2 of 8
    CHECK(pixelValue({-0.1, 0.2, 1}) == Approx(1 * 8 + 4 + 1));    // +z: column 4
    CHECK(pixelValue({-1, 0.2, -0.1}) == Approx(1 * 8 + 6 + 1));   // -x: column 6
    CHECK(pixelValue({0.01, 1, -0.1}) == Approx(0 * 8 + 0 + 1));   // near +y: top row
    CHECK(pixelValue({0.01, -1, -0.1}) == Approx(3 * 8 + 0 + 1));  // near -y: bottom row
    // rotate_deg = 90 turns the map counter-clockwise seen from above: -z rotated by +90 deg
    // about +y is -x, so column 0 now starts at -x and runs clockwise, toward -z.
    const auto turned =
        makeEnv(greyImage(8, 4, [](int x, int y) { return float(y * 8 + x + 1); }),
                EnvironmentMapping::LatLong, environmentFrameFromUp({0, 1, 0}, 90), 1.0);
    CHECK(turned->radiance(normalize(Vec3(-1, 0.2, -0.1)), wl)[0] == Approx(1 * 8 + 0 + 1));
    // up +z: the left edge is -x, a quarter across +y (clockwise seen from +z), the top row +z.
    const auto zup =
        makeEnv(greyImage(8, 4, [](int x, int y) { return float(y * 8 + x + 1); }),
                EnvironmentMapping::LatLong, environmentFrameFromUp({0, 0, 1}, 0), 1.0);
    CHECK(zup->radiance(normalize(Vec3(-1, 0.1, 0.2)), wl)[0] == Approx(1 * 8 + 0 + 1));
    CHECK(zup->radiance(normalize(Vec3(0.1, 1, 0.2)), wl)[0] == Approx(1 * 8 + 2 + 1));
}

TEST_CASE("environment: a constant map is the uniform dome (furnace)", "[statistical]") {
    // rgb (1,1,1) everywhere, k = 2.5: L = 2.5 W/m2/sr/nm at 560 nm from every direction.
    // An albedo-1 sphere reflects L exactly (L_o = int (1/pi) L cos dw = L); an irradiance
    // sensor in the open reads E = pi L; both with zero variance only if every estimator is
    // exact, so check against the standard error instead.
    for (EnvironmentMapping mapping :
         {EnvironmentMapping::LatLong, EnvironmentMapping::EqualArea}) {
        const int w = mapping == EnvironmentMapping::LatLong ? 32 : 16;
        Scene scene(SpectralSettings{360, 830, 4});
        const Material* white =
            scene.addMaterial(std::make_unique<DiffuseMaterial>(Spectrum::constant(1.0), 360, 830));
        scene.addShape(makeSphere({0, 0, 0}, 1.0, false), white);
        scene.addLight(makeEnv(greyImage(w, 16, [](int, int) { return 1.0f; }), mapping,
                               environmentFrameFromUp({0.3, 1, 0.2}, 17), 2.5));
        scene.commit();
        const PathTracer tracer(scene, PathSettings{});
        const SampledWavelengths wl = SampledWavelengths::fixed(kLambda_nm);
        const Est L = meanOf(4000, [&](int k) {
            auto rng = Sampler::independent(3, 1, static_cast<uint64_t>(k));
            Ray ray;
            ray.origin = {0, 0, 5};
            const double r = 0.95 * std::sqrt(rng.get1D()), phi = 2 * kPi * rng.get1D();
            ray.direction = normalize(Vec3(r * std::cos(phi), r * std::sin(phi), 0) - ray.origin);
            return static_cast<double>(tracer.radiance(ray, wl, rng)[0]);
        });
        CHECK(std::abs(L.mean - 2.5) <= 4 * L.stderr_ + 1e-5);
        const Est E = irradiance(scene, {0, 3, 0}, {0, 1, 0}, 4000, 5);
        CHECK(std::abs(E.mean - kPi * 2.5) <= 4 * E.stderr_ + 1e-5);
        // A ray that misses everything reads the map itself.
        Ray miss;
        miss.origin = {0, 0, 5};
        miss.direction = {0, 0, 1};
        auto rng = Sampler::independent(1, 0, 0);
        CHECK(tracer.radiance(miss, wl, rng)[0] == Approx(2.5).epsilon(1e-6));
    }
}

TEST_CASE("environment: bright above the horizon only", "[statistical]") {
    // Latlong, top half 1, bottom half 0, k = 1: E = pi L on a plane facing up, 0 facing down,
    // and on a vertical plane pi/2 (half the hemisphere's projected solid angle: int over the
    // quarter sphere of cos = pi/2).
    Scene scene(SpectralSettings{360, 830, 4});
    scene.addLight(makeEnv(greyImage(64, 32, [](int, int y) { return y < 16 ? 1.0f : 0.0f; }),
                           EnvironmentMapping::LatLong, kYUp, 1.0));
    scene.commit();
    const Est up = irradiance(scene, {0, 0, 0}, {0, 1, 0}, 4000, 11);
    CHECK(std::abs(up.mean - kPi) <= 4 * up.stderr_ + 1e-6);
    const Est down = irradiance(scene, {0, 0, 0}, {0, -1, 0}, 1000, 12);
    CHECK(down.mean == 0.0);
    const Est side = irradiance(scene, {0, 0, 0}, {1, 0, 0}, 8000, 13);
    CHECK(std::abs(side.mean - kPi / 2) <= 4 * side.stderr_);
}

TEST_CASE("environment: radiance proportional to cos theta above the horizon", "[statistical]") {
    // L(theta) = L0 cos theta for theta < pi/2 gives E = int L0 cos^2 theta dw = 2 pi L0 / 3 on
    // an up-facing plane. Each row holds the mean of cos theta weighted by cos theta over its
    // band, (c0^3 - c1^3)/3 / ((c0^2 - c1^2)/2) with c = cos at the row's edges, so the map's
    // own E is that integral exactly (not just in the limit of many rows).
    const int h = 24;
    auto rowValue = [&](int y) -> float {
        const double c0 = std::cos(kPi * y / h), c1 = std::cos(kPi * (y + 1) / h);
        if (y >= h / 2) return 0.0f;
        return static_cast<float>(((c0 * c0 * c0 - c1 * c1 * c1) / 3) / ((c0 * c0 - c1 * c1) / 2));
    };
    const double L0 = 3.0;
    Scene scene(SpectralSettings{360, 830, 4});
    scene.addLight(makeEnv(greyImage(48, h, [&](int, int y) { return rowValue(y); }),
                           EnvironmentMapping::LatLong, environmentFrameFromUp({0, 0, 1}, 0), L0));
    scene.commit();
    const Est E = irradiance(scene, {0, 0, 0}, {0, 0, 1}, 4000, 21);
    CHECK(std::abs(E.mean - 2 * kPi * L0 / 3) <= 4 * E.stderr_);
}

TEST_CASE("environment: illuminance of the map's upper hemisphere by closed forms", "[analytic]") {
    // Constant 1 on latlong: the photometric content is K_m int V D65 = that of D65 times pi.
    // Check the ratio photometric(map)/photometric(D65) = pi exactly for latlong (the row
    // integrals are exact) and to the horizon sub-sampling for equal-area.
    const double lo = 360, hi = 830;
    const EnvironmentIlluminance ll = environmentUpperIlluminance(
        greyImage(16, 8, [](int, int) { return 1.0f; }), EnvironmentMapping::LatLong, lo, hi);
    const EnvironmentIlluminance ea = environmentUpperIlluminance(
        greyImage(32, 32, [](int, int) { return 1.0f; }), EnvironmentMapping::EqualArea, lo, hi);
    // rgb (1,1,1) is D65, so per unit of D65's luminance (radiometric: of its integral):
    const EnvironmentIlluminance one = environmentUpperIlluminance(
        greyImage(1, 2, [](int, int y) { return y == 0 ? 1.0f : 0.0f; }),
        EnvironmentMapping::LatLong, lo, hi);  // the upper hemisphere in one pixel: pi x D65
    CHECK(ll.photometric_lx / one.photometric_lx == Approx(1.0).epsilon(1e-12));
    CHECK(ll.radiometric_W_m2 / one.radiometric_W_m2 == Approx(1.0).epsilon(1e-12));
    CHECK(ea.photometric_lx / one.photometric_lx == Approx(1.0).epsilon(2e-3));
    // D65 at 5 nm: K_m int V D65 over 360-830 = 683.002 x sum(ybar D65) x 5 nm; the CIE's
    // sum ybar D65 (5 nm, 360-830, D65(560) = 100) is 2113.3 (CIE 15 normalisation constant
    // k = 100 / 2113.3 ... = 0.0473), so per D65(560) = 1 it is 683.002 x 105.67 = 72170 lm.
    CHECK(one.photometric_lx / kPi == Approx(683.002 * 105.67).epsilon(2e-3));
    // Radiometric, pinned to the published table: D65 at 5 nm (CIE 15:2004 table T.1, as in
    // data/cie/illuminant-d65.csv), 360-830 nm, by the trapezoid rule, divided by D65(560) =
    // 100: int D65 dl = 391.342 nm. Over the upper hemisphere (int cos dw = pi):
    // E = pi x 391.342 = 1229.44 W/m2, for the one-pixel map and for the constant latlong map.
    CHECK(one.radiometric_W_m2 == Approx(kPi * 391.342).epsilon(1e-4));
    CHECK(ll.radiometric_W_m2 == Approx(kPi * 391.342).epsilon(1e-4));
}

TEST_CASE("environment sampling: pdf per sr is the pixel's luminance over the map's total",
          "[analytic]") {
    // Independent of the sampler: pdf(w) = Y_p / sum_q (Y_q Omega_q) for w inside pixel p, with
    // Y the Rec.709 luminance of the pixel's linear rgb (ITU-R BT.709: Y = 0.2126 R + 0.7152 G +
    // 0.0722 B) and Omega the pixel's solid angle by the mapping's closed form: latlong
    // (2 pi / w)(cos theta0 - cos theta1) with theta = pi y / h at the row edges, equal-area
    // 4 pi / N^2. Directions at the pixel centres, by the mappings documented in
    // environment_light.h (latlong by hand, equal-area through geometry/equal_area_sphere.h).
    for (EnvironmentMapping mapping :
         {EnvironmentMapping::LatLong, EnvironmentMapping::EqualArea}) {
        const bool latlong = mapping == EnvironmentMapping::LatLong;
        const int w = latlong ? 16 : 8, h = 8;
        std::mt19937_64 gen(7);
        std::uniform_real_distribution<float> uni(0.0f, 2.0f);
        EnvironmentImage im;
        im.width = w, im.height = h;
        im.rgb.resize(static_cast<size_t>(w) * h * 3);
        for (float& c : im.rgb) c = uni(gen);
        im.rgb[(3 * w + 5) * 3 + 1] = 30.0f;  // one bright green pixel
        auto Y = [&](int x, int y) {
            const float* c = &im.rgb[(static_cast<size_t>(y) * w + x) * 3];
            return 0.2126 * c[0] + 0.7152 * c[1] + 0.0722 * c[2];
        };
        auto omega_sr = [&](int y) {
            if (!latlong) return 4 * kPi / (w * h);
            return 2 * kPi / w * (std::cos(kPi * y / h) - std::cos(kPi * (y + 1) / h));
        };
        double total = 0;
        for (int y = 0; y < h; ++y)
            for (int x = 0; x < w; ++x) total += Y(x, y) * omega_sr(y);
        const EnvironmentFrame frame = environmentFrameFromUp({0.3, 0.8, -0.5}, 33);
        const auto light = makeEnv(im, mapping, frame, 1.0);
        for (int y = 0; y < h; ++y)
            for (int x = 0; x < w; ++x) {
                const double u = (x + 0.5) / w, v = (y + 0.5) / h;
                Vec3 w_map;
                if (latlong) {
                    const double theta = kPi * v, phi = 2 * kPi * u;
                    w_map = {std::sin(theta) * std::sin(phi), -std::sin(theta) * std::cos(phi),
                             std::cos(theta)};
                } else {
                    w_map = equalAreaSquareToSphere(SquarePoint{u, v});
                }
                INFO("pixel " << x << ", " << y);
                // BT.709 rounds the weights to 4 digits; Candela takes them from its Rec.709
                // matrix (0.212639, 0.715169, 0.072192): they agree to 2e-4 relative.
                CHECK(light->pdf(frame.toWorld(w_map)) == Approx(Y(x, y) / total).epsilon(5e-4));
            }
    }
}

TEST_CASE("environment sampling: chi-square against its pdf", "[statistical]") {
    // A random map with a bright patch, tilted frame, both mappings. Directions are binned on a
    // world-space grid (uniform in z and phi, not aligned with the map's pixels); the expected
    // count of a bin is the pdf integrated over it on a 24 x 24 midpoint grid.
    for (EnvironmentMapping mapping :
         {EnvironmentMapping::LatLong, EnvironmentMapping::EqualArea}) {
        std::mt19937_64 gen(42);
        std::uniform_real_distribution<float> uni(0.0f, 1.0f);
        const int w = mapping == EnvironmentMapping::LatLong ? 24 : 12, h = 12;
        EnvironmentImage im = greyImage(
            w, h, [&](int x, int y) { return (x == 3 && y == 4) ? 40.0f : uni(gen) * uni(gen); });
        for (size_t i = 0; i < im.rgb.size(); i += 3) im.rgb[i] *= 0.5f;  // coloured
        const auto light =
            makeEnv(std::move(im), mapping, environmentFrameFromUp({0.3, 0.8, -0.5}, 33), 1.0);
        const int nz = 16, nphi = 32, n = 400000;
        std::vector<double> observed(nz * nphi, 0.0), expected(nz * nphi, 0.0);
        auto bin = [&](const Vec3& d) {
            const int iz = std::clamp(static_cast<int>((d.z + 1) / 2 * nz), 0, nz - 1);
            double phi = std::atan2(d.y, d.x);
            if (phi < 0) phi += 2 * kPi;
            const int ip = std::clamp(static_cast<int>(phi / (2 * kPi) * nphi), 0, nphi - 1);
            return iz * nphi + ip;
        };
        const SampledWavelengths wl = SampledWavelengths::fixed(kLambda_nm);
        std::uniform_real_distribution<double> u01(0.0, 1.0);
        for (int k = 0; k < n; ++k) {
            const LightSample s = light->sample({0, 0, 0}, {0, 0, 1}, wl, u01(gen), u01(gen),
                                                LightSampling::SolidAngle);
            REQUIRE(s.pdf > 0);
            REQUIRE(std::abs(length(s.wi) - 1) < 1e-9);
            REQUIRE(s.pdf == light->pdf(s.wi));
            observed[bin(s.wi)] += 1;
        }
        const int sub = 24;
        double total = 0;
        for (int iz = 0; iz < nz; ++iz)
            for (int ip = 0; ip < nphi; ++ip) {
                double sum = 0;
                for (int a = 0; a < sub; ++a)
                    for (int b = 0; b < sub; ++b) {
                        const double z = -1 + 2 * (iz + (a + 0.5) / sub) / nz;
                        const double phi = 2 * kPi * (ip + (b + 0.5) / sub) / nphi;
                        const double r = std::sqrt(1 - z * z);
                        sum += light->pdf({r * std::cos(phi), r * std::sin(phi), z});
                    }
                const double cell_sr = 4 * kPi / (nz * nphi);
                expected[iz * nphi + ip] = sum / (sub * sub) * cell_sr;
                total += expected[iz * nphi + ip];
            }
        CHECK(total == Approx(1.0).epsilon(2e-3));  // the pdf integrates to 1
        double chi2 = 0;
        int dof = -1;
        double pool_o = 0, pool_e = 0;
        for (int i = 0; i < nz * nphi; ++i) {
            const double e = expected[i] * n;
            if (e < 5) {
                pool_o += observed[i], pool_e += e;
                continue;
            }
            chi2 += (observed[i] - e) * (observed[i] - e) / e;
            ++dof;
        }
        if (pool_e >= 5) chi2 += (pool_o - pool_e) * (pool_o - pool_e) / pool_e, ++dof;
        // The midpoint integration is good to ~1e-3 of a bin: far below the counts' noise.
        // Wilson-Hilferty: chi2/dof ~ normal(1 - 2/(9 dof), 2/(9 dof)); accept below 5 sigma.
        const double zscore =
            (std::cbrt(chi2 / dof) - (1 - 2.0 / (9 * dof))) / std::sqrt(2.0 / (9 * dof));
        INFO("chi2 " << chi2 << " dof " << dof << " z " << zscore);
        CHECK(zscore < 5.0);
    }
}

TEST_CASE("environment: a small sun, NEE with MIS against BSDF sampling alone", "[statistical]") {
    // Latlong 64 x 32 map, up +y: a dim sky 0.2 above the horizon and one sun pixel of 5e3 in
    // row 5 (theta in [5 pi/32, 6 pi/32]). E on an up-facing plane, exactly, is
    //   0.2 pi + 5e3 x (2 pi / 64) x (sin^2(6 pi/32) - sin^2(5 pi/32)) / 2
    // (a latlong pixel's int cos theta dw). The path tracer's NEE + MIS estimate must agree within
    // its standard error, and the BSDF-only estimate (cosine sampling, E = pi L(w)) must have a
    // far larger standard error at the same sample count.
    const int w = 64, h = 32;
    const double sky = 0.2, sun = 5e3;
    Scene scene(SpectralSettings{360, 830, 4});
    scene.addLight(makeEnv(greyImage(w, h,
                                     [&](int x, int y) {
                                         if (x == 20 && y == 5) return float(sun);
                                         return y < h / 2 ? float(sky) : 0.0f;
                                     }),
                           EnvironmentMapping::LatLong, kYUp, 1.0));
    scene.commit();
    const double s0 = std::sin(5 * kPi / 32), s1 = std::sin(6 * kPi / 32);
    const double exact = sky * kPi + (sun - sky) * (2 * kPi / w) * (s1 * s1 - s0 * s0) / 2;
    const int n = 4000;
    const Est mis = irradiance(scene, {0, 0, 0}, {0, 1, 0}, n, 31);
    INFO("exact " << exact << " MIS " << mis.mean << " +- " << mis.stderr_);
    CHECK(std::abs(mis.mean - exact) <= 4 * mis.stderr_);
    const EnvironmentLight& env = *scene.environments().at(0);
    const SampledWavelengths wl = SampledWavelengths::fixed(kLambda_nm);
    const Frame frame = Frame::fromNormal({0, 1, 0});
    const Est bsdf = meanOf(n, [&](int k) {
        auto rng = Sampler::independent(32, 0, static_cast<uint64_t>(k));
        const Sample2D u = rng.get2D();
        const Vec3 d = frame.toWorld(sampleCosineHemisphere(u.u, u.v));
        return kPi * env.radiance(d, wl)[0];  // E estimate: L cos / (cos / pi)
    });
    INFO("BSDF only " << bsdf.mean << " +- " << bsdf.stderr_);
    CHECK(mis.stderr_ < bsdf.stderr_ / 10);
    CHECK(mis.stderr_ < 0.01 * exact);
}

// The materials inside the path tracer, checked against closed forms: energy conservation at path
// level (furnaces of glass, mirrors, coatings), Beer-Lambert inside an absorbing dielectric, thin
// panes in front of delta and area lights, a dispersing prism's deviation, and a mirror's image of
// a Lambertian disk. Monte Carlo results must lie within 4 of their own standard errors of the
// closed form AND have a standard error below a small fraction of it (so a biased result cannot
// pass by being noisy); fixed seeds. Deterministic paths are checked to rounding. The whole file
// runs in about 1.5 s at -O2 on one core.
#include <catch2/catch.hpp>
#include <cmath>
#include <memory>
#include <optional>
#include <vector>

#include "geometry/shape.h"
#include "materials/coated_diffuse.h"
#include "materials/conductor.h"
#include "materials/dielectric.h"
#include "materials/dispersion.h"
#include "materials/named_materials.h"
#include "materials/thin_dielectric.h"
#include "path_estimates.h"
#include "spectral/constants.h"
#include "transport/path_tracer.h"
#include "transport/scene.h"
#include "transport/sensor.h"

using namespace candela;
using candela::test::Estimate;
using candela::test::sampleMean;

namespace {

constexpr double kMinNm = 360.0, kMaxNm = 830.0;
constexpr double kSigmas = 4.0;  // MC results within this many standard errors

SpectralSettings visible() { return SpectralSettings{kMinNm, kMaxNm, 4}; }

SpectrumTextureRef constant(double v) { return constantTexture(v, kMinNm, kMaxNm); }

// A mirror with F = 1 to 4e-12: |eta + i k|, k = 1e6 gives R = ((n-1)^2 + k^2)/((n+1)^2 + k^2).
std::unique_ptr<Material> perfectMirror(double alpha = 0.0) {
    return std::make_unique<ConductorMaterial>(constant(1.0), constant(1e6),
                                               TrowbridgeReitz(alpha, alpha), std::nullopt);
}

std::unique_ptr<Material> glass(double n, double alpha = 0.0) {
    return std::make_unique<DielectricMaterial>(constant(n), 1.0, TrowbridgeReitz(alpha, alpha),
                                                nullptr, std::nullopt);
}

// |mean - expected| <= k sigma, and sigma <= max_rel_stderr |expected|. The floor of 1e-6
// relative covers float rounding of estimates whose samples are all equal (sigma = 0).
void checkEstimate(const Estimate& e, double expected, double max_rel_stderr) {
    INFO("measured " << e.mean << " +- " << e.stderr_ << ", expected " << expected << " ("
                     << (e.mean - expected) / std::max(e.stderr_, 1e-300) << " sigma)");
    CHECK(std::abs(e.mean - expected) <= kSigmas * e.stderr_ + 1e-6 * std::abs(expected));
    CHECK(e.stderr_ <= max_rel_stderr * std::abs(expected));
}

// A ray from (0, 0, 5) at a uniformly chosen point of the disc of radius 0.99 R in the plane z = 0:
// it hits the sphere of radius R at the origin, at every incidence angle up to nearly grazing.
Ray rayAtSphere(Sampler& rng, double R) {
    Ray ray;
    ray.origin = {0, 0, 5};
    const double r = 0.99 * R * std::sqrt(rng.get1D()), phi = 2 * kPi * rng.get1D();
    ray.direction = normalize(Vec3(r * std::cos(phi), r * std::sin(phi), 0) - ray.origin);
    return ray;
}

// A unit sphere of `material` under a uniform dome of radiance 1 W/m2/sr/nm.
struct Furnace {
    Scene scene{visible()};
    explicit Furnace(std::unique_ptr<Material> material) {
        const Material* m = scene.addMaterial(std::move(material));
        scene.addShape(makeSphere({0, 0, 0}, 1.0, false), m);
        scene.addLight(std::make_unique<DomeLight>(Spectrum::constant(1.0), kMinNm, kMaxNm));
        scene.commit();
    }
};

// Long paths must not be cut: 200 bounces (a glass sphere's internal reflections die out
// geometrically with F^k, far below 1e-6 by then).
PathSettings longPaths() {
    PathSettings s;
    s.max_depth = 200;
    return s;
}

// Radiance of the furnace's sphere at 550 nm, lane 0, over n rays.
Estimate furnaceRadiance(const Scene& scene, int n, uint64_t seed) {
    const PathTracer tracer(scene, longPaths());
    const SampledWavelengths wl = SampledWavelengths::fixed(550);
    return sampleMean(n, [&](int k) {
        auto rng = Sampler::independent(seed, 1, static_cast<uint64_t>(k));
        return static_cast<double>(tracer.radiance(rayAtSphere(rng, 1.0), wl, rng)[0]);
    });
}

// Born and Wolf (Principles of Optics, section 1.5.2) for an interface from index 1 into n at
// incidence cos_i, intensity reflectances of the two polarisations:
//   r_s = ((cos_i - n cos_t) / (cos_i + n cos_t))^2,
//   r_p = ((n cos_i - cos_t) / (n cos_i + cos_t))^2.
// A pane of thickness d sums the incoherent multiple reflections between its two faces, with
// tau = exp(-sigma_a d / cos_t) the internal transmittance of one crossing (Beer-Lambert along
// the refracted path):
//   T = sum over s, p of 1/2 (1 - r)^2 tau / (1 - r^2 tau^2)   ( = 1/2 (1 - r) / (1 + r) clear).
double paneTransmittance(double cos_i, double n, double sigma_a_per_m = 0, double thickness_m = 0) {
    const double sin2_t = (1 - cos_i * cos_i) / (n * n), cos_t = std::sqrt(1 - sin2_t);
    const double rs = std::pow((cos_i - n * cos_t) / (cos_i + n * cos_t), 2);
    const double rp = std::pow((n * cos_i - cos_t) / (n * cos_i + cos_t), 2);
    const double tau = std::exp(-sigma_a_per_m * thickness_m / cos_t);
    double t = 0;
    for (double r : {rs, rp}) t += 0.5 * (1 - r) * (1 - r) * tau / (1 - r * r * tau * tau);
    return t;
}

// The same clear pane's reflectance: R = sum over s, p of 1/2 (r + (1 - r)^2 r / (1 - r^2))
// ( = 1/2 2 r / (1 + r) each), so that R + T = 1.
double paneReflectance(double cos_i, double n) {
    const double sin2_t = (1 - cos_i * cos_i) / (n * n), cos_t = std::sqrt(1 - sin2_t);
    const double rs = std::pow((cos_i - n * cos_t) / (cos_i + n * cos_t), 2);
    const double rp = std::pow((n * cos_i - cos_t) / (n * cos_i + cos_t), 2);
    return rs / (1 + rs) + rp / (1 + rp);
}

// 2 pi int_0^theta_max g(theta) cos(theta) sin(theta) dtheta by Simpson's rule (2000 intervals):
// the irradiance from a coaxial Lambertian disk of unit radiance seen under theta_max, through
// (or reflected by) something with angular factor g.
template <class G>
double weightedDiskIrradiance(double theta_max, G g) {
    const int m = 2000;
    double sum = 0;
    for (int i = 0; i <= m; ++i) {
        const double th = theta_max * i / m;
        const double w = (i == 0 || i == m) ? 1 : (i % 2 ? 4 : 2);
        sum += w * g(th) * std::cos(th) * std::sin(th);
    }
    return 2 * kPi * sum * theta_max / (3.0 * m);
}

// Schott N-BK7, written out here independently of the product's tables (SCHOTT optical glass
// catalogue): n^2 = 1 + sum B_i L^2 / (L^2 - C_i), L in um.
double nbk7Index(double lambda_nm) {
    const double B[3] = {1.03961212, 0.231792344, 1.01046945};
    const double C[3] = {0.00600069867, 0.0200179144, 103.560653};  // um^2
    const double L2 = std::pow(lambda_nm * 1e-3, 2);
    double n2 = 1;
    for (int i = 0; i < 3; ++i) n2 += B[i] * L2 / (L2 - C[i]);
    return std::sqrt(n2);
}

}  // namespace

// ------------------------------------------------------------------------------------------------
// 1. Energy at path level: lossless objects under a uniform dome vanish (L_o = L_dome = 1).
// ------------------------------------------------------------------------------------------------

TEST_CASE("furnace: a lossless smooth glass sphere renders the dome radiance", "[statistical]") {
    // Every path refracts and reflects with weights (1 - F)/(1 - F) / eta^2 and F/F, the eta^2
    // factors cancel on leaving, so each escaping path carries exactly 1; the only noise is
    // Russian roulette (q = 0.95 from the third bounce, weight 1/q), which is unbiased.
    for (double n : {1.5, 2.4}) {
        Furnace f(glass(n));
        const Estimate e = furnaceRadiance(f.scene, 100000, 11);
        INFO("n = " << n);
        checkEstimate(e, 1.0, 0.001);
    }
}

TEST_CASE("furnace: a dispersive N-BK7 sphere integrates to 470 L over 360-830 nm",
          "[statistical]") {
    // Wavelengths from the scene's sampler; the first hit disperses, so each path keeps its hero
    // lane alone (estimator weight 1 / pdf_0, the others 0). int_360^830 L dl = 470 L for L = 1.
    const NamedGlass bk7 = namedGlass("N-BK7");
    Furnace f(std::make_unique<DielectricMaterial>(
        constantTexture(sellmeierSpectrum(bk7.coefficients), kMinNm, kMaxNm, false), 1.0,
        TrowbridgeReitz(0, 0), nullptr, std::nullopt));
    const PathTracer tracer(f.scene, longPaths());
    int hero_only = 0;
    const int n = 100000;
    const Estimate e = sampleMean(n, [&](int k) {
        auto rng = Sampler::independent(12, 2, static_cast<uint64_t>(k));
        SampledWavelengths wl = f.scene.wavelengthSampler().sample(rng.get1D());
        const SampledSpectrum L = tracer.radiance(rayAtSphere(rng, 1.0), wl, rng);
        hero_only += wl.secondaryTerminated() ? 1 : 0;
        const SampledSpectrum w = wl.estimatorWeight();
        double sum = 0;
        for (int i = 0; i < SampledSpectrum::N; ++i) sum += double(w[i]) * L[i];
        return sum;  // W/m2/sr over the range
    });
    CHECK(hero_only == n);  // every ray hits the glass
    checkEstimate(e, 470.0, 0.003);
}

TEST_CASE("furnace: a smooth mirror with F = 1 renders the dome radiance", "[analytic]") {
    // One delta reflection, weight F / pdf = F = 1 - 4e-12; the reflected ray escapes (convex).
    Furnace f(perfectMirror());
    const PathTracer tracer(f.scene, longPaths());
    for (int k = 0; k < 200; ++k) {
        auto rng = Sampler::independent(13, 3, static_cast<uint64_t>(k));
        const SampledSpectrum L =
            tracer.radiance(rayAtSphere(rng, 1.0), SampledWavelengths::fixed(550), rng);
        REQUIRE(L[0] == Approx(1.0).epsilon(1e-6));
    }
}

TEST_CASE("furnace: coated diffuse with albedo 1 renders the dome radiance", "[statistical]") {
    // coated_diffuse.h: int (f_spec + f_d) cos dwi = E + (1 - E)(1 - Fbar)/(1 - rho Fbar) = 1 for
    // rho = 1, smooth or rough coating; under L = 1 the sphere reflects L_o = 1. (The specular
    // sample uses the exact F while the diffuse lobe uses E tabulated at 32 cosines: for the
    // smooth coating that leaves 1 + mean(F - E_table) = 1 - 1.1e-4 over these rays, well inside
    // 4 sigma = 1.4e-3.)
    for (double alpha : {0.0, 0.3}) {
        Furnace f(std::make_unique<CoatedDiffuseMaterial>(constant(1.0), constant(1.5), alpha,
                                                          std::nullopt, kMinNm, kMaxNm));
        const Estimate e = furnaceRadiance(f.scene, 100000, 14);
        INFO("coating roughness " << alpha);
        checkEstimate(e, 1.0, 0.001);
    }
}

namespace {

// Mean over the rays of rayAtSphere of the single-scattering albedo of GGX with F = 1,
//   E(mu_o) = int D(wh) G2(wo, wi) / (4 mu_o) dwi   (Walter et al. 2007; Heitz 2014, G2 height-
// correlated), written out here from the formulas, by the midpoint rule: 48 ray radii, 256 x 256
// directions over the half hemisphere (symmetric in phi). Converged to 1e-5 (checked against
// 200 x 1024 x 1024). A ray aimed at radius r of the disc at z = 0 from (0, 0, 5) passes the unit
// sphere's centre at b = 5 r / sqrt(r^2 + 25), so it meets the sphere at mu_o = sqrt(1 - b^2).
double ggxFurnaceRadiance(double alpha) {
    const double a2 = alpha * alpha;
    auto lambda = [a2](double mu) {
        return 0.5 * (-1 + std::sqrt(1 + a2 * (1 - mu * mu) / (mu * mu)));
    };
    auto D = [a2](double cos_h) {
        const double t = cos_h * cos_h * (a2 - 1) + 1;
        return a2 / (kPi * t * t);
    };
    const int nu = 48, nc = 256, nphi = 256;
    double L = 0;
    for (int iu = 0; iu < nu; ++iu) {
        const double r = 0.99 * std::sqrt((iu + 0.5) / nu), b = 5 * r / std::sqrt(r * r + 25);
        const double mu_o = std::sqrt(1 - b * b), sin_o = b;
        double E = 0;
        for (int i = 0; i < nc; ++i) {
            const double mu_i = (i + 0.5) / nc, sin_i = std::sqrt(1 - mu_i * mu_i);
            const double G = 1 / (1 + lambda(mu_o) + lambda(mu_i));
            for (int j = 0; j < nphi; ++j) {
                const double phi = kPi * (j + 0.5) / nphi;
                const Vec3 h(sin_o + sin_i * std::cos(phi), sin_i * std::sin(phi), mu_o + mu_i);
                E += D(h.z / length(h)) * G;
            }
        }
        L += E * 2 * kPi / (double(nc) * nphi) / (4 * mu_o) / nu;  // dwi = dmu_i dphi, 2 halves
    }
    return L;
}

}  // namespace

TEST_CASE("furnace: rough conductor and rough glass (alpha 0.3) lose energy, never gain it",
          "[statistical]") {
    // Single-scattering microfacet models drop the light that scatters between microfacets
    // several times (Heitz et al. 2016; GGX's long tail makes it ~15 % at alpha 0.3): 0.5 L <
    // L_o <= L. For the F = 1 conductor the loss is pinned by the quadrature above.
    struct Case {
        const char* name;
        std::unique_ptr<Material> material;
        double expected;  // NaN: bounds only
    };
    Case cases[2] = {{"conductor F=1", perfectMirror(0.3), ggxFurnaceRadiance(0.3)},
                     {"dielectric n=1.5", glass(1.5, 0.3), std::nan("")}};
    for (Case& c : cases) {
        Furnace f(std::move(c.material));
        const Estimate e = furnaceRadiance(f.scene, 100000, 15);
        INFO(c.name << ": L = " << e.mean << " +- " << e.stderr_);
        CHECK(e.mean <= 1.0 + kSigmas * e.stderr_);
        CHECK(e.mean > 0.5);
        CHECK(e.stderr_ < 0.002);
        if (!std::isnan(c.expected)) checkEstimate(e, c.expected, 0.002);
    }
}

TEST_CASE("enclosure furnace: NEE and MIS of glossy and coated materials add up to the closed form",
          "[statistical]") {
    // A sphere inside an emissive enclosure of radiance 1 (light-sampled, unlike the dome): a
    // white coated_diffuse reflects exactly what it receives, L_o = 1; smooth glass disappears.
    // The enclosure is a black, light-sampled "inside" sphere, so every vertex runs next-event
    // estimation with MIS against BSDF sampling.
    struct Case {
        const char* name;
        std::unique_ptr<Material> material;
    };
    Case cases[] = {
        {"smooth coated_diffuse",
         std::make_unique<CoatedDiffuseMaterial>(constant(1.0), constant(1.5), 0.0, std::nullopt,
                                                 kMinNm, kMaxNm)},
        {"rough coated_diffuse",
         std::make_unique<CoatedDiffuseMaterial>(constant(1.0), constant(1.5), 0.3, std::nullopt,
                                                 kMinNm, kMaxNm)},
        {"smooth glass", glass(1.5)},
    };
    for (Case& c : cases) {
        Scene scene{visible()};
        const Material* m = scene.addMaterial(std::move(c.material));
        scene.addShape(makeSphere({0, 0, 0}, 1.0, false), m);
        scene.addShape(makeSphere({0, 0, 0}, 10.0, true), nullptr,
                       Emission{Spectrum::constant(1.0), false});
        scene.commit();
        PathSettings ps;
        ps.max_depth = 200;
        const PathTracer tracer(scene, ps);
        const SampledWavelengths wl = SampledWavelengths::fixed(550);
        const Estimate e = sampleMean(100000, [&](int k) {
            auto rng = Sampler::independent(31, 7, static_cast<uint64_t>(k));
            return static_cast<double>(tracer.radiance(rayAtSphere(rng, 1.0), wl, rng)[0]);
        });
        INFO(c.name);
        checkEstimate(e, 1.0, 0.002);
    }
}

TEST_CASE("Beer-Lambert: an emitter inside absorbing glass is seen through exp(-sigma d)",
          "[statistical]") {
    // Glass sphere R = 1 (n = 1.5, sigma = 1/m) around a black emitter of radius 0.1 and L = 1 at
    // its centre, seen along a diameter: at normal incidence T = 1 - ((n-1)/(n+1))^2 = 0.96, the
    // radiance leaving the glass is T L / n^2 (n^2 L is invariant), and the 0.9 m of glass between
    // the emitter and the boundary transmit exp(-0.9 sigma). Reflections at the boundary (4 %)
    // lead nowhere (no other light), so L = 0.96 / 2.25 exp(-0.9).
    for (double sigma : {0.0, 1.0}) {
        Scene scene{visible()};
        const Material* m = scene.addMaterial(std::make_unique<DielectricMaterial>(
            constant(1.5), 1.0, TrowbridgeReitz(0, 0), sigma > 0 ? constant(sigma) : nullptr,
            std::nullopt));
        scene.addShape(makeSphere({0, 0, 0}, 1.0, false), m);
        scene.addShape(makeSphere({0, 0, 0}, 0.1, false), nullptr,
                       Emission{Spectrum::constant(1.0), false});
        scene.commit();
        Ray ray;
        ray.origin = {0, 0, 3};
        ray.direction = {0, 0, -1};
        const Estimate e = test::radianceAt550(scene, ray, 40000, 5, 0, PathSettings{});
        INFO("sigma " << sigma);
        checkEstimate(e, 0.96 / 2.25 * std::exp(-0.9 * sigma), 0.003);
    }
}

// ------------------------------------------------------------------------------------------------
// 2. Beer-Lambert inside an index-matched dielectric: no Fresnel, no bending, L = L_dome e^{-s l}.
// ------------------------------------------------------------------------------------------------

TEST_CASE("Beer-Lambert: a chord of length l through an absorbing sphere transmits exp(-sigma l)",
          "[analytic][statistical]") {
    const double R = 0.5, sigma_per_m = 2.0;
    Scene scene(visible());
    const Material* m = scene.addMaterial(std::make_unique<DielectricMaterial>(
        constant(1.0), 1.0, TrowbridgeReitz(0, 0), constant(sigma_per_m), std::nullopt));
    scene.addShape(makeSphere({0, 0, 0}, R, false), m);
    scene.addLight(std::make_unique<DomeLight>(Spectrum::constant(1.0), kMinNm, kMaxNm));
    scene.commit();
    const SampledWavelengths wl = SampledWavelengths::fixed(550);
    // Chords at impact parameter b: l = 2 sqrt(R^2 - b^2). The path's first segment inside starts
    // one ray offset (kRayOffset*: ~1.5e-5 m here) inside the entry point, so sigma l is short by
    // ~3e-5: a relative tolerance of 1e-4.
    uint64_t stream = 5;
    for (double b : {0.0, 0.3, 0.45}) {
        const double l = 2 * std::sqrt(R * R - b * b), expected = std::exp(-sigma_per_m * l);
        Ray ray;
        ray.origin = {b, 0, 3};
        ray.direction = {0, 0, -1};
        INFO("b = " << b << " m, chord " << l << " m, expected " << expected);
        {
            // Default roulette (from bounce 3): the two crossings are never rouletted, so every
            // sample is the same number.
            const PathTracer tracer(scene, longPaths());
            for (int k = 0; k < 16; ++k) {
                auto rng = Sampler::independent(21, 4, static_cast<uint64_t>(k));
                REQUIRE(tracer.radiance(ray, wl, rng)[0] == Approx(expected).epsilon(1e-4));
            }
        }
        {
            // Roulette from the first vertex on, below a throughput of 1: survival q = beta at
            // the exit (the entry, at beta = 1, is not gambled with), weight 1/q; the mean stays
            // exp(-sigma l).
            PathSettings s = longPaths();
            s.roulette_depth = 0;
            s.roulette_throughput = 1.0;
            // Each sample is 0 or 1 (Bernoulli, p = exp(-sigma l)): sigma/mean = sqrt((1-p)/(p N)).
            const Estimate e = test::radianceAt550(scene, ray, 100000, 22, stream++, s);
            checkEstimate(e, expected, 0.01);
        }
    }
}

TEST_CASE(
    "roulette spares paths that still carry their light: lossless glass in a flat dome is "
    "exactly the dome on every path",
    "[analytic]") {
    // A smooth sphere of n = 2.4 (F = 0.17 at normal incidence, so a third of the paths bounce
    // inside past the roulette depth) in a dome of 1 W/m2/sr/nm: a lossless dielectric is
    // invisible, and every path leaves with throughput 1 (the 1/n^2 radiance scaling in and n^2
    // out cancel). Roulette that gambled with such paths at 5% a bounce (survival capped at 0.95)
    // set about one path in 700 to 0 and the rest to 1/0.95^k: rare dark outliers, and sensors'
    // standard errors blind to them in runs that drew none.
    Scene scene(visible());
    scene.addShape(makeSphere({0, 0, 0}, 1.0, false), scene.addMaterial(glass(2.4)));
    scene.addLight(std::make_unique<DomeLight>(Spectrum::constant(1.0), kMinNm, kMaxNm));
    scene.commit();
    const PathTracer tracer(scene, PathSettings{});
    const SampledWavelengths wl = SampledWavelengths::fixed(550);
    for (double b : {0.0, 0.5, 0.9}) {
        Ray ray;
        ray.origin = {b, 0, 3};
        ray.direction = {0, 0, -1};
        double lo = 1e300, hi = -1e300;
        for (int k = 0; k < 20000; ++k) {
            auto rng = Sampler::independent(31, 7, static_cast<uint64_t>(k));
            const double v = tracer.radiance(ray, wl, rng)[0];
            lo = std::min(lo, v), hi = std::max(hi, v);
        }
        INFO("impact parameter " << b << " m: radiance from " << lo << " to " << hi);
        CHECK(lo == Approx(1.0).epsilon(1e-5));
        CHECK(hi == Approx(1.0).epsilon(1e-5));
    }
}

TEST_CASE("roulette still ends paths in a lossless enclosure: 32 bounces, then 5% a bounce",
          "[analytic][statistical]") {
    // Inside a closed perfect mirror (F = 1 to 4e-12) a path never loses throughput. Bounces 0-31
    // are never gambled with; from bounce 32 on each survives with 0.95, so the path reaches
    // 32 + K vertices with K geometric (p = 0.05): mean 52 closest-hit rays, sd sqrt(0.95)/0.05.
    Scene scene(visible());
    scene.addShape(makeSphere({0, 0, 0}, 1.0, true), scene.addMaterial(perfectMirror()));
    scene.commit();
    PathSettings s;
    s.max_depth = 100000;
    REQUIRE(s.lossless_roulette_depth == 32);
    const PathTracer tracer(scene, s);
    const SampledWavelengths wl = SampledWavelengths::fixed(550);
    Ray ray;
    ray.origin = {0.1, 0.2, 0};
    ray.direction = normalize(Vec3(0.3, -0.5, 0.8));
    const int n = 4000;
    const uint64_t before = PathTracer::raysTracedOnThisThread();
    for (int k = 0; k < n; ++k) {
        auto rng = Sampler::independent(32, 9, static_cast<uint64_t>(k));
        tracer.radiance(ray, wl, rng);
    }
    const double mean = static_cast<double>(PathTracer::raysTracedOnThisThread() - before) / n;
    const double se = std::sqrt(0.95) / 0.05 / std::sqrt(static_cast<double>(n));
    INFO("mean rays per path " << mean << ", expected 52 +- " << se);
    CHECK(std::abs(mean - 52.0) <= kSigmas * se);
}

// ------------------------------------------------------------------------------------------------
// 3. Thin panes between delta or area lights and an irradiance point.
// ------------------------------------------------------------------------------------------------

TEST_CASE("thin pane: a point light and the sun through a pane give E = E_0 cos T(theta)",
          "[analytic]") {
    const double n = 1.52, thickness_m = 0.006;
    for (double sigma_a_per_m : {0.0, 40.0})  // clear, and tinted (tau = 0.79 at 0 deg)
        for (double theta_deg : {0.0, 45.0, 60.0}) {
            const double t = theta_deg * kRadiansPerDegree, cos_t = std::cos(t);
            const double T = paneTransmittance(cos_t, n, sigma_a_per_m, thickness_m);
            // The sensor at the origin faces +z; a 10 m x 10 m pane lies in the plane z = 0.5 (its
            // normal along z, so the incidence angle on the pane equals that on the sensor); the
            // light is 2 m away at theta from the normal.
            const Vec3 to_light(std::sin(t), 0, cos_t);
            const double d_m = 2.0, I_W_sr_nm = 1.0, E_perp_W_m2_nm = 3.0;
            for (bool sun : {false, true}) {
                Scene scene(visible());
                const Material* pane = scene.addMaterial(std::make_unique<ThinDielectricMaterial>(
                    constant(n), thickness_m,
                    sigma_a_per_m > 0 ? constant(sigma_a_per_m) : nullptr));
                scene.addShape(makeRectangle({-5, -5, 0.5}, {10, 0, 0}, {0, 10, 0}), pane);
                if (sun)
                    scene.addLight(std::make_unique<DistantLight>(
                        -to_light, Spectrum::constant(E_perp_W_m2_nm), kMinNm, kMaxNm));
                else
                    scene.addLight(
                        std::make_unique<PointLight>(to_light * d_m, Spectrum::constant(I_W_sr_nm),
                                                     makeIsotropicDistribution(), kMinNm, kMaxNm));
                scene.commit();
                const double E0 = sun ? E_perp_W_m2_nm : I_W_sr_nm / (d_m * d_m);
                const double expected = E0 * cos_t * T;  // W/m2/nm
                INFO((sun ? "sun" : "point light")
                     << " at " << theta_deg << " deg, sigma_a " << sigma_a_per_m << "/m: T = " << T
                     << ", E = " << expected);
                const PathTracer tracer(scene, PathSettings{});

                // The exact delta term: factor g cos with one crossing at cos(theta) (the light's
                // true angle from the sensor point, though the shadow ray leaves from an offset
                // origin).
                std::vector<PaneCrossing> panes;
                const double g =
                    tracer.deltaDirectFactor(*scene.lights()[0], {0, 0, 0}, {0, 0, 1}, &panes);
                CHECK(g == Approx((sun ? 1.0 : 1.0 / (d_m * d_m)) * cos_t).epsilon(1e-9));
                REQUIRE(panes.size() == 1);
                CHECK(panes[0].cos_theta == Approx(cos_t).epsilon(1e-9));
                CHECK(panes[0].pane->shadowTransmittance(panes[0].cos_theta, 550.0) ==
                      Approx(T).epsilon(1e-9));

                // Path-traced irradiance with the delta light sampled: no other light, so no noise
                // (float lanes: 1e-6).
                for (int k = 0; k < 8; ++k) {
                    auto rng = Sampler::independent(31, 6, static_cast<uint64_t>(k));
                    const SampledSpectrum E = tracer.irradiance(
                        {0, 0, 0}, {0, 0, 1}, SampledWavelengths::fixed(550), rng, false);
                    REQUIRE(E[0] == Approx(expected).epsilon(1e-6));
                }

                // Sensors add the delta term exactly, integrated at 1 nm: 470 nm x E.
                SensorSpec spec;
                spec.name = "behind the pane";
                spec.normal = {0, 0, 1};
                spec.points = {{0, 0, 0}};
                SensorSettings settings;
                settings.spp = 4;
                const SensorResult r = evaluateSensors(scene, {spec}, settings).at(0);
                CHECK(r.radiometric[0] == Approx(expected * (kMaxNm - kMinNm)).epsilon(1e-7));
            }
        }
}

TEST_CASE("thin pane: an area light seen through a pane gives int L T(theta) cos dw",
          "[statistical]") {
    // A Lambertian disk of radius a facing down at height h above the sensor, a pane halfway.
    // Unobstructed: E_0 = pi L a^2 / (h^2 + a^2) (disk on axis). Through the pane (parallel to the
    // sensor plane, so the incidence on the pane is the sensor's theta):
    //   E = 2 pi L int_0^theta_max T(theta) cos(theta) sin(theta) dtheta,  tan theta_max = a / h,
    // by Simpson's rule. NEE shadow rays cross the pane weighted by T, BSDF-sampled paths go
    // through it as a filter; MIS must count each once (double counting would add up to E).
    const double a = 0.5, h = 1.0, L = 1.0, n = 1.52;
    const double expected = L * weightedDiskIrradiance(std::atan(a / h), [n](double th) {
                                return paneTransmittance(std::cos(th), n);
                            });
    const double E0 = kPi * L * a * a / (h * h + a * a);
    for (bool with_pane : {false, true}) {
        Scene scene(visible());
        if (with_pane) {
            const Material* pane = scene.addMaterial(
                std::make_unique<ThinDielectricMaterial>(constant(n), 0.006, nullptr));
            scene.addShape(makeRectangle({-5, -5, h / 2}, {10, 0, 0}, {0, 10, 0}), pane);
        }
        scene.addShape(makeDisk({0, 0, h}, {0, 0, -1}, a), nullptr,
                       Emission{Spectrum::constant(L), false});
        scene.commit();
        const Estimate e =
            test::irradianceAt550(scene, {0, 0, 0}, {0, 0, 1}, 100000, 32, 7, PathSettings{});
        INFO((with_pane ? "through the pane" : "unobstructed")
             << " (T(0) = " << paneTransmittance(1.0, n) << ")");
        checkEstimate(e, with_pane ? expected : E0, 0.003);
    }
}

TEST_CASE("rough glass and a panel on either side: int f L |cos| dw by Product and solid angle",
          "[statistical]") {
    // A rough glass boundary (n = 1.5 below the plane z = 0, GGX alpha 0.3) seen at a point p
    // from above or from below, and a 1 x 1 m panel (L = 1 W/m2/sr/nm) 3 m away facing p, above
    // the plane, below it, or straddling it: the panel reaches p by reflection, by transmission
    // or by both. One bounce (max_depth 1), so L_o = int f(wo, wi) L |cos theta_i| dw over the
    // panel, by the midpoint rule over its area (cos_l / d^2 dA), with the plane z = 0 on a cell
    // edge. f is the material's own eval (the BSDF is pinned to Walter et al. 2007 in
    // test_microfacet and test_dielectric); under test is the path estimate: R / h = 0.24 makes p
    // sample the panel by Product, two-sided because glass receives from both sides of its
    // normal, and a BSDF-sampled ray that hits the panel must take its MIS weight from the same
    // density. Product's standard errors here as a share of solid angle's (the variance ratio is
    // its square): 0.19-0.21 with the panel on the eye's side alone, 0.61 and 0.92 where it
    // straddles the plane, 0.93 and 0.71 through the boundary, 1.0 for the glossy cases, 1.35 for
    // the internal reflection near the critical angle, whose f the corners do not see.
    const Vec3 p(0.02, 0.01, 0);
    const double L = 1.0, d_panel = 3.0;
    const SampledWavelengths wl = SampledWavelengths::fixed(550);
    struct Case {
        const char* name;
        double alpha;
        Vec3 eye;        // above the plane (outside) or below it
        double panel_z;  // the panel's centre height
    };
    // The glossy cases look at a panel inside along its mirror image (total internal reflection)
    // or along its refraction (sin 63.7 deg = 1.5 sin 36.7 deg), where BSDF samples hit the panel
    // often and their MIS weights count: there a density in the MIS weight other than the one
    // sampled shows.
    const Case cases[] = {
        {"from outside, panel outside", 0.3, {-0.6, 0.01, 1.0}, 1.0},
        {"from outside, panel straddling", 0.3, {-0.6, 0.01, 1.0}, 0.3},
        {"from outside, panel inside", 0.3, {-0.6, 0.01, 1.0}, -4.0},
        {"from inside, panel inside", 0.3, {-0.6, 0.01, -1.0}, -1.0},
        {"from inside, panel far inside", 0.3, {-0.6, 0.01, -1.0}, -4.0},
        {"from inside, panel straddling", 0.3, {-0.6, 0.01, -1.0}, 0.3},
        {"from inside, panel outside", 0.3, {-0.6, 0.01, -1.0}, 1.0},
        {"glossy, from inside, its mirror image", 0.1, {-2.96, 0.01, -1.0}, -1.0},
        {"glossy, from outside, through the boundary", 0.1, {-0.876, 0.01, 0.443}, -4.0},
    };
    for (const Case& c : cases) {
        const std::unique_ptr<Material> rough_glass = glass(1.5, c.alpha);
        const Vec3 eye = c.eye;
        const Vec3 wo = normalize(eye - p);
        const double z0 = c.panel_z - 0.5;  // the panel's lower edge, on a cell edge below
        auto quadrature = [&](int cells) {
            double sum = 0;
            const double cell_m = 1.0 / cells;
            for (int i = 0; i < cells; ++i)
                for (int k = 0; k < cells; ++k) {
                    const Vec3 q(d_panel, -0.5 + (i + 0.5) * cell_m, z0 + (k + 0.5) * cell_m);
                    const Vec3 d = q - p;
                    const double r2 = dot(d, d);
                    const Vec3 wi = d / std::sqrt(r2);
                    // The boundary's frame is the world's up to a turn about z, which an
                    // isotropic BSDF does not feel.
                    const double f = rough_glass->eval(ShadingPoint{p}, wo, wi, wl)[0];
                    sum += f * L * std::abs(wi.z) * wi.x / r2 * cell_m * cell_m;  // cos_l = wi.x
                }
            return sum;
        };
        const double expected = quadrature(400);
        INFO(c.name << ": expected " << expected);
        REQUIRE(expected > 0);
        CHECK(quadrature(200) == Approx(expected).epsilon(2e-4));

        Scene scene{visible()};
        const Material* m = scene.addMaterial(glass(1.5, c.alpha));
        scene.addShape(makeRectangle({-0.1, -0.1, 0}, {0.2, 0, 0}, {0, 0.2, 0}), m);
        scene.addShape(makeRectangle({d_panel, -0.5, z0}, {0, 0, 1}, {0, 1, 0}), nullptr,
                       Emission{Spectrum::constant(L), false});
        scene.commit();
        Ray ray;
        ray.origin = eye;
        ray.direction = -wo;
        PathSettings ps;
        ps.max_depth = 1;
        double stderr_product = 0;
        for (const LightSampling how : {LightSampling::Product, LightSampling::SolidAngle}) {
            ps.before_diffuse = how;
            const Estimate e = test::radianceAt550(scene, ray, 200000, 9, 0, ps);
            INFO((how == LightSampling::Product ? "product" : "solid angle"));
            checkEstimate(e, expected, 0.004);
            if (how == LightSampling::Product) stderr_product = e.stderr_;
            // The rough cases with the panel 1 m off the plane on the eye's side: the receiver's
            // cosine is the integrand's shape there (0.21 and 0.19 of solid angle's error); a
            // glass vertex that left it out (as before ProductTwoSided) had solid angle's.
            if (how == LightSampling::SolidAngle && c.alpha == 0.3 && std::abs(c.panel_z) == 1.0 &&
                c.panel_z * c.eye.z > 0)
                CHECK(stderr_product < 0.5 * e.stderr_);
        }
    }
}

// ------------------------------------------------------------------------------------------------
// 4. Dispersion: a 60 degree N-BK7 prism separates the F, d and C lines by their deviations.
// ------------------------------------------------------------------------------------------------

namespace {

// A closed triangular prism, long axis z (|z| <= half_length), cross-section `corners` (x, y),
// every triangle wound so its normal points away from the centroid (outward).
std::unique_ptr<Shape> makePrism(const Vec3 corners[3], double half_length) {
    TriangleMesh mesh;
    for (double z : {-half_length, half_length})
        for (int i = 0; i < 3; ++i) mesh.positions.push_back({corners[i].x, corners[i].y, z});
    const Vec3 centroid = (corners[0] + corners[1] + corners[2]) / 3.0;
    auto add = [&](unsigned i, unsigned j, unsigned k) {
        const Vec3 &p = mesh.positions[i], &q = mesh.positions[j], &r = mesh.positions[k];
        const Vec3 c = (p + q + r) / 3.0;
        if (dot(cross(q - p, r - p), c - Vec3(centroid.x, centroid.y, 0)) < 0) std::swap(j, k);
        mesh.indices.insert(mesh.indices.end(), {i, j, k});
    };
    add(0, 1, 2);
    add(3, 4, 5);
    for (unsigned i = 0; i < 3; ++i) {
        const unsigned j = (i + 1) % 3;
        add(i, j, j + 3);
        add(i, j + 3, i + 3);
    }
    return makeMesh(std::move(mesh), "prism");
}

}  // namespace

TEST_CASE("dispersion: a 60 degree N-BK7 prism deviates F > d > C by Snell's law",
          "[statistical]") {
    // Geometry (cross-section in the x-y plane, prism along z): an equilateral prism, apex up,
    // side 0.1 m, turned to minimum deviation for the d line: light travels parallel to the base
    // inside, entering the left face at i_d = asin(n_d sin 30 deg), i.e. travelling at
    // alpha_in = i_d - 30 deg above +x. The source is a strip 1000 m away in direction -d_in,
    // 1.05 m tall (0.03 deg half-angle), so its light is collimated to 0.03 deg and the 1 cm
    // parallax of the prism is 1e-5 rad.
    //
    // Radiance meters behind the prism look back through it (light paths are reversible): a
    // meter at P looking along -d_out(phi) sees the source only when phi is the exit direction of
    // light from the source, alpha_in - delta(lambda). Scanning phi in 0.004 deg steps, the bright
    // band's centre gives the measured deviation. Expected: at fixed incidence i (A = 60 deg),
    //   delta = i + asin(n sin(A - asin(sin i / n))) - A,
    // which for the d line is the minimum deviation 2 asin(n sin(A/2)) - A, and for F and C
    // differs from their own minimum deviation by < 0.002 deg (delta is stationary there).
    const double A = 60 * kRadiansPerDegree, side_m = 0.1, height_m = side_m * std::sqrt(3.0) / 2;
    const Vec3 corners[3] = {
        {-side_m / 2, -height_m / 3, 0}, {side_m / 2, -height_m / 3, 0}, {0, 2 * height_m / 3, 0}};
    const Vec3 left_mid = (corners[0] + corners[2]) / 2.0,
               right_mid = (corners[1] + corners[2]) / 2.0;

    const double n_d = nbk7Index(587.6);
    const double i_d = std::asin(n_d * std::sin(A / 2));
    const double alpha_in = i_d - A / 2;
    const Vec3 d_in(std::cos(alpha_in), std::sin(alpha_in), 0);
    const double source_distance_m = 1000, source_half_angle = 0.03 * kRadiansPerDegree;

    Scene scene(visible());
    const NamedGlass bk7 = namedGlass("N-BK7");
    const Material* m = scene.addMaterial(std::make_unique<DielectricMaterial>(
        constantTexture(sellmeierSpectrum(bk7.coefficients), kMinNm, kMaxNm, false), 1.0,
        TrowbridgeReitz(0, 0), nullptr, std::nullopt));
    scene.addShape(makePrism(corners, 0.5), m);
    {
        const Vec3 centre = left_mid - d_in * source_distance_m;
        const Vec3 up(-d_in.y, d_in.x, 0);  // in-plane, perpendicular to the beam
        const double half_m = source_distance_m * std::tan(source_half_angle);
        scene.addShape(
            makeRectangle(centre - up * half_m - Vec3(0, 0, 1), up * (2 * half_m), Vec3(0, 0, 2)),
            nullptr, Emission{Spectrum::constant(1.0), true});
    }
    scene.commit();
    const PathTracer tracer(scene, PathSettings{});

    const double alpha_out_d = alpha_in - (2 * i_d - A);
    const Vec3 P = right_mid + Vec3(std::cos(alpha_out_d), std::sin(alpha_out_d), 0) * 0.2;

    struct Line {
        const char* name;
        double lambda_nm, schott_n;
    };
    const Line lines[3] = {{"F", 486.1, 1.522376}, {"d", 587.6, 1.516800}, {"C", 656.3, 1.514322}};
    double measured[3];
    for (int li = 0; li < 3; ++li) {
        const Line& line = lines[li];
        const double n = nbk7Index(line.lambda_nm);
        // The coefficients give the catalogue's indices, and the product's table holds them.
        CHECK(n == Approx(line.schott_n).margin(2e-6));
        CHECK(sellmeierIndex(bk7.coefficients, line.lambda_nm) == Approx(n).margin(1e-12));
        const double r1 = std::asin(std::sin(i_d) / n);
        const double delta = i_d + std::asin(n * std::sin(A - r1)) - A;
        const double delta_min = 2 * std::asin(n * std::sin(A / 2)) - A;
        CHECK(std::abs(delta - delta_min) < 0.002 * kRadiansPerDegree);

        const double phi0 = alpha_in - delta, step = 0.004 * kRadiansPerDegree;
        double sum_w = 0, sum_wphi = 0, lo = INFINITY, hi = -INFINITY;
        bool all_hero_only = true;
        for (int s = -100; s <= 100; ++s) {
            const double phi = phi0 + s * step;
            Ray ray;
            ray.origin = P;
            ray.direction = -Vec3(std::cos(phi), std::sin(phi), 0);
            double L = 0;
            for (int k = 0; k < 8; ++k) {
                auto rng = Sampler::independent(41, 8 + li, static_cast<uint64_t>((s + 100) * 8 + k));
                SampledWavelengths wl = SampledWavelengths::fixed(line.lambda_nm);
                L += tracer.radiance(ray, wl, rng)[0] / 8.0;  // lane 0: the hero
                all_hero_only = all_hero_only && wl.secondaryTerminated();
            }
            if (L > 0) {
                sum_w += L, sum_wphi += L * phi;
                lo = std::min(lo, phi), hi = std::max(hi, phi);
            }
        }
        CHECK(all_hero_only);
        REQUIRE(sum_w > 0);
        measured[li] = alpha_in - sum_wphi / sum_w;
        const double band_deg = (hi - lo) / kRadiansPerDegree;
        INFO(line.name << " line " << line.lambda_nm << " nm, n = " << n << ": deviation "
                       << measured[li] / kRadiansPerDegree << " deg, expected "
                       << delta / kRadiansPerDegree << " deg (minimum deviation "
                       << delta_min / kRadiansPerDegree << "), band " << band_deg << " deg");
        CHECK(std::abs(measured[li] - delta) < 0.1 * kRadiansPerDegree);
        // The band is the source's angular width (angular magnification 1 at minimum deviation).
        CHECK(band_deg < 0.1);
    }
    CHECK(measured[0] > measured[1]);
    CHECK(measured[1] > measured[2]);
}

// ------------------------------------------------------------------------------------------------
// 5. A mirror's image of a Lambertian disk.
// ------------------------------------------------------------------------------------------------

TEST_CASE("mirror: irradiance from a disk's mirror image is pi L a^2 / (h^2 + a^2)",
          "[statistical]") {
    // A perfect mirror (F = 1) in the plane y = 0; a Lambertian disk of radius a at height y_s
    // facing down; the sensor at height y_p < y_s faces down too, so it sees the disk only in the
    // mirror: its image at -y_s, coaxial, at the unfolded distance h = y_p + y_s. On-axis view
    // factor of a disk: E = pi L a^2 / (h^2 + a^2) (Howell's catalogue: element to a coaxial
    // parallel disk, F = a^2 / (h^2 + a^2)). Light sampling cannot reach it through a delta
    // reflection: every contribution is BSDF-sampled.
    const double a = 1.0, y_s = 1.0, y_p = 0.5, L = 1.0, h = y_p + y_s;
    Scene scene(visible());
    scene.addShape(makeRectangle({-10, 0, -10}, {0, 0, 20}, {20, 0, 0}),
                   scene.addMaterial(perfectMirror()));
    scene.addShape(makeDisk({0, y_s, 0}, {0, -1, 0}, a), nullptr,
                   Emission{Spectrum::constant(L), false});
    scene.commit();
    const Estimate e =
        test::irradianceAt550(scene, {0, y_p, 0}, {0, -1, 0}, 200000, 51, 9, PathSettings{});
    // Each sample is pi L or 0 (the cosine-sampled ray hits the image or not): sigma/mean =
    // sqrt((1 - p) / (p N)) with p = a^2 / (h^2 + a^2) = 0.31, 0.33 % for N = 200000.
    checkEstimate(e, kPi * L * a * a / (h * h + a * a), 0.005);
}

TEST_CASE("thin pane as a mirror: a disk's reflection gives int L R(theta) cos dw",
          "[statistical]") {
    // The mirror scene with a clear pane (n = 1.52) in place of the mirror: only the pane's
    // reflection reaches the sensor (light through the pane goes on down to nothing), so
    //   E = 2 pi L int_0^theta_max R(theta) cos(theta) sin(theta) dtheta,  tan theta_max = a / h,
    // R the pane's closed-form reflectance. Samples are pi L or 0 with p ~ 0.06 (R ~ 0.1 and
    // the image filling 64 % of the cosine-weighted hemisphere): 0.6 % for N = 400000.
    const double a = 2.0, y_s = 1.0, y_p = 0.5, L = 1.0, h = y_p + y_s, n = 1.52;
    Scene scene(visible());
    scene.addShape(
        makeRectangle({-20, 0, -20}, {0, 0, 40}, {40, 0, 0}),
        scene.addMaterial(std::make_unique<ThinDielectricMaterial>(constant(n), 0.006, nullptr)));
    scene.addShape(makeDisk({0, y_s, 0}, {0, -1, 0}, a), nullptr,
                   Emission{Spectrum::constant(L), false});
    scene.commit();
    const double expected = L * weightedDiskIrradiance(std::atan(a / h), [n](double th) {
                                return paneReflectance(std::cos(th), n);
                            });
    const Estimate e =
        test::irradianceAt550(scene, {0, y_p, 0}, {0, -1, 0}, 400000, 52, 10, PathSettings{});
    checkEstimate(e, expected, 0.01);
}

// The BSDF contract of materials/material.h, checked for every material, roughness and incidence
// angle, with every expected number from a closed form written out here:
//   sample().weight() == eval(wo, wi) |cos theta_i| / pdf(wo, wi) and sample().pdf == pdf(wo, wi)
//   for non-delta lobes; pdf > 0 wherever f > 0; int pdf dwi <= 1;
//   reciprocity f(wo, wi) = f(wi, wo) for reflection, and f(wo, wi) / n_o^2 = f(wi, wo) / n_i^2
//   across a refracting boundary (n_o, n_i the indices of wo's and wi's sides);
//   energy: the directional albedo int f |cos theta_i| dwi (with eta'^2 for transmission, below)
//   is at most 1, by quadrature of eval() and by the mean of sample().weight(), and the two agree.
// Closed forms: Fresnel (Born and Wolf, Principles of Optics, 7th ed., sections 1.5.2 and 14.2) so
// that a smooth dielectric has R + T = 1 exactly, a perfect conductor weight 1, a thin pane the
// incoherent multiple-reflection sums, and a white coated_diffuse albedo 1.
//
// Transmission and "importance" albedo. In radiance mode f_t carries 1 / eta'^2 (eta' = n_i / n_o,
// BsdfSample::eta), so int f |cos theta_i| dwi is the albedo seen by radiance, which exceeds 1
// where light enters a denser medium (wo inside, wi outside: radiance / n^2 is what is
// conserved, not radiance). Energy conservation is about power: light arriving from direction wo
// and scattered into all wi, int f(wi, wo) |cos theta_i| dwi <= 1, which by the generalised
// reciprocity above is int f(wo, wi) |cos theta_i| (n_i / n_o)^2 dwi (Veach 1997, section 5.2;
// the adjoint BSDF). For a sample that is weight() * eta^2.
#include <bit>
#include <catch2/catch.hpp>
#include <cmath>
#include <functional>
#include <memory>
#include <optional>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "bsdf_fixtures.h"
#include "chi2.h"
#include "materials/coated_diffuse.h"
#include "materials/conductor.h"
#include "materials/dielectric.h"
#include "materials/diffuse.h"
#include "materials/fresnel.h"
#include "materials/thin_dielectric.h"
#include "spectral/constants.h"
#include "spectral/wavelength_sampler.h"

using namespace candela;
using candela::test::dielectricFresnel;
using candela::test::glass;
using candela::test::gold;
using candela::test::incident;
using candela::test::integrateOverSphere;
using candela::test::metalFresnel;
using candela::test::MicrofacetCoordinates;
using candela::test::paint;
using candela::test::Reflectances;
using candela::test::wavelengths;
using Function = candela::test::Function;

namespace {

const double kThetas[] = {0.0, 30.0, 60.0, 80.0};
constexpr int kThetaBins = 32, kPhiBins = 64;
constexpr double kK = 4.0;  // Monte Carlo checks at k standard errors

const ShadingPoint kAt{};

// Uniform numbers in [0, 1) that are the same on every platform (std::uniform_real_distribution
// is not).
class Rng {
  public:
    explicit Rng(uint64_t seed) : gen_(seed) {}
    double next() { return static_cast<double>(gen_() >> 11) * 0x1.0p-53; }
    Vec3 sphere() {  // uniform on the unit sphere (Archimedes: z uniform in [-1, 1])
        const double z = 1.0 - 2.0 * next(), phi = 2.0 * kPi * next();
        const double r = std::sqrt(std::max(0.0, 1.0 - z * z));
        return {r * std::cos(phi), r * std::sin(phi), z};
    }

  private:
    std::mt19937_64 gen_;
};

// Closed-form Fresnel references: tests/materials/bsdf_fixtures.h.

// ---------------------------------------------------------------------------------------------
// Materials.

enum class Kind { kDiffuse, kConductor, kDielectric, kCoated };
struct Case {
    std::string name;
    std::shared_ptr<Material> material;
    Kind kind;
    double n_inside = 1.0;  // dielectric only (outside is vacuum)
    double ax = 1.0, ay = 1.0;
    bool microfacet() const { return kind == Kind::kConductor || kind == Kind::kDielectric; }
    std::vector<int> sides() const {
        return kind == Kind::kDielectric ? std::vector<int>{+1, -1} : std::vector<int>{+1};
    }
    double indexOn(double z) const { return z >= 0 ? 1.0 : n_inside; }
};

std::vector<Case> roughCases() {
    std::vector<Case> cases;
    for (const auto& [ax, ay] :
         std::vector<std::pair<double, double>>{{0.05, 0.05}, {0.3, 0.3}, {0.8, 0.8}, {0.1, 0.5}}) {
        std::ostringstream name;
        name << "gold alpha (" << ax << ", " << ay << ")";
        cases.push_back({name.str(), gold(ax, ay), Kind::kConductor, 1.0, ax, ay});
    }
    for (double n : {1.33, 1.5, 2.4}) {
        for (double alpha : {0.1, 0.3, 0.7}) {
            std::ostringstream name;
            name << "glass n " << n << " alpha " << alpha;
            cases.push_back({name.str(), glass(n, alpha), Kind::kDielectric, n, alpha, alpha});
        }
    }
    for (double alpha : {0.2, 0.5}) {
        std::ostringstream name;
        name << "coated_diffuse albedo 0.5 alpha " << alpha;
        cases.push_back({name.str(), paint(0.5, 1.5, alpha), Kind::kCoated});
    }
    cases.push_back(
        {"coated_diffuse albedo 0.8 alpha 0.3 optical depth 0.2", paint(0.8, 1.5, 0.3, 0.2),
         Kind::kCoated});
    return cases;
}
std::vector<Case> allCases() {
    std::vector<Case> cases = roughCases();
    cases.push_back({"diffuse albedo 0.7",
                     std::make_shared<DiffuseMaterial>(Spectrum::constant(0.7), 360, 830),
                     Kind::kDiffuse});
    cases.push_back({"coated_diffuse albedo 0.5 smooth", paint(0.5, 1.5, 0.0), Kind::kCoated});
    return cases;
}

std::string describe(const Case& c, double theta, int side) {
    std::ostringstream out;
    out << c.name << ", theta_o = " << theta << " deg " << (side > 0 ? "outside" : "inside");
    return out.str();
}

// ---------------------------------------------------------------------------------------------
// Quadrature.
//
// Two rules. pdf() is double precision: chi2.h's adaptive Simpson (1e-10 per cell) integrates it.
// eval() is single precision, and float rounding (1e-7 relative) can keep that tolerance out of
// reach: one coated_diffuse albedo at 80 degrees took the adaptive rule 190 s. Albedos are
// therefore taken by a fixed product Gauss-Legendre rule (4 x 4 nodes per cell of the same
// (cos theta, phi) grid), with its error estimated from the same rule on a grid half as fine
// (1e-7 for smooth integrands, up to 7e-4 where Fresnel's kink at the critical angle or a lobe's
// edge crosses cells).
//
// A GGX lobe at alpha = 0.05-0.1 is too peaked for any grid in wi, so microfacet materials are
// integrated in microfacet coordinates (as in test_bsdf_sampling.cpp): v is wi's half vector
// stretched to unit roughness, on the upper hemisphere for reflection and the lower one for
// refraction, and int g(wi) dwi = int g(wi(v)) |d omega_i / d omega_v| dv over the v's that have a
// preimage. That holds if g vanishes on the wi's without one; the support test below checks that
// f and pdf do.
// Microfacet coordinates: see tests/materials/bsdf_fixtures.h.

MicrofacetCoordinates coordinatesFor(const Case& c, const Vec3& wo) {
    return MicrofacetCoordinates(wo, c.indexOn(wo.z), c.indexOn(-wo.z), c.ax, c.ay);
}
// g in the coordinates the case is integrated in.
Function integrand(const Case& c, const Vec3& wo, const Function& g) {
    return c.microfacet() ? coordinatesFor(c, wo).pullBack(g) : g;
}

// 4-point Gauss-Legendre product rule on each cell of an nmu x nphi grid in (cos theta, phi)
// (nodes +-0.3399810435848563, +-0.8611363115940526 with weights 0.6521451548625461,
// 0.3478548451374538; Abramowitz and Stegun table 25.4). Exact for polynomials of degree 7 in
// each variable per cell.
double gaussOverSphere(const Function& g, int nmu, int nphi) {
    static constexpr double kNode[4] = {-0.8611363115940526, -0.3399810435848563,
                                        0.3399810435848563, 0.8611363115940526};
    static constexpr double kWeight[4] = {0.3478548451374538, 0.6521451548625461,
                                          0.6521451548625461, 0.3478548451374538};
    const double h_mu = 2.0 / nmu, h_phi = 2.0 * kPi / nphi;
    double sum = 0;
    for (int j = 0; j < nphi; ++j) {
        for (int b = 0; b < 4; ++b) {
            const double phi = (j + 0.5 + 0.5 * kNode[b]) * h_phi;
            const double cos_phi = std::cos(phi), sin_phi = std::sin(phi);
            for (int i = 0; i < nmu; ++i) {
                for (int a = 0; a < 4; ++a) {
                    const double mu = -1.0 + (i + 0.5 + 0.5 * kNode[a]) * h_mu;
                    const double sin_theta = std::sqrt(std::max(0.0, (1.0 - mu) * (1.0 + mu)));
                    sum += kWeight[a] * kWeight[b] *
                           g(Vec3(sin_theta * cos_phi, sin_theta * sin_phi, mu));
                }
            }
        }
    }
    return sum * 0.25 * h_mu * h_phi;
}

struct Quadrature {
    double value = 0, error = 0;
};
// The Gauss rule on 128 x 256 cells, its error taken as the change from 64 x 128 (plus 1e-7).
Quadrature gaussWithError(const Function& g) {
    const double fine = gaussOverSphere(g, 4 * kThetaBins, 4 * kPhiBins);
    const double coarse = gaussOverSphere(g, 2 * kThetaBins, 2 * kPhiBins);
    return {fine, std::abs(fine - coarse) + 1e-7};
}

// (n_i / n_o)^2 for a transmitted wi, 1 for a reflected one: the importance factor of the header.
double importanceFactor(const Case& c, const Vec3& wo, const Vec3& wi) {
    if (wi.z * wo.z >= 0) return 1.0;
    const double r = c.indexOn(wi.z) / c.indexOn(wo.z);
    return r * r;
}

// The directional albedo by quadrature of eval(), non-delta lobes only.
Quadrature albedoByQuadrature(const Case& c, const Vec3& wo) {
    return gaussWithError(integrand(c, wo, [&](const Vec3& wi) {
        return static_cast<double>(c.material->eval(kAt, wo, wi, wavelengths())[0]) *
               std::abs(wi.z) * importanceFactor(c, wo, wi);
    }));
}

struct Estimate {
    double mean = 0, standard_error = 0;
};
// The mean of sample().weight() (times eta^2 for transmission), delta lobes included; an invalid
// sample scores 0.
Estimate albedoByMonteCarlo(const Material& m, const Vec3& wo, int n, uint64_t seed) {
    Rng rng(seed);
    double sum = 0, sum2 = 0;
    for (int k = 0; k < n; ++k) {
        const double uc = rng.next(), u1 = rng.next(), u2 = rng.next();
        const BsdfSample s = m.sample(kAt, wo, wavelengths(), uc, u1, u2);
        double x = s.weight()[0];
        if (s.valid() && isTransmission(s.flags)) x *= s.eta * s.eta;
        sum += x;
        sum2 += x * x;
    }
    const double mean = sum / n;
    const double var = std::max(0.0, sum2 / n - mean * mean) * n / (n - 1.0);
    return {mean, std::sqrt(var / n)};
}

}  // namespace

// ---------------------------------------------------------------------------------------------
// The quadrature rules, pinned to closed forms first.

TEST_CASE("Gauss rule and microfacet coordinates integrate closed forms", "[analytic]") {
    // int d omega = 4 pi; int max(0, cos theta) d omega = pi; int cos^2 d omega = 4 pi / 3.
    CHECK(gaussOverSphere([](const Vec3&) { return 1.0; }, 8, 16) ==
          Approx(4 * kPi).epsilon(1e-13));
    CHECK(gaussOverSphere([](const Vec3& w) { return std::max(0.0, w.z); }, 8, 16) ==
          Approx(kPi).epsilon(1e-13));
    CHECK(gaussOverSphere([](const Vec3& w) { return w.z * w.z; }, 8, 16) ==
          Approx(4 * kPi / 3).epsilon(1e-13));
    // The cosine density on wo's side, cos / pi, integrates to 1 in microfacet coordinates too
    // (reflection branch, anisotropic stretch, wo inside).
    for (const int side : {+1, -1}) {
        const Vec3 wo = incident(60, side);
        const MicrofacetCoordinates coords(wo, 1.0, 1.0, 0.1, 0.5);
        const Function cosine = [&](const Vec3& wi) {
            return wi.z * wo.z > 0 ? std::abs(wi.z) / kPi : 0.0;
        };
        CHECK(integrateOverSphere(coords.pullBack(cosine), kThetaBins, kPhiBins) ==
              Approx(1.0).margin(1e-6));
        // The Gauss rule over the image's edge (where reflect(wo, h) meets the horizon) is good
        // to its own error estimate.
        const Quadrature q = gaussWithError(coords.pullBack(cosine));
        INFO("Gauss: " << q.value << " +- " << q.error);
        CHECK(std::abs(q.value - 1.0) <= q.error);
        CHECK(q.error < 1e-3);
    }
    // The refraction branch: a rough glass's pdf has the same integral in both coordinates.
    for (const int side : {+1, -1}) {
        const Case c{"glass", glass(1.5, 0.5), Kind::kDielectric, 1.5, 0.5, 0.5};
        const Vec3 wo = incident(30, side);
        const Function pdf = [&](const Vec3& wi) {
            return c.material->pdf(kAt, wo, wi, wavelengths());
        };
        const double plain = integrateOverSphere(pdf, kThetaBins, kPhiBins);
        INFO("side " << side << ": int pdf = " << plain);
        CHECK(plain > 0.5);
        CHECK(integrateOverSphere(integrand(c, wo, pdf), kThetaBins, kPhiBins) ==
              Approx(plain).margin(1e-6));
    }
}

// ---------------------------------------------------------------------------------------------
// sample(), eval() and pdf() describe the same lobes.

TEST_CASE("sample() weight and pdf equal eval() |cos| / pdf() and pdf()", "[analytic]") {
    constexpr int kDraws = 2000;
    uint64_t seed = 1;
    for (const Case& c : allCases()) {
        for (double theta : kThetas) {
            for (int side : c.sides()) {
                const Vec3 wo = incident(theta, side);
                Rng rng(seed++);
                double worst_weight = 0, worst_pdf = 0;
                int non_delta = 0, bad_flags = 0, zero_eval = 0;
                for (int k = 0; k < kDraws; ++k) {
                    const double uc = rng.next(), u1 = rng.next(), u2 = rng.next();
                    const BsdfSample s = c.material->sample(kAt, wo, wavelengths(), uc, u1, u2);
                    if (!s.valid()) continue;
                    REQUIRE(std::abs(length(s.wi) - 1.0) < 1e-9);
                    const bool reflected = s.wi.z * wo.z > 0;
                    // Flags say which side wi is on, and eta is n_i / n_o for a refraction.
                    if (reflected != ((s.flags & kBsdfReflection) != 0) ||
                        reflected == isTransmission(s.flags)) {
                        ++bad_flags;
                    }
                    if (!reflected &&
                        std::abs(s.eta - c.indexOn(s.wi.z) / c.indexOn(wo.z)) > 1e-12 * s.eta) {
                        ++bad_flags;
                    }
                    if (isSpecular(s.flags)) continue;
                    ++non_delta;
                    const double f = c.material->eval(kAt, wo, s.wi, wavelengths())[0];
                    const double pdf = c.material->pdf(kAt, wo, s.wi, wavelengths());
                    if (!(f > 0) || !(pdf > 0)) {
                        ++zero_eval;
                        continue;
                    }
                    const double expected = f * std::abs(s.wi.z) / pdf;
                    worst_weight =
                        std::max(worst_weight, std::abs(s.weight()[0] - expected) / expected);
                    worst_pdf = std::max(worst_pdf, std::abs(s.pdf - pdf) / pdf);
                }
                INFO(describe(c, theta, side) << ": " << non_delta << " non-delta samples");
                CHECK(non_delta > kDraws / 4);
                CHECK(bad_flags == 0);
                CHECK(zero_eval == 0);  // a sampled direction has f > 0 and pdf > 0
                // f is single precision (SampledSpectrum), the pdf double.
                CHECK(worst_weight < 1e-5);
                CHECK(worst_pdf < 1e-6);
            }
        }
    }
}

namespace {

// Four different wavelengths in 360-830 nm, as a path draws them.
SampledWavelengths spreadWavelengths(double u) {
    static const WavelengthSampler sampler(360, 830);
    return sampler.sample(u);
}

// Straight lines in wavelength (360 nm -> 830 nm), written out here for the lane test below.
double straightLine(const double (&at_360_and_830)[2], double lambda_nm) {
    return at_360_and_830[0] +
           (at_360_and_830[1] - at_360_and_830[0]) * (lambda_nm - 360.0) / (830.0 - 360.0);
}
constexpr double kAlbedo[] = {0.2, 0.9}, kIndex[] = {1.7, 1.4}, kDepth[] = {0.4, 0.05};

// coated_diffuse whose albedo, index and (absorbing) optical depth vary with wavelength, so that
// each lane has a coating of its own.
std::shared_ptr<Material> dispersedPaint(double alpha, bool absorbing) {
    auto line = [](const double(&v)[2]) {
        return constantTexture(Spectrum::piecewiseLinear({360, 830}, {v[0], v[1]}), 360, 830);
    };
    return std::make_shared<CoatedDiffuseMaterial>(line(kAlbedo), line(kIndex), alpha, std::nullopt,
                                                   360, 830, absorbing ? line(kDepth) : nullptr);
}

bool sameBits(float a, float b) { return std::bit_cast<uint32_t>(a) == std::bit_cast<uint32_t>(b); }
bool sameBits(double a, double b) {
    return std::bit_cast<uint64_t>(a) == std::bit_cast<uint64_t>(b);
}

}  // namespace

TEST_CASE("evalAndPdf() gives eval() and pdf() to the bit", "[analytic]") {
    std::vector<Case> cases = allCases();
    cases.push_back({"coated_diffuse varying in lambda", dispersedPaint(0.3, true), Kind::kCoated});
    cases.push_back(
        {"coated_diffuse varying in lambda smooth", dispersedPaint(0.0, false), Kind::kCoated});
    Rng rng(31);
    for (const Case& c : cases) {
        int positive = 0, differ = 0;
        for (int k = 0; k < 500; ++k) {
            const Vec3 wo = rng.sphere(), wi = rng.sphere();
            const SampledWavelengths wl = spreadWavelengths(rng.next());
            const BsdfEval both = c.material->evalAndPdf(kAt, wo, wi, wl);
            const SampledSpectrum f = c.material->eval(kAt, wo, wi, wl);
            const double pdf = c.material->pdf(kAt, wo, wi, wl);
            for (int i = 0; i < SampledWavelengths::N; ++i) differ += !sameBits(both.f[i], f[i]);
            differ += !sameBits(both.pdf, pdf);
            positive += pdf > 0;
        }
        INFO(c.name << ": " << positive << " of 500 pairs with pdf > 0");
        CHECK(positive > 50);
        CHECK(differ == 0);
    }
}

TEST_CASE("coated_diffuse varying in lambda: each lane is the coating of its own wavelength",
          "[analytic]") {
    // Lane i of a material whose albedo, index and optical depth vary must be the material with
    // lane i's values everywhere, built by the test from its own straight lines. K, X and Fbar
    // are interpolated between tables every 5 nm, where the index moves by 0.0032 and the optical
    // depth by 0.0037: the second-order error of that, (5 nm)^2 / 8 |g''| / g, is of order 1e-5
    // (measured: up to 3e-5 with an absorbing coating, 3e-6 for a clear one). Using lane
    // 0's index at every lane gives 0.6 to 1.28.
    Rng rng(32);
    for (const double alpha : {0.0, 0.3}) {
        for (const bool absorbing : {false, true}) {
            const std::shared_ptr<Material> varying = dispersedPaint(alpha, absorbing);
            double worst = 0, lowest = INFINITY, highest = 0;
            int compared = 0;
            for (int k = 0; k < 12; ++k) {
                const SampledWavelengths wl = spreadWavelengths(rng.next());
                std::vector<std::pair<Vec3, Vec3>> directions;
                for (int d = 0; d < 16; ++d) {
                    Vec3 wo = rng.sphere(), wi = rng.sphere();
                    wo.z = std::abs(wo.z);
                    wi.z = std::abs(wi.z);
                    directions.emplace_back(wo, wi);
                }
                for (int i = 0; i < SampledWavelengths::N; ++i) {
                    const double lambda_nm = wl.lambda_nm(i);
                    const std::shared_ptr<Material> fixed =
                        paint(straightLine(kAlbedo, lambda_nm), straightLine(kIndex, lambda_nm),
                              alpha, absorbing ? straightLine(kDepth, lambda_nm) : 0.0);
                    for (const auto& [wo, wi] : directions) {
                        const double f = varying->eval(kAt, wo, wi, wl)[i];
                        const double expected =
                            fixed->eval(kAt, wo, wi, SampledWavelengths::fixed(lambda_nm))[0];
                        if (!(expected > 0)) continue;
                        ++compared;
                        worst = std::max(worst, std::abs(f - expected) / expected);
                        lowest = std::min(lowest, f / expected);
                        highest = std::max(highest, f / expected);
                    }
                }
            }
            INFO("alpha " << alpha << (absorbing ? ", absorbing" : ", clear")
                          << ": f / expected in [" << lowest << ", " << highest << "] over "
                          << compared << " lanes, worst relative error " << worst);
            CHECK(compared > 500);
            CHECK(worst < 1e-4);
        }
    }
}

TEST_CASE("f and pdf are positive together, and only where a microfacet normal exists",
          "[analytic]") {
    // pdf > 0 wherever f > 0 (else importance sampling is biased), and, for GGX materials, every
    // wi with f > 0 or pdf > 0 comes back from its microfacet coordinates: the quadrature in
    // those coordinates then sees all of f and pdf.
    uint64_t seed = 100;
    for (const Case& c : allCases()) {
        for (double theta : kThetas) {
            for (int side : c.sides()) {
                const Vec3 wo = incident(theta, side);
                const MicrofacetCoordinates coords = coordinatesFor(c, wo);
                Rng rng(seed++);
                int f_without_pdf = 0, lost = 0, positive = 0;
                for (int k = 0; k < 4000; ++k) {
                    const Vec3 wi = rng.sphere();
                    const double f = c.material->eval(kAt, wo, wi, wavelengths())[0];
                    const double pdf = c.material->pdf(kAt, wo, wi, wavelengths());
                    if (f > 0 && !(pdf > 0)) ++f_without_pdf;
                    if (!(f > 0) && !(pdf > 0)) continue;
                    ++positive;
                    if (!c.microfacet()) continue;
                    double jacobian;
                    const std::optional<Vec3> back = coords.inverse(coords.forward(wi), &jacobian);
                    if (!back || length(*back - wi) > 1e-6) ++lost;
                }
                INFO(describe(c, theta, side) << ": " << positive << " directions with f or pdf");
                CHECK(positive > 0);
                CHECK(f_without_pdf == 0);
                CHECK(lost == 0);
            }
        }
    }
}

TEST_CASE("pdf() integrates to at most 1 over the sphere", "[analytic]") {
    // Quadrature error: chi2.h's cells are integrated to 1e-10 each (2048 cells). Two angles
    // (an integral costs 0.1-0.3 s; test_bsdf_sampling.cpp's chi-square tests check the same
    // integral to 1e-3 at every angle).
    constexpr double kTolerance = 1e-6;
    for (const Case& c : allCases()) {
        for (double theta : {30.0, 80.0}) {
            for (int side : c.sides()) {
                const Vec3 wo = incident(theta, side);
                const double total = integrateOverSphere(
                    integrand(c, wo,
                              [&](const Vec3& wi) {
                                  return c.material->pdf(kAt, wo, wi, wavelengths());
                              }),
                    kThetaBins, kPhiBins);
                INFO(describe(c, theta, side) << ": int pdf = " << total);
                CHECK(total <= 1.0 + kTolerance);
                CHECK(total > 0.3);  // not vacuous
                // The cosine lobe alone: int cos / pi dw = 1 exactly.
                if (c.kind == Kind::kDiffuse) CHECK(total == Approx(1.0).margin(kTolerance));
            }
        }
    }
}

// ---------------------------------------------------------------------------------------------
// Reciprocity.

TEST_CASE("Reciprocity: f(wo, wi) = f(wi, wo), and f / n^2 across a refracting boundary",
          "[analytic]") {
    // Reflection: Helmholtz reciprocity f(wo, wi) = f(wi, wo). Refraction in radiance mode: the
    // generalised reciprocity f(wo, wi) / n_o^2 = f(wi, wo) / n_i^2, n_o and n_i the indices on
    // wo's and wi's sides (Veach 1997, thesis section 5.2, non-symmetric scattering due to
    // refraction; Hughes et al., Computer Graphics: Principles and Practice, 3rd ed., eq. 27.1).
    // Walter et al. 2007 eq. 21 has this form: f_t = |i.h||o.h| / (|i.n||o.n|) n_o^2 (1 - F) G D /
    // (n_i i.h + n_o o.h)^2, whose only asymmetric factor is n_o^2 (F is the same from both sides
    // at conjugate angles).
    uint64_t seed = 200;
    for (const Case& c : allCases()) {
        Rng rng(seed++);
        int reflections = 0, refractions = 0;
        double worst = 0;
        std::string worst_at;
        for (int k = 0; k < 20000; ++k) {
            Vec3 a = rng.sphere(), b = rng.sphere();
            if (c.kind != Kind::kDielectric) {  // opaque: both on the +z side
                a.z = std::abs(a.z);
                b.z = std::abs(b.z);
            }
            const double f_ab = c.material->eval(kAt, a, b, wavelengths())[0];
            const double f_ba = c.material->eval(kAt, b, a, wavelengths())[0];
            const double na = c.indexOn(a.z), nb = c.indexOn(b.z);
            const double lhs = f_ab / (na * na), rhs = f_ba / (nb * nb);
            if (lhs == 0 && rhs == 0) continue;
            (a.z * b.z > 0 ? reflections : refractions)++;
            const double err = std::abs(lhs - rhs) / std::max(lhs, rhs);
            if (err > worst) {
                worst = err;
                std::ostringstream out;
                out << "a = (" << a.x << ", " << a.y << ", " << a.z << "), b = (" << b.x << ", "
                    << b.y << ", " << b.z << "): f(a, b) = " << f_ab << ", f(b, a) = " << f_ba;
                worst_at = out.str();
            }
        }
        INFO(c.name << ": " << reflections << " reflection and " << refractions
                    << " refraction pairs; worst " << worst << " at " << worst_at);
        CHECK(reflections > 1000);
        if (c.kind == Kind::kDielectric) CHECK(refractions > 1000);
        CHECK(worst < 1e-5);  // f is single precision
    }
}

// ---------------------------------------------------------------------------------------------
// Energy.

TEST_CASE("Rough materials: directional albedo <= 1, by quadrature and by sampling",
          "[statistical]") {
    constexpr int kDraws = 20000;
    uint64_t seed = 300;
    for (const Case& c : roughCases()) {
        for (double theta : kThetas) {
            for (int side : c.sides()) {
                const Vec3 wo = incident(theta, side);
                const Quadrature q = albedoByQuadrature(c, wo);
                const Estimate mc = albedoByMonteCarlo(*c.material, wo, kDraws, seed++);
                INFO(describe(c, theta, side)
                     << ": quadrature " << q.value << " +- " << q.error << ", sampled " << mc.mean
                     << " +- " << mc.standard_error);
                CHECK(q.error < 1e-3);
                CHECK(q.value <= 1.0 + q.error);
                CHECK(mc.mean <= 1.0 + kK * mc.standard_error);
                CHECK(std::abs(q.value - mc.mean) <= kK * mc.standard_error + q.error);
                CHECK(q.value > 0.2);  // not vacuous: these materials reflect or transmit
            }
        }
    }
}

TEST_CASE("Smooth dielectric: R + T = 1 with Fresnel's R, from outside and inside", "[analytic]") {
    // The lobe choice uc < R picks reflection (uc = 0) or refraction (uc -> 1). R is Born and
    // Wolf's; the refracted direction obeys Snell's law n_o sin(theta_o) = n_i sin(theta_i) and
    // leaves on the far side of the normal; T = weight * eta^2 * pdf (the importance albedo).
    // Pin: R(0) = ((1.5 - 1) / (1.5 + 1))^2 = 0.04 for glass.
    CHECK(dielectricFresnel(1.0, 1.0, 1.5).mean() == Approx(0.04).epsilon(1e-12));
    const double uc_refract = 1.0 - 0x1.0p-53;
    for (double n : {1.33, 1.5, 2.4}) {
        const auto m = glass(n, 0.0);
        for (double theta : {0.0, 30.0, 45.0, 60.0, 80.0, 89.0}) {
            for (int side : {+1, -1}) {
                const Vec3 wo = incident(theta, side);
                const double n_o = side > 0 ? 1.0 : n, n_i = side > 0 ? n : 1.0;
                const double R = dielectricFresnel(wo.z, n_o, n_i).mean();
                INFO("n = " << n << ", theta = " << theta << (side > 0 ? " outside" : " inside")
                            << ", R = " << R);
                const BsdfSample r = m->sample(kAt, wo, wavelengths(), 0.0, 0.5, 0.5);
                REQUIRE(r.valid());
                CHECK((r.flags & (kBsdfReflection | kBsdfSpecular)) ==
                      (kBsdfReflection | kBsdfSpecular));
                CHECK(length(r.wi - Vec3(-wo.x, -wo.y, wo.z)) < 1e-12);
                CHECK(r.pdf ==
                      Approx(R).epsilon(1e-6));  // the lobe probability is single precision
                const double reflected = r.weight()[0] * r.pdf;
                CHECK(reflected == Approx(R).epsilon(1e-6));
                const BsdfSample t = m->sample(kAt, wo, wavelengths(), uc_refract, 0.5, 0.5);
                if (R == 1.0) {  // total internal reflection: always the mirror, weight 1
                    CHECK((!t.valid() || !isTransmission(t.flags)));
                    CHECK(r.weight()[0] == Approx(1.0).epsilon(1e-6));
                    continue;
                }
                REQUIRE(t.valid());
                REQUIRE(isTransmission(t.flags));
                CHECK(t.eta == Approx(n_i / n_o).epsilon(1e-12));
                CHECK(t.pdf == Approx(1.0 - R).epsilon(1e-6));
                CHECK(t.wi.z * wo.z < 0);
                const double sin_o = std::hypot(wo.x, wo.y), sin_i = std::hypot(t.wi.x, t.wi.y);
                CHECK(n_i * sin_i == Approx(n_o * sin_o).margin(1e-12));
                if (sin_o > 0) CHECK(dot(Vec3(wo.x, wo.y, 0), Vec3(t.wi.x, t.wi.y, 0)) < 0);
                const double transmitted = t.weight()[0] * t.eta * t.eta * t.pdf;
                CHECK(transmitted == Approx(1.0 - R).epsilon(1e-6));
                CHECK(reflected + transmitted == Approx(1.0).epsilon(1e-6));
                // Radiance mode: the weight itself carries 1 / eta^2.
                CHECK(t.weight()[0] * t.pdf == Approx((1.0 - R) / (t.eta * t.eta)).epsilon(1e-6));
            }
        }
    }
}

TEST_CASE("Smooth conductor: a perfect conductor reflects everything, gold its Fresnel R",
          "[analytic]") {
    // eta = 1, k = 1e6: R = ((n - 1)^2 + k^2) / ((n + 1)^2 + k^2) = 1 - 4e-12 at normal incidence
    // (Born and Wolf section 14.2) and -> 1 at every angle as k -> inf: weight 1 to float.
    const ConductorMaterial mirror(constantTexture(1.0, 360, 830), constantTexture(1e6, 360, 830),
                                   TrowbridgeReitz(0, 0), std::nullopt);
    // Gold: R(0) = ((0.2 - 1)^2 + 9) / ((0.2 + 1)^2 + 9) = 9.64 / 10.44 = 0.9233716475095787.
    CHECK(metalFresnel(1.0, 0.2, 3.0) == Approx(0.9233716475095787).epsilon(1e-12));
    const auto au = gold(0, 0);
    for (double theta : {0.0, 30.0, 60.0, 80.0, 89.0}) {
        const Vec3 wo = incident(theta);
        INFO("theta = " << theta);
        const BsdfSample s = mirror.sample(kAt, wo, wavelengths(), 0.3, 0.6, 0.9);
        REQUIRE(s.valid());
        CHECK(isSpecular(s.flags));
        CHECK(length(s.wi - Vec3(-wo.x, -wo.y, wo.z)) < 1e-12);
        CHECK(s.weight()[0] == Approx(1.0).epsilon(1e-6));
        const BsdfSample g = au->sample(kAt, wo, wavelengths(), 0.3, 0.6, 0.9);
        REQUIRE(g.valid());
        CHECK(g.weight()[0] == Approx(metalFresnel(wo.z, 0.2, 3.0)).epsilon(1e-6));
    }
}

TEST_CASE("Rough conductor: as alpha -> 0 the albedo approaches the smooth Fresnel R",
          "[statistical]") {
    // With alpha = 0.002 the lobe is 0.1 degree wide: F varies by < 1e-6 across it and
    // G / G1 = 1 - O(alpha^2 tan^2), so the mean weight is F(theta_o) to ~1e-5.
    const auto au = gold(0.002, 0.002);
    uint64_t seed = 400;
    for (double theta : kThetas) {
        const Vec3 wo = incident(theta);
        const Estimate mc = albedoByMonteCarlo(*au, wo, 4000, seed++);
        const double F = metalFresnel(wo.z, 0.2, 3.0);
        INFO("theta = " << theta << ": sampled " << mc.mean << " +- " << mc.standard_error
                        << ", Fresnel " << F);
        CHECK(std::abs(mc.mean - F) <= kK * mc.standard_error + 1e-4);
    }
}

TEST_CASE("Diffuse of albedo 1 reflects everything", "[analytic]") {
    // int (1 / pi) cos dw = 1, and every sample weighs albedo / pi * cos / (cos / pi) = 1.
    const Case white{"diffuse albedo 1",
                     std::make_shared<DiffuseMaterial>(Spectrum::constant(1.0), 360, 830),
                     Kind::kDiffuse};
    for (double theta : kThetas) {
        const Vec3 wo = incident(theta);
        INFO("theta = " << theta);
        CHECK(albedoByQuadrature(white, wo).value == Approx(1.0).margin(1e-6));
        Rng rng(500);
        for (int k = 0; k < 1000; ++k) {
            const BsdfSample s =
                white.material->sample(kAt, wo, wavelengths(), rng.next(), rng.next(), rng.next());
            REQUIRE(s.valid());
            REQUIRE(s.weight()[0] == Approx(1.0).epsilon(1e-6));
        }
    }
}

namespace {

// The smooth coating's delta lobe: its contribution to the albedo is weight * pdf of the mirror
// sample (uc = 0 picks it whenever its probability is positive).
double coatedDelta(const Material& m, const Vec3& wo) {
    const BsdfSample s = m.sample(kAt, wo, wavelengths(), 0.0, 0.5, 0.5);
    return s.valid() && isSpecular(s.flags) ? s.weight()[0] * s.pdf : 0.0;
}

Quadrature coatedAlbedo(double albedo, double ior, double alpha, const Vec3& wo) {
    const Case c{"coated", paint(albedo, ior, alpha), Kind::kCoated};
    Quadrature q = albedoByQuadrature(c, wo);
    q.value += coatedDelta(*c.material, wo);
    return q;
}

// The internal diffuse reflectance of a smooth coating of index eta, from its external Fresnel
// reflectance by reciprocity and the invariance of n^2 cos dw (Stokes; e.g. Lekner and Dorf 1988,
// "Why some things are darker when wet", Appl. Opt. 27): Fbar = 1 - (1 / eta^2) 2 int_0^1
// (1 - F(mu)) mu dmu. Midpoint rule on 20000 cosines (error ~1e-8).
double internalDiffuseReflectance(double eta) {
    constexpr int kSteps = 20000;
    double escape = 0;
    for (int i = 0; i < kSteps; ++i) {
        const double mu = (i + 0.5) / kSteps;
        escape += 2.0 * (1.0 - dielectricFresnel(mu, 1.0, eta).mean()) * mu / kSteps;
    }
    return 1.0 - escape / (eta * eta);
}

}  // namespace

TEST_CASE("coated_diffuse of albedo 1 loses nothing", "[statistical]") {
    // A white Lambertian base under a clear coating: whatever the coating does not reflect enters,
    // bounces between base and coating without loss, and leaves, so rho(wo) = 1 at every angle,
    // smooth or rough (the material is built for this identity; coated_diffuse.h). Smooth: E = F
    // exactly, so 1 to the quadrature's error; rough: E is tabulated (48^2 visible-normal strata
    // on 32 cosines), 1 to 1e-3.
    uint64_t seed = 600;
    for (double ior : {1.5, 1.3}) {
        for (double alpha : {0.0, 0.2, 0.5}) {
            const auto m = paint(1.0, ior, alpha);
            for (double theta : kThetas) {
                const Vec3 wo = incident(theta);
                const Quadrature q = coatedAlbedo(1.0, ior, alpha, wo);
                const Estimate mc = albedoByMonteCarlo(*m, wo, 20000, seed++);
                INFO("ior " << ior << ", alpha " << alpha << ", theta " << theta
                            << ": quadrature + delta " << q.value << " +- " << q.error
                            << ", sampled " << mc.mean << " +- " << mc.standard_error);
                CHECK(q.error < 1e-5);
                CHECK(q.value == Approx(1.0).margin(alpha == 0.0 ? 1e-5 : 1e-3));
                CHECK(std::abs(mc.mean - 1.0) <= kK * mc.standard_error + 1e-3);
            }
        }
    }
}

TEST_CASE("coated_diffuse of albedo 0.5 lies between its coating alone and a white base",
          "[analytic]") {
    // rho(0) is the coating's specular albedo E alone; a grey base adds less than a white one.
    // For a smooth coating E = F(mu_o), and the interreflection series between the base (rho)
    // and the coating's underside (internal reflectance Fbar) sums to
    //   rho(wo) = F + (1 - F) (1 - Fbar) rho / (1 - rho Fbar)
    // (light enters with 1 - F, is reflected by the base with rho, escapes with 1 - Fbar or is
    // sent back with Fbar: rho (1 - Fbar) sum (rho Fbar)^k).
    for (double ior : {1.5, 1.3}) {
        const double fbar = internalDiffuseReflectance(ior);
        for (double alpha : {0.0, 0.2, 0.5}) {
            for (double theta : kThetas) {
                const Vec3 wo = incident(theta);
                const double black = coatedAlbedo(0.0, ior, alpha, wo).value;
                const double grey = coatedAlbedo(0.5, ior, alpha, wo).value;
                const double white = coatedAlbedo(1.0, ior, alpha, wo).value;
                INFO("ior " << ior << ", alpha " << alpha << ", theta " << theta << ": rho(0) "
                            << black << ", rho(0.5) " << grey << ", rho(1) " << white);
                CHECK(black > 0);
                CHECK(black < grey);
                CHECK(grey < white);
                if (alpha == 0.0) {
                    const double F = dielectricFresnel(wo.z, 1.0, ior).mean();
                    CHECK(black == Approx(F).epsilon(1e-6));
                    const double series = F + (1 - F) * (1 - fbar) * 0.5 / (1 - 0.5 * fbar);
                    CHECK(grey == Approx(series).margin(1e-5));
                }
            }
        }
    }
}

// ---------------------------------------------------------------------------------------------
// thin_dielectric.

namespace {

// A pane of index n (vacuum both sides), internal transmittance tau per crossing: the incoherent
// sum of the multiply reflected beams, term by term for each polarisation (r the interface
// reflectance; Born and Wolf section 7.6.1 without the phases, Siegel and Howell, Thermal
// Radiation Heat Transfer, "transmission through a slab"):
//   T = sum_k (1 - r)^2 tau (r tau)^(2k),  R = r + sum_k (1 - r)^2 r tau^2 (r tau)^(2k).
struct Pane {
    double R, T;
};
Pane paneBySeries(double cos_o, double n, double sigma_per_m, double thickness_m) {
    const Reflectances r = dielectricFresnel(cos_o, 1.0, n);
    const double sin_t = std::sqrt(1.0 - cos_o * cos_o) / n;
    const double tau = std::exp(-sigma_per_m * thickness_m / std::sqrt(1.0 - sin_t * sin_t));
    Pane out{0, 0};
    for (double rp : {r.s, r.p}) {
        double T = 0, R = rp, bounce = (1 - rp) * (1 - rp) * tau;
        for (int k = 0; k < 2000; ++k) {
            T += bounce;
            R += bounce * rp * tau;
            bounce *= rp * rp * tau * tau;
        }
        out.R += 0.5 * R;
        out.T += 0.5 * T;
    }
    return out;
}

}  // namespace

TEST_CASE("thin_dielectric: R + T = 1 when clear, < 1 when absorbing, T(0) = 2n / (n^2 + 1)",
          "[analytic]") {
    const double n = 1.52;
    // At normal incidence r = ((n - 1) / (n + 1))^2 and T = (1 - r)^2 / (1 - r^2) = (1 - r) /
    // (1 + r) = 2n / (n^2 + 1) = 3.04 / 3.3104 = 0.9183180280328661 for n = 1.52.
    CHECK(2 * n / (n * n + 1) == Approx(0.9183180280328661).epsilon(1e-15));
    const double r0 = ((n - 1) / (n + 1)) * ((n - 1) / (n + 1));
    CHECK((1 - r0) * (1 - r0) / (1 - r0 * r0) == Approx(0.9183180280328661).epsilon(1e-14));
    CHECK(paneBySeries(1.0, n, 0, 1e-3).T == Approx(0.9183180280328661).epsilon(1e-14));

    const ThinDielectricMaterial clear(constantTexture(n, 360, 830), 3e-3, nullptr);
    // sigma_a = 100 / m, 3 mm: tau = e^-0.3 = 0.741 at normal incidence.
    const ThinDielectricMaterial tinted(constantTexture(n, 360, 830), 3e-3,
                                        constantTexture(100.0, 360, 830));
    const PaneReflectance normal = clear.pane(1.0, 550);
    CHECK(normal.transmittance == Approx(0.9183180280328661).epsilon(1e-12));
    CHECK(normal.reflectance == Approx(1 - 0.9183180280328661).epsilon(1e-11));
    for (double theta : {0.0, 30.0, 60.0, 80.0, 89.0}) {
        const double c = std::cos(theta * kRadiansPerDegree);
        INFO("theta = " << theta);
        const Pane expected_clear = paneBySeries(c, n, 0, 3e-3);
        const Pane expected_tinted = paneBySeries(c, n, 100.0, 3e-3);
        for (double cos_side : {c, -c}) {  // either face
            const PaneReflectance a = clear.pane(cos_side, 550);
            CHECK(a.reflectance + a.transmittance == Approx(1.0).epsilon(1e-12));
            CHECK(a.transmittance == Approx(expected_clear.T).epsilon(1e-10));
            const PaneReflectance b = tinted.pane(cos_side, 550);
            CHECK(b.reflectance + b.transmittance < 1.0);
            CHECK(b.transmittance == Approx(expected_tinted.T).epsilon(1e-10));
            CHECK(b.reflectance == Approx(expected_tinted.R).epsilon(1e-10));
            CHECK(clear.shadowTransmittance(cos_side, 550.0) ==
                  Approx(expected_clear.T).epsilon(1e-10));
        }
    }
}

TEST_CASE("thin_dielectric: sampled weights average to R and T", "[statistical]") {
    // A reflection is chosen with probability R / (R + T) and weighs R / that = R + T, a
    // transmission (straight through, eta = 1: the pane does not bend light) likewise; so the mean
    // weight of reflections per draw is R and of transmissions T.
    const double n = 1.52;
    const ThinDielectricMaterial tinted(constantTexture(n, 360, 830), 3e-3,
                                        constantTexture(100.0, 360, 830));
    constexpr int kDraws = 20000;
    uint64_t seed = 700;
    for (double theta : {0.0, 30.0, 60.0, 80.0}) {
        for (int side : {+1, -1}) {
            const Vec3 wo = incident(theta, side);
            const Pane expected = paneBySeries(std::abs(wo.z), n, 100.0, 3e-3);
            Rng rng(seed++);
            double sum_r = 0, sum_t = 0, sum_r2 = 0, sum_t2 = 0;
            for (int k = 0; k < kDraws; ++k) {
                const BsdfSample s = tinted.sample(kAt, wo, wavelengths(), rng.next(), 0.5, 0.5);
                REQUIRE(s.valid());
                REQUIRE(isSpecular(s.flags));
                const double w = s.weight()[0];
                REQUIRE(w == Approx(expected.R + expected.T).epsilon(1e-6));
                if (isTransmission(s.flags)) {
                    REQUIRE(length(s.wi + wo) < 1e-12);
                    REQUIRE(s.eta == 1.0);
                    sum_t += w, sum_t2 += w * w;
                } else {
                    REQUIRE(length(s.wi - Vec3(-wo.x, -wo.y, wo.z)) < 1e-12);
                    sum_r += w, sum_r2 += w * w;
                }
            }
            const double mean_r = sum_r / kDraws, mean_t = sum_t / kDraws;
            const double se_r = std::sqrt((sum_r2 / kDraws - mean_r * mean_r) / kDraws);
            const double se_t = std::sqrt((sum_t2 / kDraws - mean_t * mean_t) / kDraws);
            INFO("theta = " << theta << (side > 0 ? " front" : " back") << ": R " << mean_r
                            << " +- " << se_r << " (expected " << expected.R << "), T " << mean_t
                            << " +- " << se_t << " (expected " << expected.T << ")");
            CHECK(std::abs(mean_r - expected.R) <= kK * se_r + 1e-9);
            CHECK(std::abs(mean_t - expected.T) <= kK * se_t + 1e-9);
        }
    }
}

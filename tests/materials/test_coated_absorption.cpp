// coated_diffuse with an absorbing coating (coated_diffuse.h, "coating_optical_depth"; pbrt-v4's
// coateddiffuse `thickness` with albedo 0) against an independent model of the same slab: a
// random walk of light through it, written here from the physics and sharing no code with the
// material:
//   - light arrives at outside cosine mu_o (by reciprocity the directional albedo for light
//     leaving towards wo is that for light arriving from wo); the coating reflects the Fresnel
//     fraction F(mu_o) specularly (the smooth coating's delta lobe, not part of f_d);
//   - the rest refracts to cosine mu_t = sqrt(1 - (1 - mu_o^2) / n^2) and crosses the layer with
//     probability exp(-tau / mu_t);
//   - the base absorbs 1 - rho and re-emits the rest with the cosine law (mu = sqrt(u));
//   - going up at inside cosine mu it survives exp(-tau / mu), then the interface reflects it
//     with the inside Fresnel factor (total internal reflection beyond the critical angle) back
//     down (another exp(-tau / mu) to the base), or it escapes.
// The escaping fraction estimates int f_d cos dwi, which the material's eval() gives by
// quadrature over the hemisphere; they must agree within the walk's standard error.
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdint>

#include "bsdf_fixtures.h"
#include "materials/coated_diffuse.h"
#include "spectral/constants.h"

using namespace candela;

namespace {

// Unpolarised Fresnel reflectance of a smooth interface for light arriving at cosine c from the
// medium of index n1 into n2 (Born & Wolf, Principles of Optics, 1.5.2; 1 under total internal
// reflection).
double fresnel(double c, double n1, double n2) {
    const double s2 = (n1 / n2) * (n1 / n2) * (1 - c * c);
    if (s2 >= 1) return 1.0;
    const double ct = std::sqrt(1 - s2);
    const double rs = (n1 * c - n2 * ct) / (n1 * c + n2 * ct);
    const double rp = (n2 * c - n1 * ct) / (n2 * c + n1 * ct);
    return 0.5 * (rs * rs + rp * rp);
}

struct Walk {
    double mean, standard_error;
};

// The diffuse part of the slab's directional albedo by `walks` random walks (splitmix64 numbers).
Walk diffuseAlbedoByWalk(double rho, double n, double tau, double mu_o, int walks, uint64_t seed) {
    uint64_t state = seed;
    auto uniform = [&] {
        uint64_t z = (state += 0x9E3779B97F4A7C15ull);
        z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
        z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
        return static_cast<double>((z ^ (z >> 31)) >> 11) * 0x1.0p-53;
    };
    // Entering light is weighted by 1 - F(mu_o) (the specular part is left out), then every event
    // below is sampled, so each walk scores 0 or 1 - F.
    const double enter = 1 - fresnel(mu_o, 1.0, n);
    const double mu_t = std::sqrt(1 - (1 - mu_o * mu_o) / (n * n));
    double sum = 0, sum2 = 0;
    for (int w = 0; w < walks; ++w) {
        double score = 0;
        bool alive = uniform() < std::exp(-tau / mu_t);
        while (alive) {
            if (uniform() >= rho) break;             // absorbed by the base
            const double mu = std::sqrt(uniform());  // Lambertian re-emission, inside cosine
            if (uniform() >= std::exp(-tau / mu)) break;
            if (uniform() >= fresnel(mu, n, 1.0)) {  // escapes
                score = enter;
                break;
            }
            alive = uniform() < std::exp(-tau / mu);  // reflected back down to the base
        }
        sum += score, sum2 += score * score;
    }
    const double mean = sum / walks;
    return {mean, std::sqrt(std::max(0.0, sum2 / walks - mean * mean) / (walks - 1))};
}

// int f_d(wo, wi) cos dwi for the smooth coating: f_d depends on mu_i only, so 2 pi int_0^1 f_d
// mu_i dmu_i, by the midpoint rule on 4000 cosines.
double diffuseAlbedoByQuadrature(const Material& m, double mu_o) {
    const Vec3 wo(std::sqrt(1 - mu_o * mu_o), 0, mu_o);
    const SampledWavelengths wl = SampledWavelengths::fixed(550);
    const int steps = 4000;
    double sum = 0;
    for (int i = 0; i < steps; ++i) {
        const double mu = (i + 0.5) / steps;
        const Vec3 wi(-std::sqrt(1 - mu * mu), 0, mu);
        sum += m.eval(ShadingPoint{}, wo, wi, wl)[0] * mu / steps;
    }
    return 2 * kPi * sum;
}

}  // namespace

TEST_CASE("coated_diffuse with an absorbing coating matches a random walk through the slab",
          "[statistical]") {
    uint64_t seed = 900;
    for (double tau : {0.01, 0.3}) {  // pbrt-v4's default thickness, and a dark varnish
        for (double rho : {1.0, 0.6}) {
            const auto m = candela::test::paint(rho, 1.5, 0.0, tau);
            for (double mu_o : {1.0, 0.5, 0.15}) {
                const double quadrature = diffuseAlbedoByQuadrature(*m, mu_o);
                const Walk walk = diffuseAlbedoByWalk(rho, 1.5, tau, mu_o, 400000, seed++);
                INFO("tau " << tau << ", rho " << rho << ", mu_o " << mu_o << ": eval "
                            << quadrature << ", walk " << walk.mean << " +- "
                            << walk.standard_error);
                CHECK(std::abs(quadrature - walk.mean) <= 4 * walk.standard_error + 1e-4);
            }
        }
    }
}

TEST_CASE("an absorbing coating darkens a white base by the slab's own losses", "[analytic]") {
    // Normal incidence on a white base (rho = 1) under n = 1.5: the clear coating gives exactly
    // 1 - F(1) = 0.96 of diffuse albedo (coated_diffuse.h), and so does an optical depth of 0.
    // With tau = 0.01 the light is at least attenuated on its way in, exp(-0.01), and again on
    // its way out: 0 < albedo < 0.96 exp(-0.01). (The random walk above pins the value.)
    const double f_normal = 0.04;  // ((1.5 - 1) / (1.5 + 1))^2
    const auto clear = candela::test::paint(1.0, 1.5, 0.0);
    const auto thin = candela::test::paint(1.0, 1.5, 0.0, 0.01);
    const auto zero = candela::test::paint(1.0, 1.5, 0.0, 0.0);
    CHECK(diffuseAlbedoByQuadrature(*clear, 1.0) == Approx(1 - f_normal).margin(1e-5));
    CHECK(diffuseAlbedoByQuadrature(*zero, 1.0) == Approx(1 - f_normal).margin(1e-5));
    const double a = diffuseAlbedoByQuadrature(*thin, 1.0);
    CHECK(a > 0);
    CHECK(a < (1 - f_normal) * std::exp(-0.01));
    // The transmittance accessor: exp(-tau / mu_t), mu_t = sqrt(1 - (1 - mu^2) / n^2); at
    // mu = 0.5: mu_t = sqrt(1 - 0.75 / 2.25) = sqrt(2/3) = 0.816497, T = exp(-0.01 / 0.816497)
    // = 0.987827.
    const auto& coated = dynamic_cast<const CoatedDiffuseMaterial&>(*thin);
    CHECK(coated.coatingTransmittance(1.0, 550) == Approx(std::exp(-0.01)).epsilon(1e-12));
    CHECK(coated.coatingTransmittance(0.5, 550) == Approx(0.987827).epsilon(1e-6));
}

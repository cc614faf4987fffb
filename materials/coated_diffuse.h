// Paint, plastic, varnish (SPEC.md `coated_diffuse`): a Lambertian base of albedo rho under a
// dielectric coating of index eta (smooth, or rough with GGX), optionally with a thin film on top.
// Light reflects off the coating (the specular lobe) or enters, reflects between the base and the
// underside of the coating any number of times, and leaves (the diffuse lobe):
//
//   f_d(wo, wi) = rho (1 - E(mu_i)) (1 - E(mu_o)) (1 - Fbar) / (pi K (1 - rho Fbar))
//
// with E(mu) the directional albedo of the specular lobe (F(mu) for a smooth coating), K =
// 2 int_0^1 (1 - E(mu)) mu dmu the normalisation of the escaping light, and Fbar = 1 - 2/eta^2
// int_0^1 (1 - F(mu)) mu dmu the diffuse reflectance of the coating's underside (from the
// smooth interface's F, by reciprocity and the invariance of n^2 cos dw). For a smooth coating
// K = eta^2 (1 - Fbar) and f_d is the exact sum of the interreflection series (the Mitsuba
// "plastic" form); for a rough one the same normalisation keeps the identity below. Either way:
//
//   int (f_spec + f_d) cos dwi = E(mu_o) + (1 - E(mu_o)) (1 - Fbar) / (1 - rho Fbar)  <=  1,
//
// exactly 1 for rho = 1: a white base under a clear coating loses nothing. E is tabulated at
// construction (32 cosines; every 5 nm when the index, the film or the optical depth varies with
// wavelength).
//
// An absorbing coating (optical depth tau >= 0 at normal incidence, pbrt-v4's layer `thickness`
// with its default albedo 0) transmits T(mu) = exp(-tau / mu_t) on each pass, mu_t = sqrt(1 - (1 -
// mu^2) / eta^2) the refracted cosine of the outside cosine mu. Summing the same series with T in
// every pass:
//
//   f_d = rho (1 - E(mu_i)) T(mu_i) (1 - E(mu_o)) T(mu_o) X / (pi K (1 - rho Fbar))
//
// with K = 2 int (1 - E) T mu dmu, X = 2/eta^2 int (1 - F) T mu dmu the part of the base's diffuse
// light that crosses the coating and escapes, and Fbar = A - 2/eta^2 int (1 - F) T^2 mu dmu, A =
// 2 int_0^1 exp(-2 tau / m) m dm, the part that comes back to the base (the inside integrals taken
// outside by reciprocity and n^2 cos dw invariance, as above). tau = 0 gives T = 1, X = 1 - Fbar,
// A = 1: the clear coating. For a smooth coating K = eta^2 X and f_d is the exact series sum; then
//
//   int (f_spec + f_d) cos dwi = F(mu_o) + rho (1 - F(mu_o)) T(mu_o) X / (1 - rho Fbar).
//
// | parameter | unit | range                                      |
// |-----------|------|--------------------------------------------|
// | albedo    | 1    | [0, 1]                                     |
// | ior       | 1    | > 0, default 1.5                           |
// | roughness | 1    | GGX alpha in [0, 1] (isotropic), default 0 |
// | thin film | nm   | optional film on the coating               |
// | optical depth | 1 | >= 0, default 0 (clear); may vary with lambda |
#pragma once

#include <array>
#include <cmath>
#include <optional>
#include <vector>

#include "materials/material.h"
#include "materials/microfacet.h"
#include "materials/thin_film.h"

namespace candela {

class CoatedDiffuseMaterial final : public Material {
  public:
    // optical_depth: nullptr for a clear coating.
    CoatedDiffuseMaterial(SpectrumTextureRef albedo, SpectrumTextureRef ior, double roughness,
                          std::optional<ThinFilm> film, double min_nm, double max_nm,
                          SpectrumTextureRef optical_depth = nullptr);
    unsigned flags() const override;
    SampledSpectrum eval(const ShadingPoint& at, const Vec3& wo, const Vec3& wi,
                         const SampledWavelengths& wl) const override;
    double pdf(const ShadingPoint& at, const Vec3& wo, const Vec3& wi,
               const SampledWavelengths& wl) const override;
    // The coating per lane found once for both.
    BsdfEval evalAndPdf(const ShadingPoint& at, const Vec3& wo, const Vec3& wi,
                        const SampledWavelengths& wl) const override;
    BsdfSample sample(const ShadingPoint& at, const Vec3& wo, const SampledWavelengths& wl,
                      double uc, double u1, double u2) const override;

    // The tabulated quantities at one wavelength (for tests): E(mu), K, Fbar and X.
    double specularAlbedo(double mu, double lambda_nm) const;
    double escapeNormalisation(double lambda_nm) const;
    double internalReflectance(double lambda_nm) const;
    double escapingFraction(double lambda_nm) const;
    // T(mu): the coating's transmittance along the refracted direction of outside cosine mu.
    double coatingTransmittance(double mu, double lambda_nm) const;

  private:
    struct Table {                           // at one wavelength
        std::vector<double> e;               // E(mu_j), mu_j = j / (kCosines - 1)
        double k = 1, fbar = 0, escape = 1;  // K, Fbar, X
    };
    // The coating at one wavelength: its index and optical depth, the two tables around it and
    // K, Fbar and X interpolated between them. Found once per lane and call.
    // (No default values: an array of them is filled lane by lane, never zeroed first.)
    struct Coating {
        double lambda_nm, eta, tau;
        const Table *a, *b;
        double t;  // between a and b
        double k, fbar, escape;
    };
    using Lanes = std::array<Coating, SampledWavelengths::N>;
    // What eval, pdf and sample need of wo, per lane: the coating, the factor
    // rho (1 - E(mu_o)) X / (pi K (1 - rho Fbar)) of f_d, 1 / mu_t of wo (for T(mu_o), 0 for a
    // clear coating); and the probability of choosing the specular lobe. sample() finds it once
    // for its pdf and its value.
    struct Outgoing {
        Lanes lanes;
        std::array<double, SampledWavelengths::N> diffuse_factor, inverse_cos_t_o;
        double p_specular;
    };
    static constexpr int kCosines = 32;
    double coatingReflectance(double cos, double eta, double lambda_nm) const;
    // 1 / mu_t, the refracted cosine of outside cosine mu; infinite beyond the critical angle.
    static double inverseRefractedCos(double mu, double eta);
    // T(mu) = exp(-tau / mu_t) for optical depth tau (dimensionless) and index eta.
    static double transmittance(double tau, double eta, double mu);
    Table tabulate(double lambda_nm) const;
    Coating coatingAt(double lambda_nm) const;  // eta and tau evaluated at lambda_nm
    Coating coatingAt(double lambda_nm, double eta, double tau) const;
    Lanes lanesAt(const SampledWavelengths& wl) const;
    double specularAlbedo(const Coating& c, double mu) const;  // E(mu)
    SampledSpectrum specularF(double cos, const Lanes& lanes) const;
    Outgoing outgoing(const ShadingPoint& at, double mu_o, const SampledWavelengths& wl) const;
    SampledSpectrum diffuse(const Outgoing& o, double mu_i) const;
    // For wo.z > 0 and wi.z > 0.
    SampledSpectrum eval(const Outgoing& o, const Vec3& wo, const Vec3& wi) const;
    double pdf(const Outgoing& o, const Vec3& wo, const Vec3& wi) const;

    SpectrumTextureRef albedo_, ior_, optical_depth_;  // optical_depth_ may be null
    TrowbridgeReitz distribution_;
    std::optional<ThinFilm> film_;
    double min_nm_, step_nm_;
    std::vector<Table> tables_;  // one if nothing varies with wavelength
    // The index and optical depth when they are the same at every wavelength (and point), so
    // that a lane's coating is found without evaluating them; NaN when they vary.
    double constant_eta_ = NAN, constant_tau_ = NAN;
    // Rough coats: per tabulated cosine, each visible-normal stratum that reflects above the
    // surface, as wo . wm and G(wo, wi) / G1(wo).
    struct Facet {
        double cos_om, g_over_g1;
    };
    std::vector<std::vector<Facet>> facets_;
};

}  // namespace candela

// Metals and other conductors (SPEC.md `conductor`): Fresnel reflection of a complex index
// eta + i k, smooth (a perfect mirror) or rough (GGX microfacets, Torrance-Sparrow with
// height-correlated Smith masking; Walter et al. 2007, Heitz 2014), optionally under a thin film.
//
// | parameter | unit | range                                    |
// |-----------|------|------------------------------------------|
// | eta       | 1    | > 0 (real part of the index)             |
// | k         | 1    | >= 0 (extinction coefficient)            |
// | roughness | 1    | GGX alpha in [0, 1], isotropic or (u, v) |
// | thin film | nm   | optional coating: ior > 0, thickness > 0 |
//
//   smooth: f = F(cos_o) delta(wi - mirror(wo)) / |cos_i|
//   rough:  f = D(wm) G(wo, wi) F(wo . wm) / (4 cos_o cos_i),  wm = normalize(wo + wi)
//   sampled by visible normals, pdf = D_wo(wm) / (4 |wo . wm|).
// The exterior medium is vacuum (index 1).
#pragma once

#include <optional>

#include "materials/material.h"
#include "materials/microfacet.h"
#include "materials/thin_film.h"

namespace candela {

class ConductorMaterial final : public Material {
  public:
    ConductorMaterial(SpectrumTextureRef eta, SpectrumTextureRef k,
                      const TrowbridgeReitz& roughness, std::optional<ThinFilm> film);
    unsigned flags() const override;
    SampledSpectrum eval(const ShadingPoint& at, const Vec3& wo, const Vec3& wi,
                         const SampledWavelengths& wl) const override;
    double pdf(const ShadingPoint& at, const Vec3& wo, const Vec3& wi,
               const SampledWavelengths& wl) const override;
    // The half vector found once for both.
    BsdfEval evalAndPdf(const ShadingPoint& at, const Vec3& wo, const Vec3& wi,
                        const SampledWavelengths& wl) const override;
    BsdfSample sample(const ShadingPoint& at, const Vec3& wo, const SampledWavelengths& wl,
                      double uc, double u1, double u2) const override;

    // Fresnel reflectance (with the film, if any) at incidence cosine cos_i and one wavelength.
    double reflectance(const ShadingPoint& at, double cos_i, double lambda_nm) const;

  private:
    SampledSpectrum fresnel(const ShadingPoint& at, double cos_i,
                            const SampledWavelengths& wl) const;
    // The unit half vector of wo and wi, or false where f and pdf are 0 (a smooth surface, either
    // direction below it, wi = -wo); then f and the pdf at that half vector.
    bool halfVector(const Vec3& wo, const Vec3& wi, Vec3* wm) const;
    SampledSpectrum evalAt(const ShadingPoint& at, const Vec3& wo, const Vec3& wi, const Vec3& wm,
                           const SampledWavelengths& wl) const;
    double pdfAt(const Vec3& wo, const Vec3& wm) const;

    SpectrumTextureRef eta_, k_;
    TrowbridgeReitz distribution_;
    std::optional<ThinFilm> film_;
};

}  // namespace candela

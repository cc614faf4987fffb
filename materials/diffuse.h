// Lambertian diffuse reflection (SPEC.md `diffuse`).
//
// | parameter | unit | range  |
// |-----------|------|--------|
// | albedo    | 1    | [0, 1] |
//
//   f = albedo / pi (1/sr) for wo, wi on the same side; sampled cosine-weighted, pdf = cos / pi,
//   so sample().weight() = albedo exactly (Nori's contract eval() / pdf() * cos = albedo).
#pragma once

#include "materials/material.h"

namespace candela {

class DiffuseMaterial final : public Material {
  public:
    explicit DiffuseMaterial(SpectrumTextureRef albedo) : albedo_(std::move(albedo)) {}
    DiffuseMaterial(const Spectrum& albedo, double min_nm, double max_nm)
        : albedo_(constantTexture(albedo, min_nm, max_nm)) {}
    unsigned flags() const override { return kBsdfReflection | kBsdfDiffuse; }
    SampledSpectrum eval(const ShadingPoint& at, const Vec3& wo, const Vec3& wi,
                         const SampledWavelengths& wl) const override;
    double pdf(const ShadingPoint& at, const Vec3& wo, const Vec3& wi,
               const SampledWavelengths& wl) const override;
    // One virtual call for both (eval and pdf inlined into it).
    BsdfEval evalAndPdf(const ShadingPoint& at, const Vec3& wo, const Vec3& wi,
                        const SampledWavelengths& wl) const override;
    BsdfSample sample(const ShadingPoint& at, const Vec3& wo, const SampledWavelengths& wl,
                      double uc, double u1, double u2) const override;

  private:
    SpectrumTextureRef albedo_;
};

}  // namespace candela

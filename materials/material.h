// The interface every material implements (SPEC.md section 3, Materials), used by the path tracer
// for all matter, diffuse included. Directions and conventions as in materials/bsdf.h: local
// shading frame, z the normal, wo toward the viewer, wi toward the light, f in 1/sr.
//
// Contract, tested for every material (tests/materials):
//   sample(wo).weight() == eval(wo, wi) |cos theta_i| / pdf(wo, wi) for non-delta lobes;
//   evalAndPdf(wo, wi) == {eval(wo, wi), pdf(wo, wi)} exactly;
//   int pdf(wo, wi) dwi <= 1; f(wo, wi) = f(wi, wo) for reflection (reciprocity);
//   int f |cos theta_i| dwi <= 1 (no material reflects and transmits more than it receives).
#pragma once

#include <optional>

#include "materials/bsdf.h"
#include "materials/spectrum_texture.h"
#include "spectral/sampled_wavelengths.h"

namespace candela {

class Material {
  public:
    virtual ~Material() = default;

    // The union of the flags of the lobes this material can sample.
    virtual unsigned flags() const = 0;
    // Opaque materials reflect on both sides: the path tracer orients +z toward wo for them.
    // Transmissive ones keep +z along the geometric normal (outside).
    bool transmits() const { return (flags() & kBsdfTransmission) != 0; }
    bool hasNonDeltaLobe() const { return (flags() & (kBsdfDiffuse | kBsdfGlossy)) != 0; }

    virtual SampledSpectrum eval(const ShadingPoint& at, const Vec3& wo, const Vec3& wi,
                                 const SampledWavelengths& wl) const = 0;
    virtual double pdf(const ShadingPoint& at, const Vec3& wo, const Vec3& wi,
                       const SampledWavelengths& wl) const = 0;
    // eval() and pdf() in one call, the same numbers to the bit: a light sample needs both, and
    // materials whose two share work (coated_diffuse's per-lane coating) do it once.
    virtual BsdfEval evalAndPdf(const ShadingPoint& at, const Vec3& wo, const Vec3& wi,
                                const SampledWavelengths& wl) const {
        return {eval(at, wo, wi, wl), pdf(at, wo, wi, wl)};
    }
    // uc chooses a lobe, (u1, u2) the direction within it. An invalid sample (pdf 0) ends the path.
    virtual BsdfSample sample(const ShadingPoint& at, const Vec3& wo, const SampledWavelengths& wl,
                              double uc, double u1, double u2) const = 0;

    // Beer-Lambert absorption coefficient inside the closed shape, 1/m (dielectrics only).
    virtual const SpectrumTexture* absorption_per_m() const { return nullptr; }

    // Thin panes (thin_dielectric) do not bend light: shadow rays pass through them weighted by
    // this transmittance for the direction with cosine cos_theta (either side), at the path's
    // wavelengths or at one wavelength.
    virtual bool passesShadowRays() const { return false; }
    virtual SampledSpectrum shadowTransmittance(double cos_theta,
                                                const SampledWavelengths& wl) const {
        (void)cos_theta, (void)wl;
        return SampledSpectrum(0.0f);
    }
    virtual double shadowTransmittance(double cos_theta, double lambda_nm) const {
        (void)cos_theta, (void)lambda_nm;
        return 0.0;
    }
};

}  // namespace candela

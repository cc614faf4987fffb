#include "materials/diffuse.h"

#include "geometry/sampling.h"
#include "spectral/constants.h"

namespace candela {

SampledSpectrum DiffuseMaterial::eval(const ShadingPoint& at, const Vec3& wo, const Vec3& wi,
                                      const SampledWavelengths& wl) const {
    // wo exactly in the plane (a grazing hit) still reflects: a Lambertian ignores wo.
    if (wo.z < 0 || !(wi.z > 0)) return SampledSpectrum(0.0f);
    return albedo_->valueAt(at, wl) * static_cast<float>(1.0 / kPi);
}

double DiffuseMaterial::pdf(const ShadingPoint&, const Vec3& wo, const Vec3& wi,
                            const SampledWavelengths&) const {
    if (wo.z < 0) return 0.0;
    return cosineHemispherePdf(wi.z);
}

BsdfEval DiffuseMaterial::evalAndPdf(const ShadingPoint& at, const Vec3& wo, const Vec3& wi,
                                     const SampledWavelengths& wl) const {
    return {DiffuseMaterial::eval(at, wo, wi, wl), DiffuseMaterial::pdf(at, wo, wi, wl)};
}

BsdfSample DiffuseMaterial::sample(const ShadingPoint& at, const Vec3& wo,
                                   const SampledWavelengths& wl, double, double u1,
                                   double u2) const {
    BsdfSample s;
    if (wo.z < 0) return s;
    s.wi = sampleCosineHemisphere(u1, u2);
    s.pdf = cosineHemispherePdf(s.wi.z);
    if (!(s.pdf > 0)) return BsdfSample{};
    s.f = albedo_->valueAt(at, wl) * static_cast<float>(1.0 / kPi);
    s.flags = kBsdfReflection | kBsdfDiffuse;
    return s;
}

}  // namespace candela

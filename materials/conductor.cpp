#include "materials/conductor.h"

#include <cmath>

#include "materials/fresnel.h"

namespace candela {

ConductorMaterial::ConductorMaterial(SpectrumTextureRef eta, SpectrumTextureRef k,
                                     const TrowbridgeReitz& roughness, std::optional<ThinFilm> film)
    : eta_(std::move(eta)), k_(std::move(k)), distribution_(roughness), film_(film) {}

unsigned ConductorMaterial::flags() const {
    return kBsdfReflection | (distribution_.effectivelySmooth() ? kBsdfSpecular : kBsdfGlossy);
}

double ConductorMaterial::reflectance(const ShadingPoint& at, double cos_i,
                                      double lambda_nm) const {
    const std::complex<double> n(eta_->evaluate(at, lambda_nm), k_->evaluate(at, lambda_nm));
    if (film_) return thinFilmReflectance(std::abs(cos_i), 1.0, *film_, n, lambda_nm);
    return fresnelConductor(std::abs(cos_i), n);
}

SampledSpectrum ConductorMaterial::fresnel(const ShadingPoint& at, double cos_i,
                                           const SampledWavelengths& wl) const {
    const SampledSpectrum eta = eta_->valueAt(at, wl), k = k_->valueAt(at, wl);
    SampledSpectrum r;
    for (int i = 0; i < SampledWavelengths::N; ++i) {
        const std::complex<double> n(eta[i], k[i]);
        r[i] = static_cast<float>(
            film_ ? thinFilmReflectance(std::abs(cos_i), 1.0, *film_, n, wl.lambda_nm(i))
                  : fresnelConductor(std::abs(cos_i), n));
    }
    return r;
}

bool ConductorMaterial::halfVector(const Vec3& wo, const Vec3& wi, Vec3* wm) const {
    if (distribution_.effectivelySmooth() || !(wo.z > 0) || !(wi.z > 0)) return false;
    const Vec3 sum = wo + wi;
    const double len = length(sum);
    if (len == 0) return false;
    *wm = sum / len;
    return true;
}

SampledSpectrum ConductorMaterial::evalAt(const ShadingPoint& at, const Vec3& wo, const Vec3& wi,
                                          const Vec3& wm, const SampledWavelengths& wl) const {
    const double value = distribution_.D(wm) * distribution_.G(wo, wi) / (4.0 * wo.z * wi.z);
    return fresnel(at, dot(wo, wm), wl) * static_cast<float>(value);
}

double ConductorMaterial::pdfAt(const Vec3& wo, const Vec3& wm) const {
    // Change of variables from the half vector to the reflected direction: dwm/dwi = 1/(4 wo.wm).
    return distribution_.visibleD(wo, wm) / (4.0 * std::abs(dot(wo, wm)));
}

SampledSpectrum ConductorMaterial::eval(const ShadingPoint& at, const Vec3& wo, const Vec3& wi,
                                        const SampledWavelengths& wl) const {
    Vec3 wm;
    return halfVector(wo, wi, &wm) ? evalAt(at, wo, wi, wm, wl) : SampledSpectrum{};
}

double ConductorMaterial::pdf(const ShadingPoint&, const Vec3& wo, const Vec3& wi,
                              const SampledWavelengths&) const {
    Vec3 wm;
    return halfVector(wo, wi, &wm) ? pdfAt(wo, wm) : 0.0;
}

BsdfEval ConductorMaterial::evalAndPdf(const ShadingPoint& at, const Vec3& wo, const Vec3& wi,
                                       const SampledWavelengths& wl) const {
    Vec3 wm;
    if (!halfVector(wo, wi, &wm)) return {};
    return {evalAt(at, wo, wi, wm, wl), pdfAt(wo, wm)};
}

BsdfSample ConductorMaterial::sample(const ShadingPoint& at, const Vec3& wo,
                                     const SampledWavelengths& wl, double, double u1,
                                     double u2) const {
    BsdfSample s;
    if (!(wo.z > 0)) return s;
    if (distribution_.effectivelySmooth()) {
        s.wi = Vec3(-wo.x, -wo.y, wo.z);
        s.f = fresnel(at, wo.z, wl) * static_cast<float>(1.0 / wo.z);
        s.pdf = 1.0;
        s.flags = kBsdfReflection | kBsdfSpecular;
        return s;
    }
    const Vec3 wm = distribution_.sampleVisibleNormal(wo, u1, u2);
    const Vec3 wi = reflect(wo, wm);
    if (!(wi.z > 0)) return s;  // reflected below the surface: masked, no sample
    s.wi = wi;
    s.pdf = pdfAt(wo, wm);
    if (!(s.pdf > 0) || !std::isfinite(s.pdf)) return BsdfSample{};
    s.f = eval(at, wo, wi, wl);
    s.flags = kBsdfReflection | kBsdfGlossy;
    return s;
}

}  // namespace candela

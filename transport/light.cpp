#include "transport/light.h"

#include <cmath>

#include "geometry/sampling.h"

namespace candela {

PointLight::PointLight(const Vec3& position, const Spectrum& intensity,
                       std::unique_ptr<IntensityDistribution> d, double min_nm, double max_nm)
    : position_(position),
      intensity_W_sr_nm_spectrum_(intensity),
      intensity_W_sr_nm_(intensity, min_nm, max_nm),
      distribution_(std::move(d)) {}

double PointLight::deltaFactor(const Vec3& p, Vec3* wi, double* distance) const {
    const Vec3 d = position_ - p;
    const double d2 = lengthSquared(d);
    if (d2 == 0) return 0.0;
    *distance = std::sqrt(d2);
    *wi = d / *distance;
    return distribution_->shape(-*wi) / d2;  // inverse-square law
}

LightSample PointLight::sample(const Vec3& p, const Vec3&, const SampledWavelengths& wl, double,
                               double, LightSampling) const {
    LightSample s;
    const Vec3 d = position_ - p;
    const double d2 = lengthSquared(d);
    if (d2 == 0) return s;
    s.distance = std::sqrt(d2);
    s.wi = d / s.distance;
    // Inverse-square law: E_perp = I(direction from the source) / d^2.
    const double shape = distribution_->shape(-s.wi);
    s.radiance = intensity_W_sr_nm_.sample(wl) * static_cast<float>(shape / d2);
    s.pdf = shape > 0 ? 1.0 : 0.0;
    s.delta = true;
    return s;
}

DistantLight::DistantLight(const Vec3& direction, const Spectrum& irradiance, double min_nm,
                           double max_nm)
    : to_light_(-normalize(direction)),
      irradiance_W_m2_nm_spectrum_(irradiance),
      irradiance_W_m2_nm_(irradiance, min_nm, max_nm) {}

double DistantLight::deltaFactor(const Vec3&, Vec3* wi, double* distance) const {
    *wi = to_light_;
    *distance = INFINITY;
    return 1.0;
}

LightSample DistantLight::sample(const Vec3&, const Vec3&, const SampledWavelengths& wl, double,
                                 double, LightSampling) const {
    LightSample s;
    s.wi = to_light_;
    s.radiance = irradiance_W_m2_nm_.sample(wl);
    s.pdf = 1.0;
    s.delta = true;
    return s;
}

DomeLight::DomeLight(const Spectrum& radiance, double min_nm, double max_nm)
    : radiance_W_m2_sr_nm_(radiance, min_nm, max_nm) {}

LightSample DomeLight::sample(const Vec3&, const Vec3&, const SampledWavelengths&, double, double,
                              LightSampling) const {
    // Not light-sampled: a uniform dome would be sampled exactly like the diffuse BSDF (cosine
    // about n), so next-event estimation would only double the rays. BSDF-sampled rays that
    // escape collect it with MIS weight 1 (pdf() returns 0).
    return LightSample{};
}

double DomeLight::pdf(const Vec3&, const Vec3&) const { return 0.0; }

AreaLight::AreaLight(const Shape& shape, const Spectrum& radiance, bool two_sided, double min_nm,
                     double max_nm)
    : shape_(shape), radiance_W_m2_sr_nm_(radiance, min_nm, max_nm), two_sided_(two_sided) {
    one_sided_plane_ = !two_sided && shape.plane(&plane_point_, &plane_normal_);
}

SampledSpectrum AreaLight::emitted(const Vec3& n_light, const Vec3& w_out,
                                   const SampledWavelengths& wl) const {
    const double c = dot(n_light, w_out);
    if (c > 0 || (two_sided_ && c < 0)) return radiance_W_m2_sr_nm_.sample(wl);
    return SampledSpectrum(0.0f);
}

LightSample AreaLight::sample(const Vec3& p, const Vec3& n, const SampledWavelengths& wl, double u1,
                              double u2, LightSampling how) const {
    LightSample s;
    // Behind a one-sided flat emitter every direction to it leaves its back (emitted() would be
    // zero): skip the sampling, which is most of the cost.
    if (one_sided_plane_ && !(dot(p - plane_point_, plane_normal_) > 0)) return s;
    const ShapeSample ss = shape_.sampleSolidAngle(p, n, u1, u2, how);
    if (!(ss.pdf > 0)) return s;
    const Vec3 d = ss.point - p;
    const double dist = length(d);
    if (dist == 0) return s;
    s.wi = d / dist;
    s.distance = dist;
    s.radiance = emitted(ss.normal, -s.wi, wl);
    s.pdf = ss.pdf;
    return s;
}

double AreaLight::pdf(const Vec3& ref, const Vec3& ref_normal, const Vec3& p_light,
                      const Vec3& n_light, LightSampling how) const {
    return shape_.pdfSolidAngle(ref, ref_normal, p_light, n_light, how);
}

}  // namespace candela

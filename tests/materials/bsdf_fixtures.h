// Shared fixtures of the BSDF tests: the test materials (an Au-like conductor, glass, paint) and
// microfacet coordinates, a change of variables that spreads a peaked GGX lobe over the sphere so
// that chi-square tests and quadratures resolve it.
//
// Microfacet coordinates: v is wi's half vector stretched to unit roughness, on the upper
// hemisphere for reflection and the lower one for refraction; wo is fixed, n_wo and n_other are
// the indices of wo's side and of the other side (equal for an opaque material).
//   reflection: h = normalize(wo + wi), d omega_i / d omega_h = 4 |wo . h| (Walter et al. 2007,
//     eq. 14); refraction: h = +-normalize(n_i wi + n_o wo), wi = refract(wo, h),
//     d omega_h / d omega_i = n_i^2 |wi . h| / (n_i wi . h + n_o wo . h)^2 (eq. 16);
//   stretch: v = normalize(hx / ax, hy / ay, hz), d omega_h / d omega_v = ax ay / |(ax vx, ay
//     vy, vz)|^3.
#pragma once

#include <cmath>
#include <functional>
#include <memory>
#include <optional>

#include "materials/coated_diffuse.h"
#include "materials/conductor.h"
#include "materials/dielectric.h"
#include "materials/fresnel.h"
#include "spectral/constants.h"
#include "spectral/sampled_wavelengths.h"

namespace candela::test {

using Function = std::function<double(const Vec3&)>;

// wo's azimuth: off both axes, so an anisotropic roughness shows.
constexpr double kPhiO = 25.0;

// wo at polar angle theta from the normal on the outside (side = +1) or inside (side = -1).
inline Vec3 incident(double theta_deg, int side = +1) {
    const double t = theta_deg * kRadiansPerDegree, p = kPhiO * kRadiansPerDegree;
    return {std::sin(t) * std::cos(p), std::sin(t) * std::sin(p), side * std::cos(t)};
}

// All lanes at 550 nm.
inline const SampledWavelengths& wavelengths() {
    static const SampledWavelengths wl = SampledWavelengths::fixed(550);
    return wl;
}

// ---------------------------------------------------------------------------------------------
// Closed forms, written out independently of materials/fresnel.cpp.

// Born and Wolf eq. 1.5 (21), the angle form of the amplitude coefficients:
// r_s = -sin(ti - tt) / sin(ti + tt), r_p = tan(ti - tt) / tan(ti + tt), with Snell's
// n_i sin(ti) = n_t sin(tt); at normal incidence both are (n_i - n_t) / (n_i + n_t) in magnitude;
// past the critical angle R = 1. Power reflectances s, p and their mean.
struct Reflectances {
    double s, p;
    double mean() const { return 0.5 * (s + p); }
};
inline Reflectances dielectricFresnel(double cos_i, double n_i, double n_t) {
    const double ti = std::acos(std::min(1.0, std::abs(cos_i)));
    const double sin_t = n_i * std::sin(ti) / n_t;
    if (sin_t >= 1.0) return {1.0, 1.0};
    if (ti < 1e-7) {
        const double r = (n_i - n_t) / (n_i + n_t);
        return {r * r, r * r};
    }
    const double tt = std::asin(sin_t);
    const double rs = -std::sin(ti - tt) / std::sin(ti + tt);
    const double rp = std::tan(ti - tt) / std::tan(ti + tt);
    return {rs * rs, rp * rp};
}

// A metal n + i k seen from vacuum, in the classical real-arithmetic form (Born and Wolf section
// 14.2, as written out in pbrt-v3 section 8.2.1): a^2 + b^2 = sqrt((n^2 - k^2 - sin^2)^2 +
// 4 n^2 k^2), a^2 = (a^2 + b^2 + n^2 - k^2 - sin^2) / 2,
// Rs = (a^2 + b^2 - 2 a cos + cos^2) / (a^2 + b^2 + 2 a cos + cos^2),
// Rp = Rs (a^2 + b^2 - 2 a sin tan + sin^2 tan^2) / (a^2 + b^2 + 2 a sin tan + sin^2 tan^2).
inline double metalFresnel(double cos_i, double n, double k) {
    const double c = cos_i, s = std::sqrt(std::max(0.0, 1.0 - c * c)), t = s / c;
    const double t0 = n * n - k * k - s * s;
    const double a2b2 = std::sqrt(t0 * t0 + 4 * n * n * k * k);
    const double a = std::sqrt(0.5 * (a2b2 + t0));
    const double rs = (a2b2 - 2 * a * c + c * c) / (a2b2 + 2 * a * c + c * c);
    const double rp =
        rs * (a2b2 - 2 * a * s * t + s * s * t * t) / (a2b2 + 2 * a * s * t + s * s * t * t);
    return 0.5 * (rs + rp);
}

inline std::shared_ptr<Material> gold(double ax, double ay) {
    // Au-like index at 550 nm (eta = 0.2, k = 3.0), constant in wavelength.
    return std::make_shared<ConductorMaterial>(constantTexture(0.2, 360, 830),
                                               constantTexture(3.0, 360, 830),
                                               TrowbridgeReitz(ax, ay), std::nullopt);
}
inline std::shared_ptr<Material> glass(double n, double alpha) {
    return std::make_shared<DielectricMaterial>(
        constantTexture(n, 360, 830), 1.0, TrowbridgeReitz(alpha, alpha), nullptr, std::nullopt);
}
// optical_depth > 0: an absorbing coating (coated_diffuse.h).
inline std::shared_ptr<Material> paint(double albedo, double ior, double alpha,
                                       double optical_depth = 0) {
    return std::make_shared<CoatedDiffuseMaterial>(
        constantTexture(albedo, 360, 830), constantTexture(ior, 360, 830), alpha, std::nullopt, 360,
        830, optical_depth > 0 ? constantTexture(optical_depth, 360, 830) : nullptr);
}

class MicrofacetCoordinates {
  public:
    MicrofacetCoordinates(const Vec3& wo, double n_wo, double n_other, double ax, double ay)
        : wo_(wo), n_wo_(n_wo), n_other_(n_other), ax_(ax), ay_(ay) {}

    Vec3 forward(const Vec3& wi) const {
        const bool reflection = wi.z * wo_.z > 0;
        Vec3 h = reflection ? normalize(wo_ + wi) : normalize(wi * n_other_ + wo_ * n_wo_);
        if (h.z < 0) h = -h;
        Vec3 v = normalize(Vec3(h.x / ax_, h.y / ay_, h.z));
        if (!reflection) v.z = -v.z;
        return v;
    }

    // wi with coordinates v and d omega_i / d omega_v, or nullopt if no wi has them.
    std::optional<Vec3> inverse(const Vec3& v, double* jacobian) const {
        const Vec3 u(ax_ * v.x, ay_ * v.y, std::abs(v.z));
        const double len = length(u);
        const Vec3 h = u / len;
        const double stretch = ax_ * ay_ / (len * len * len);
        Vec3 wi;
        if (v.z > 0) {
            const Vec3 hr = wo_.z > 0 ? h : -h;
            const double c = dot(wo_, hr);
            if (!(c > 0)) return std::nullopt;
            wi = hr * (2.0 * c) - wo_;
            if (!(wi.z * wo_.z > 0)) return std::nullopt;
            *jacobian = 4.0 * c * stretch;
            return wi;
        }
        if (!(dot(wo_, h) * wo_.z > 0)) return std::nullopt;
        const double eta = wo_.z > 0 ? n_other_ / n_wo_ : n_wo_ / n_other_;
        if (!refract(wo_, h, eta, &wi)) return std::nullopt;
        wi = normalize(wi);
        if (!(wi.z * wo_.z < 0)) return std::nullopt;
        const double ci = dot(wi, h), co = dot(wo_, h);
        const double d = n_other_ * ci + n_wo_ * co;
        *jacobian = d * d / (n_other_ * n_other_ * std::abs(ci)) * stretch;
        return wi;
    }

    // g carried to v: g(wi(v)) |d omega_i / d omega_v|, 0 where v has no preimage.
    Function pullBack(const Function& g) const {
        return [self = *this, g](const Vec3& v) {  // a copy: the function may outlive *this
            double jacobian;
            const std::optional<Vec3> wi = self.inverse(v, &jacobian);
            if (!wi) return 0.0;
            const double x = g(*wi);
            return x > 0 ? x * jacobian : x;  // a negative or NaN value is passed on
        };
    }

  private:
    Vec3 wo_;
    double n_wo_, n_other_, ax_, ay_;
};

}  // namespace candela::test

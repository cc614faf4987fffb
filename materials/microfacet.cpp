// The Trowbridge-Reitz (GGX) distribution (see microfacet.h). Every formula is written in the
// Cartesian components of the unit vectors rather than in tan(theta) and phi, so none divides by
// cos(theta) and all stay finite (or take their exact limit) at the horizon.
#include "materials/microfacet.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "geometry/sin_cos.h"
#include "spectral/constants.h"

namespace candela {

namespace {

// Raises an alpha below kSmoothAlpha (or NaN) to kSmoothAlpha.
double raiseAlpha(double alpha) {
    return alpha >= TrowbridgeReitz::kSmoothAlpha ? alpha : TrowbridgeReitz::kSmoothAlpha;
}

// The lowest z a sampled normal may have: the construction below gives z >= 0 exactly, and z = 0
// only on the rim of the visible half-disk (probability zero); the floor keeps the promise
// wm.z > 0 when rounding lands there.
constexpr double kMinNormalZ = 1e-12;

}  // namespace

TrowbridgeReitz::TrowbridgeReitz(double alpha_x, double alpha_y)
    : ax_(raiseAlpha(alpha_x)),
      ay_(raiseAlpha(alpha_y)),
      smooth_(!(alpha_x >= kSmoothAlpha) && !(alpha_y >= kSmoothAlpha)) {}

double TrowbridgeReitz::D(const Vec3& wm) const {
    if (!(wm.z > 0)) return 0.0;
    // For a unit wm, cos^4 (1 + tan^2 (cos^2 phi / ax^2 + sin^2 phi / ay^2)) equals
    // (x^2 / ax^2 + y^2 / ay^2 + z^2)^2: no tangent, finite up to the horizon. At the normal the
    // bracket is exactly 1 and D = 1 / (pi ax ay).
    const double sx = wm.x / ax_, sy = wm.y / ay_;
    const double e = sx * sx + sy * sy + wm.z * wm.z;
    return 1.0 / (kPi * ax_ * ay_ * e * e);  // 1/sr
}

double TrowbridgeReitz::Lambda(const Vec3& w) const {
    // alpha(phi)^2 tan^2(theta) = (ax^2 x^2 + ay^2 y^2) / z^2, symmetric in the sign of z.
    const double sx = ax_ * w.x, sy = ay_ * w.y;
    const double num = sx * sx + sy * sy;
    if (num == 0) return 0.0;  // normal incidence
    const double z2 = w.z * w.z;
    const double a2t2 = num / z2;
    if (!(a2t2 < std::numeric_limits<double>::infinity())) {
        return std::numeric_limits<double>::infinity();  // at (or rounding to) the horizon
    }
    // (-1 + sqrt(1 + x)) / 2 written as x / (2 (1 + sqrt(1 + x))): no cancellation at small x.
    return a2t2 / (2.0 * (1.0 + std::sqrt(1.0 + a2t2)));
}

double TrowbridgeReitz::G1(const Vec3& w) const {
    // 1 / (1 + Lambda) = 2 |z| / (|z| + sqrt(z^2 + ax^2 x^2 + ay^2 y^2)), the same value without
    // the infinity of Lambda at the horizon (G1 = 0 there).
    const double z = std::abs(w.z);
    const double sx = ax_ * w.x, sy = ay_ * w.y;
    const double denom = z + std::sqrt(z * z + sx * sx + sy * sy);
    return denom > 0 ? 2.0 * z / denom : 0.0;
}

double TrowbridgeReitz::G(const Vec3& wo, const Vec3& wi) const {
    // Height-correlated Smith (Heitz 2014, eq. 99); Lambda = inf at the horizon gives G = 0.
    return 1.0 / (1.0 + Lambda(wo) + Lambda(wi));
}

double TrowbridgeReitz::visibleD(const Vec3& w_in, const Vec3& wm) const {
    const Vec3 w = w_in.z < 0 ? -w_in : w_in;
    if (!(wm.z > 0)) return 0.0;
    const double w_dot_m = dot(w, wm);
    if (!(w_dot_m > 0)) return 0.0;
    // G1(w) / cos(theta) = 2 / (z + sqrt(z^2 + ax^2 x^2 + ay^2 y^2)): finite as z -> 0, so a
    // grazing w has the limit density sampleVisibleNormal draws from, not 0/0.
    const double sx = ax_ * w.x, sy = ay_ * w.y;
    const double denom = w.z + std::sqrt(w.z * w.z + sx * sx + sy * sy);
    if (!(denom > 0)) return 0.0;
    return 2.0 / denom * D(wm) * w_dot_m;  // 1/sr
}

Vec3 TrowbridgeReitz::sampleVisibleNormal(const Vec3& w_in, double u1, double u2) const {
    // Heitz 2018, "Sampling the GGX distribution of visible normals" (JCGT 7(4)), section 2.
    const Vec3 w = w_in.z < 0 ? -w_in : w_in;
    // The surface of roughness (ax, ay) is the alpha = 1 surface scaled by M = diag(1/ax, 1/ay, 1)
    // (slopes scale by alpha). Take w back to that configuration: M^-1 w = (ax x, ay y, z).
    const Vec3 wh = normalize(Vec3(ax_ * w.x, ay_ * w.y, w.z));
    // Orthonormal basis (t1, t2, wh); t1 is horizontal, so t2.z = sqrt(lensq) >= 0.
    const double lensq = wh.x * wh.x + wh.y * wh.y;
    const Vec3 t1 = lensq > 0 ? Vec3(-wh.y, wh.x, 0.0) / std::sqrt(lensq) : Vec3(1.0, 0.0, 0.0);
    const Vec3 t2 = cross(wh, t1);
    // Uniform point on the unit disk by the polar map (area-preserving, so the density of the
    // projected area is uniform) ...
    const double r = std::sqrt(u1);
    const double phi = 2.0 * kPi * u2;
    double sin_phi, cos_phi;
    sinCos(phi, &sin_phi, &cos_phi);
    const double p1 = r * cos_phi;
    double p2 = r * sin_phi;
    // ... warped onto the visible projection: the full half-disk in front plus the half-ellipse
    // of the hemisphere's lower rim, whose minor axis shrinks by (1 + cos) / 2.
    const double h = std::sqrt(std::max(0.0, 1.0 - p1 * p1));
    const double s = 0.5 * (1.0 + wh.z);
    p2 = (1.0 - s) * h + s * p2;
    // Reproject onto the hemisphere (its z >= 0 by construction; see kMinNormalZ).
    const double pz = std::sqrt(std::max(0.0, 1.0 - p1 * p1 - p2 * p2));
    const Vec3 nh = t1 * p1 + t2 * p2 + wh * pz;
    // Back to roughness (ax, ay): normals transform by M^-T = diag(ax, ay, 1).
    return normalize(Vec3(ax_ * nh.x, ay_ * nh.y, std::max(nh.z, kMinNormalZ)));
}

}  // namespace candela

// Urena, Fajardo and King (2013), written from the paper's equations (sections 3 and 4), with
// changes for speed and double-precision robustness, all algebraically identical to the paper:
//  - Omega from Van Oosterom and Strackee's triangle formula (see the header): one atan2 of
//    the product of the two triangles' (denominator + i numerator), instead of four internal
//    angles. Both half-angles lie in [0, pi) and so does their sum (Omega < 2 pi), so the
//    principal value of atan2 is the sum.
//  - the internal angles g2, g3 at the corners on x = x0, which the sampling step needs, are
//    never turned into angles: g - pi/2 has cosine and sine proportional to closed-form
//    (unnormalised) products, so exp(i (g2 + g3 - pi)) is the normalised product of two complex
//    numbers (no acos, which loses half the digits near 0 and pi at grazing views, and no
//    subtraction of 2 pi from four angles near pi/2 for small or far rectangles);
//  - the solid-angle coordinate au = u Omega + 2 pi - g2 - g3 is handled as pi + phi, with
//    cos(phi) and sin(phi) from those of u Omega and of g2 + g3 - pi by the angle-difference
//    identities: one sincos per sample, and no cos(au) near au = pi known only to ulp(pi);
//  - coordinates are divided by the largest of them, so any scale of scene works.
#include "geometry/spherical_rectangle.h"

#include <algorithm>
#include <cmath>

#include "geometry/sin_cos.h"

namespace candela {

SphericalRectangle::SphericalRectangle(const Vec3& ref, const Vec3& corner, const Vec3& x_hat,
                                       double len_x_m, const Vec3& y_hat, double len_y_m) {
    const Vec3 d = corner - ref;
    const Vec3 z_hat = cross(x_hat, y_hat);
    const double x0 = dot(d, x_hat), y0 = dot(d, y_hat);
    const double x1 = x0 + len_x_m, y1 = y0 + len_y_m;
    const double z = std::abs(dot(d, z_hat));  // the paper's flip of z: the rectangle below ref
    // In the plane (relative to the corners' distances, so 1 km away behaves like 1 m away) the
    // four planes through ref and the edges coincide and nothing below is defined.
    const double scale = std::max({std::abs(x0), std::abs(x1), std::abs(y0), std::abs(y1)});
    if (!(z > 1e-9 * scale) || !std::isfinite(scale)) return;
    const double unit = 1.0 / std::max(scale, z);
    x0_ = x0 * unit;
    x1_ = x1 * unit;
    y0_ = y0 * unit;
    y1_ = y1 * unit;
    z0_ = -z * unit;
    len_x_ = len_x_m * unit;
    len_y_ = len_y_m * unit;

    const double z2 = z0_ * z0_;
    r00_ = std::sqrt(x0_ * x0_ + y0_ * y0_ + z2);  // distances to the corners
    const double r10 = std::sqrt(x1_ * x1_ + y0_ * y0_ + z2);
    const double r11 = std::sqrt(x1_ * x1_ + y1_ * y1_ + z2);
    r01_ = std::sqrt(x0_ * x0_ + y1_ * y1_ + z2);
    // Triangles (00, 10, 11) and (00, 11, 01): dot products of their corner vectors, and the
    // triple product, the same for both: corner_00 . (edge_x x (edge_x + edge_y)) = z0 lx ly.
    const double d00_10 = x0_ * x1_ + y0_ * y0_ + z2;
    const double d00_11 = x0_ * x1_ + y0_ * y1_ + z2;
    const double d10_11 = x1_ * x1_ + y0_ * y1_ + z2;
    const double d00_01 = x0_ * x0_ + y0_ * y1_ + z2;
    const double d11_01 = x0_ * x1_ + y1_ * y1_ + z2;
    const double triple = -z0_ * len_x_ * len_y_;
    const double den1 = r00_ * r10 * r11 + d00_10 * r11 + d00_11 * r10 + d10_11 * r00_;
    const double den2 = r00_ * r11 * r01_ + d00_11 * r01_ + d00_01 * r11 + d11_01 * r00_;
    // Omega / 2 = arg((den1 + i triple) (den2 + i triple)).
    const double half =
        std::atan2(triple * (den1 + den2), den1 * den2 - triple * triple);  // in [0, pi)
    omega_sr_ = std::max(0.0, 2.0 * half);
    valid_ = omega_sr_ > 0 && std::isfinite(omega_sr_);
}

void SphericalRectangle::sample(double u1, double u2, double* s, double* t) const {
    const double z2 = z0_ * z0_, az = -z0_;
    // z components of the unit normals of the planes through ref and the edges y = y0, y = y1
    // (paper eq. 3: n0 = (0, z0, -y0), n2 = (0, -z0, y1), normalised).
    const double b0 = -y0_ / std::sqrt(y0_ * y0_ + z2);
    const double b1 = y1_ / std::sqrt(y1_ * y1_ + z2);
    // The internal angles at (x0, y1) and (x0, y0), between consecutive planes n2, n3 and n3, n0
    // (n3 = (z0, 0, -x0)): cos g = -n_i . n_j / (|n_i||n_j|) and sin g = |n_i x n_j| / (...) =
    // |z0| r / (...), r the distance to the shared corner. With g = pi/2 + e, cos e = sin g and
    // sin e = -cos g, so exp(i e2) ~ (|z0| r01, -x0 y1) and exp(i e3) ~ (|z0| r00, x0 y0).
    const double re23 = az * r01_ * az * r00_ + x0_ * y1_ * x0_ * y0_;
    const double im23 = az * x0_ * (y0_ * r01_ - y1_ * r00_);
    const double len23 = std::sqrt(re23 * re23 + im23 * im23);
    const double cos23 = re23 / len23, sin23 = im23 / len23;  // of e2 + e3 = g2 + g3 - pi

    // Step 1 (paper eq. 6-9): the plane x = xu cuts off solid angle u1 * Omega next to x = x0.
    // The two internal angles it makes with the edges y0, y1 sum to au = u1 Omega + 2 pi - g2 - g3
    // = pi + phi, phi = u1 Omega - (e2 + e3). With c = xu / sqrt(xu^2 + z0^2) the paper solves
    //   c = sign(f) / sqrt(f^2 + b0^2),  f = (cos(au) b0 - b1) / sin(au) = (cos(phi) b0 + b1) /
    //   sin(phi); written as sign(num) * den / sqrt(num^2 + b0^2 den^2) so sin(phi) = 0 is fine.
    const double a = u1 * omega_sr_;
    double sin_a, cos_a;
    sinCos(a, &sin_a, &cos_a);
    const double cos_phi = cos_a * cos23 + sin_a * sin23;
    const double sin_phi = sin_a * cos23 - cos_a * sin23;
    const double num = cos_phi * b0 + b1;
    const double den = sin_phi;
    const double norm = std::sqrt(num * num + b0 * b0 * den * den);
    double c = norm > 0 ? (num >= 0 ? den : -den) / norm : 0.0;
    c = std::clamp(c, -1.0, 1.0);
    const double sin2 = (1.0 - c) * (1.0 + c);
    double xu;
    if (sin2 > 0) {
        xu = c * az / std::sqrt(sin2);  // paper eq. 8: xu = -c z0 / sqrt(1 - c^2)
    } else {
        xu = c > 0 ? x1_ : x0_;
    }
    xu = std::clamp(xu, x0_, x1_);

    // Step 2 (paper eq. 10-12): on the segment x = xu, z = z0 the solid angle is uniform in
    // h = sin(elevation) = y / sqrt(d^2 + y^2), d the segment's distance from ref.
    const double d2 = xu * xu + z2, d = std::sqrt(d2);
    const double h0 = y0_ / std::sqrt(d2 + y0_ * y0_);
    const double h1 = y1_ / std::sqrt(d2 + y1_ * y1_);
    const double hv = (1.0 - u2) * h0 + u2 * h1;
    const double cos2 = (1.0 - hv) * (1.0 + hv);
    double yv;
    if (cos2 > 0) {
        yv = hv * d / std::sqrt(cos2);
    } else {
        yv = hv > 0 ? y1_ : y0_;
    }
    yv = std::clamp(yv, y0_, y1_);

    *s = std::clamp((xu - x0_) / len_x_, 0.0, 1.0);
    *t = std::clamp((yv - y0_) / len_y_, 0.0, 1.0);
}

}  // namespace candela

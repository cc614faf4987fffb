// Warps from [0,1)^2 to the unit disk, hemisphere, sphere, cone and triangle (see sampling.h).
// Each pdf is the reciprocal of the measure of the target domain (uniform warps) or cos/pi.
#include "geometry/sampling.h"

#include <algorithm>
#include <cmath>

#include "geometry/sin_cos.h"

namespace candela {

Vec3 sampleUniformDiskConcentric(double u1, double u2) {
    // Shirley and Chiu (1997): map the square [-1,1]^2 to the disk by concentric squares, which
    // keeps strata compact (no pinching at the centre as with r = sqrt(u1)).
    const double a = 2.0 * u1 - 1.0;
    const double b = 2.0 * u2 - 1.0;
    if (a == 0.0 && b == 0.0) return {0, 0, 0};
    // phi = (pi/4) (b/a), or pi/2 - (pi/4) (a/b): both within pi/4 of 0 or pi/2, so the
    // polynomial kernels apply without range reduction (cos(pi/2 - t) = sin t and back).
    double r, sin_phi, cos_phi;
    if (std::abs(a) > std::abs(b)) {
        r = a;
        const double phi = (kPi / 4.0) * (b / a);
        sin_phi = sinKernel(phi);
        cos_phi = cosKernel(phi);
    } else {
        r = b;
        const double t = (kPi / 4.0) * (a / b);
        sin_phi = cosKernel(t);
        cos_phi = sinKernel(t);
    }
    return {r * cos_phi, r * sin_phi, 0.0};
}

Vec3 sampleCosineHemisphere(double u1, double u2) {
    // Malley's method: uniform on the disk projected up onto the hemisphere gives pdf cos/pi.
    const Vec3 d = sampleUniformDiskConcentric(u1, u2);
    const double z = std::sqrt(std::max(0.0, 1.0 - d.x * d.x - d.y * d.y));
    return {d.x, d.y, z};
}

Vec3 sampleUniformSphere(double u1, double u2) {
    // Archimedes: z uniform in [-1, 1] is uniform on the sphere.
    const double z = 1.0 - 2.0 * u1;
    const double r = std::sqrt(std::max(0.0, 1.0 - z * z));
    double sin_phi, cos_phi;
    sinCos(2.0 * kPi * u2, &sin_phi, &cos_phi);
    return {r * cos_phi, r * sin_phi, z};
}

Vec3 sampleUniformHemisphere(double u1, double u2) {
    const double z = 1.0 - u1;  // in (0, 1]
    const double r = std::sqrt(std::max(0.0, 1.0 - z * z));
    double sin_phi, cos_phi;
    sinCos(2.0 * kPi * u2, &sin_phi, &cos_phi);
    return {r * cos_phi, r * sin_phi, z};
}

Vec3 sampleUniformCone(double u1, double u2, double cos_theta_max) {
    // cos(theta) uniform in [cos_max, 1]; written as a lerp so cos_theta stays in range.
    const double cos_theta = (1.0 - u1) + u1 * cos_theta_max;
    // 1 - cos^2 loses everything for tiny cones; (1 - c)(1 + c) keeps the digits.
    const double one_minus = u1 * (1.0 - cos_theta_max);
    const double sin_theta = std::sqrt(std::max(0.0, one_minus * (1.0 + cos_theta)));
    double sin_phi, cos_phi;
    sinCos(2.0 * kPi * u2, &sin_phi, &cos_phi);
    return {sin_theta * cos_phi, sin_theta * sin_phi, cos_theta};
}

void sampleUniformTriangle(double u1, double u2, double* b0, double* b1) {
    // The square-root map (Osada et al. 2002; pbrt's UniformSampleTriangle): uniform by area.
    const double su = std::sqrt(u1);
    *b0 = 1.0 - su;
    *b1 = u2 * su;
}

double sampleLinear(double u, double a, double b) {
    // The root in [0, 1] of the CDF, a x + (b - a) x^2 / 2 = u (a + b) / 2, written without the
    // cancellation of the textbook root when a and b are close.
    const double denominator = a + std::sqrt(a * a + u * (b * b - a * a));
    if (!(denominator > 0)) return 0.0;  // a = 0 and u = 0: the density's zero end
    return std::min(u * (a + b) / denominator, std::nextafter(1.0, 0.0));
}

void sampleBilinear(double u1, double u2, const double w[4], double* s, double* t) {
    // Integrating over s leaves a density in t linear between w00 + w10 and w01 + w11; given t,
    // the density in s is linear between the two edges' values at t.
    *t = sampleLinear(u2, w[0] + w[1], w[2] + w[3]);
    *s = sampleLinear(u1, (1 - *t) * w[0] + *t * w[2], (1 - *t) * w[1] + *t * w[3]);
}

double bilinearPdf(double s, double t, const double w[4]) {
    const double value =
        (1 - s) * (1 - t) * w[0] + s * (1 - t) * w[1] + (1 - s) * t * w[2] + s * t * w[3];
    return 4.0 * value / (w[0] + w[1] + w[2] + w[3]);
}

}  // namespace candela

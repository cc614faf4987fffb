// Warping functions: uniform random numbers in [0,1)^2 to directions and points, with their pdfs.
// Directions are in a local frame with z up (use Frame::toWorld). Tested with chi-square tests.
#pragma once

#include <cmath>

#include "geometry/vec3.h"
#include "spectral/constants.h"

namespace candela {

// Concentric mapping of Shirley and Chiu (1997) to the unit disk; returns (x, y, 0).
Vec3 sampleUniformDiskConcentric(double u1, double u2);

// Cosine-weighted hemisphere (Malley's method): pdf = cos(theta) / pi per sr.
Vec3 sampleCosineHemisphere(double u1, double u2);
inline double cosineHemispherePdf(double cos_theta) {
    return cos_theta > 0 ? cos_theta / kPi : 0.0;
}

// Uniform sphere: pdf = 1 / (4 pi) per sr.
Vec3 sampleUniformSphere(double u1, double u2);
inline constexpr double uniformSpherePdf() { return 1.0 / (4.0 * kPi); }

// Uniform hemisphere (z > 0): pdf = 1 / (2 pi).
Vec3 sampleUniformHemisphere(double u1, double u2);

// Uniform within the cone cos(theta) >= cos_theta_max around z: pdf = 1 / (2 pi (1 - cos_max)).
Vec3 sampleUniformCone(double u1, double u2, double cos_theta_max);
inline double uniformConePdf(double cos_theta_max) {
    return 1.0 / (2.0 * kPi * (1.0 - cos_theta_max));
}

// Uniform barycentrics (b0, b1) on a triangle (Heitz 2019's low-distortion map or the sqrt map).
void sampleUniformTriangle(double u1, double u2, double* b0, double* b1);

// x in [0, 1) with density proportional to a (1 - x) + b x (a, b >= 0, not both 0).
double sampleLinear(double u, double a, double b);
// (s, t) in [0, 1)^2 with the bilinear density through the corner values w at (s, t) = (0, 0),
// (1, 0), (0, 1), (1, 1) (all >= 0, sum > 0): t from its marginal, then s given t. Its density,
// mean 1 over the square, is bilinearPdf.
void sampleBilinear(double u1, double u2, const double w[4], double* s, double* t);
double bilinearPdf(double s, double t, const double w[4]);

}  // namespace candela

// Closed forms the validation cases compare against, written out from the textbooks (cited at
// each), independently of Candela's transport and materials code: the same formulas the tests in
// tests/scene_io/test_cie171.cpp and tests/transport/*.cpp use, so a case and its test agree.
#pragma once

#include <complex>

namespace candela::validation {

// Configuration factor of a differential planar element to a parallel a x b rectangle at
// height h, the element under one corner (Howell, "A catalog of radiation heat transfer
// configuration factors", B-3), with A = a/h, B = b/h:
//   Fc = 1/(2 pi) [A/sqrt(1+A^2) atan(B/sqrt(1+A^2)) + B/sqrt(1+B^2) atan(A/sqrt(1+B^2))].
double cornerParallel(double A, double B);
// Rectangle [x0, x1] x [z0, z1] (relative to the element) at height h, parallel: signed sum of
// four corner terms (Fc is odd in A and B).
double factorParallel(double x0, double x1, double z0, double z1, double h);
// Rectangle perpendicular to the element's plane at distance b, spanning [a0, a1] along the line
// of intersection and [c0, c1] (c0 >= 0) out of the plane (Howell):
//   G(a, c) = 1/(2 pi) [atan(a/b) - b/sqrt(b^2+c^2) atan(a/sqrt(b^2+c^2))], four-term sum.
double factorPerpendicular(double a0, double a1, double c0, double c1, double b);
// Element parallel to a disk of radius a at distance H, its normal passing r from the centre
// (Howell, planar element to parallel disk).
double factorParallelDisk(double a, double H, double r);

// Clear or absorbing pane of index n, thickness d, in air, at incidence theta (Born and Wolf
// 1.5.2 per polarisation, incoherent multiple reflections, tau = exp(-sigma d / cos theta_t)):
//   T = 1/2 sum_{s,p} (1 - r)^2 tau / (1 - r^2 tau^2).
double paneTransmittance(double theta_rad, double n, double sigma_per_m, double thickness_m);
// Smooth conductor of complex index N in vacuum, unpolarised Fresnel reflectance.
double conductorReflectance(double cos_i, std::complex<double> N);

// CIE 171's glass (6 mm, n = 1.52, normal internal transmittance 0.95712: G. Ward,
// Radiance-general, "Glass transmittance", 6 March 2017), sigma = -ln(0.95712) / 6 mm.
constexpr double kCieGlassIor = 1.52, kCieGlassThickness_m = 0.006;
double cieGlassAbsorption_per_m();

// E / L for a Lambertian emitter of unit luminance seen through a weight w(cos theta) over a
// rectangle or disk in a plane at distance H parallel to the receiver: int w(H/d) H^2 / d^4 dA
// (Simpson / trapezoid quadrature converged to 1e-9; with w = 1 it is pi F).
double rectangleIntegral(double x0, double x1, double z0, double z1, double H,
                         double (*w)(double cos_theta, const void* param), const void* param);
double diskIntegral(double a, double H, double r, double (*w)(double cos_theta, const void* param),
                    const void* param);

}  // namespace candela::validation

// sin and cos of one angle together, for the sampling maps (an angle per light or BSDF sample):
// Sun's fdlibm kernels __kernel_sin and __kernel_cos (minimax polynomials on [-pi/4, pi/4],
// error below one ulp) after a Cody-Waite reduction by the nearest multiple n of pi/2 (pi/2 split
// as a 33-bit head and a tail, so n pi/2 is subtracted exactly for the small n of sampling
// angles). libm's sincos pays for range checks and argument tables meant for any double; the gain
// is measured only inside the renderer (README Benchmarks: 43c860e, about 1% of a render), not by
// a benchmark of its own. For |x| > kSinCosFastLimit it defers to std::sin and std::cos.
#pragma once

#include <cmath>

namespace candela {

inline constexpr double kSinCosFastLimit = 64.0;  // rad; n <= 41, n * head exact in 53 bits

// fdlibm's kernels for |r| <= pi/4.
inline double sinKernel(double r) {
    constexpr double S1 = -1.66666666666666324348e-01, S2 = 8.33333333332248946124e-03,
                     S3 = -1.98412698298579493134e-04, S4 = 2.75573137070700676789e-06,
                     S5 = -2.50507602534068634195e-08, S6 = 1.58969099521155010221e-10;
    const double z = r * r;
    const double p = S2 + z * (S3 + z * (S4 + z * (S5 + z * S6)));
    return r + z * r * (S1 + z * p);
}
inline double cosKernel(double r) {
    constexpr double C1 = 4.16666666666666019037e-02, C2 = -1.38888888888741095749e-03,
                     C3 = 2.48015872894767294178e-05, C4 = -2.75573143513906633035e-07,
                     C5 = 2.08757232129817482790e-09, C6 = -1.13596475577881948265e-11;
    const double z = r * r;
    const double p = z * (C1 + z * (C2 + z * (C3 + z * (C4 + z * (C5 + z * C6)))));
    const double hz = 0.5 * z, w = 1.0 - hz;
    return w + (((1.0 - w) - hz) + z * p);  // 1 - z/2 + z p with the rounding of 1 - z/2 kept
}

inline void sinCos(double x, double* sin_x, double* cos_x) {
    if (!(std::abs(x) <= kSinCosFastLimit)) {
        *sin_x = std::sin(x);
        *cos_x = std::cos(x);
        return;
    }
    constexpr double kTwoOverPi = 6.36619772367581382433e-01;
    constexpr double kPiOver2Head = 1.57079632673412561417e+00;  // first 33 bits of pi/2
    constexpr double kPiOver2Tail = 6.07710050650619224932e-11;  // pi/2 - head
    // The nearest quadrant (a truncating conversion, one instruction; nearbyint is a libm call).
    const int q = static_cast<int>(x * kTwoOverPi + (x >= 0 ? 0.5 : -0.5));
    const double n = q;
    const double r = (x - n * kPiOver2Head) - n * kPiOver2Tail;
    const double s = sinKernel(r), c = cosKernel(r);
    switch (q & 3) {
        case 0:
            *sin_x = s, *cos_x = c;
            break;
        case 1:
            *sin_x = c, *cos_x = -s;
            break;
        case 2:
            *sin_x = -s, *cos_x = -c;
            break;
        default:
            *sin_x = -c, *cos_x = s;
            break;
    }
}

}  // namespace candela

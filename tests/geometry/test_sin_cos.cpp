// sinCos (geometry/sin_cos.h): exact values at angles with closed-form sines and cosines, and
// agreement with libm to within 2 ulp-of-1 (4.4e-16) over the range sampling maps use and beyond.
#include <catch2/catch.hpp>
#include <algorithm>
#include <cmath>

#include "geometry/sin_cos.h"
#include "spectral/constants.h"

using namespace candela;

TEST_CASE("sinCos: closed-form angles", "[analytic]") {
    struct Angle {
        double x, sin_x, cos_x;
    };
    // sin and cos of 0, pi/6, pi/4, pi/3, pi/2, 2 pi/3, pi, 3 pi/2, -pi/4 (high-school values).
    const double h = std::sqrt(0.5), t = std::sqrt(3.0) / 2;
    const Angle angles[] = {{0, 0, 1},          {kPi / 6, 0.5, t},      {kPi / 4, h, h},
                            {kPi / 3, t, 0.5},  {kPi / 2, 1, 0},        {2 * kPi / 3, t, -0.5},
                            {kPi, 0, -1},       {1.5 * kPi, -1, 0},     {-kPi / 4, -h, h}};
    for (const Angle& a : angles) {
        double s, c;
        sinCos(a.x, &s, &c);
        CHECK(s == Approx(a.sin_x).margin(4.5e-16));
        CHECK(c == Approx(a.cos_x).margin(4.5e-16));
    }
}

TEST_CASE("sinCos: agrees with libm inside and outside its fast range", "[analytic]") {
    double worst = 0;
    for (int i = -200000; i <= 200000; ++i) {
        const double x = i * (70.0 / 200000);  // [-70, 70] rad: past kSinCosFastLimit = 64
        double s, c;
        sinCos(x, &s, &c);
        worst = std::max({worst, std::abs(s - std::sin(x)), std::abs(c - std::cos(x))});
    }
    CHECK(worst <= 4.5e-16);
    double s, c;
    sinCos(1e6, &s, &c);  // far out: libm's own answer
    CHECK(s == std::sin(1e6));
    CHECK(c == std::cos(1e6));
}

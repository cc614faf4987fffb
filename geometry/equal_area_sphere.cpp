// Clarberg's equal-area square <-> sphere mapping (see equal_area_sphere.h for the equations).
#include "geometry/equal_area_sphere.h"

#include <algorithm>
#include <cmath>

#include "geometry/sin_cos.h"
#include "spectral/constants.h"

namespace candela {

Vec3 equalAreaSquareToSphere(SquarePoint p) {
    const double a = 2.0 * std::clamp(p.u, 0.0, 1.0) - 1.0;
    const double b = 2.0 * std::clamp(p.v, 0.0, 1.0) - 1.0;
    const double abs_a = std::abs(a), abs_b = std::abs(b);
    // Signed distance from the diamond |a| + |b| = 1 (the equator): positive inside (north).
    const double from_equator = 1.0 - (abs_a + abs_b);
    const double r = 1.0 - std::abs(from_equator);  // 0 at the poles, 1 on the equator
    const double phi = r == 0.0 ? kPi / 4.0 : (kPi / 4.0) * ((abs_b - abs_a) / r + 1.0);
    const double z = std::copysign(1.0 - r * r, from_equator);
    // The ring at height z has radius sqrt(1 - z^2) = r sqrt(2 - r^2).
    const double ring = r * std::sqrt(std::max(0.0, 2.0 - r * r));
    double sin_phi, cos_phi;
    sinCos(phi, &sin_phi, &cos_phi);
    return {std::copysign(cos_phi, a) * ring, std::copysign(sin_phi, b) * ring, z};
}

SquarePoint equalAreaSphereToSquare(const Vec3& d_in) {
    const Vec3 d = normalize(d_in);
    const double abs_x = std::abs(d.x), abs_y = std::abs(d.y);
    // Inverse of z = +-(1 - r^2); phi in [0, pi/2] within the quadrant of (|x|, |y|).
    const double r = std::sqrt(std::max(0.0, 1.0 - std::abs(d.z)));
    const double phi = (abs_x == 0.0 && abs_y == 0.0) ? 0.0 : std::atan2(abs_y, abs_x);
    // In the first quadrant of the northern diamond: |b| = r phi / (pi/2), |a| = r - |b|.
    double b = r * phi * (2.0 / kPi);
    double a = r - b;
    if (d.z < 0.0) {
        // Southern octant: the triangle outside the diamond, mirrored across a + b = 1.
        const double a_north = a;
        a = 1.0 - b;
        b = 1.0 - a_north;
    }
    a = std::copysign(a, d.x);
    b = std::copysign(b, d.y);
    return {0.5 * (a + 1.0), 0.5 * (b + 1.0)};
}

SquarePoint wrapEqualAreaSquare(SquarePoint p) {
    if (p.u < 0.0) {
        p.u = -p.u;  // across u = 0, then across v = 1/2
        p.v = 1.0 - p.v;
    } else if (p.u > 1.0) {
        p.u = 2.0 - p.u;  // across u = 1, then across v = 1/2
        p.v = 1.0 - p.v;
    }
    if (p.v < 0.0) {
        p.v = -p.v;  // across v = 0, then across u = 1/2
        p.u = 1.0 - p.u;
    } else if (p.v > 1.0) {
        p.v = 2.0 - p.v;  // across v = 1, then across u = 1/2
        p.u = 1.0 - p.u;
    }
    return p;
}

void wrapEqualAreaPixel(int* x, int* y, int width, int height) {
    // Pixel i covers [i, i + 1) / n: mirroring the point (i + 1/2) / n across 0 gives pixel -1 - i,
    // across 1 gives 2n - 1 - i, across 1/2 gives n - 1 - i.
    if (*x < 0) {
        *x = -1 - *x;
        *y = height - 1 - *y;
    } else if (*x >= width) {
        *x = 2 * width - 1 - *x;
        *y = height - 1 - *y;
    }
    if (*y < 0) {
        *y = -1 - *y;
        *x = width - 1 - *x;
    } else if (*y >= height) {
        *y = 2 * height - 1 - *y;
        *x = width - 1 - *x;
    }
}

}  // namespace candela

// Clarberg's equal-area octahedral mapping between the unit square [0,1]^2 and the unit sphere
// (P. Clarberg, "Fast equal-area mapping of the (hemi)sphere using SIMD", JGT 13(3), 2008), in the
// orientation pbrt-v4 uses for its image infinite lights and goniometric lights
// (EqualAreaSquareToSphere / EqualAreaSphereToSquare / WrapEqualAreaSquare in
// src/pbrt/util/math.cpp), so that an image written for pbrt maps to the same directions here.
//
// With a = 2u - 1, b = 2v - 1 in [-1,1]^2 and r = 1 - |1 - (|a| + |b|)| in [0, 1]:
//   z = sign(1 - |a| - |b|) (1 - r^2)            (the inner diamond |a|+|b| < 1 is z > 0)
//   phi = (pi/4) ((|b| - |a|) / r + 1)            (azimuth within the quadrant, in [0, pi/2])
//   (x, y) = r sqrt(2 - r^2) (sign(a) cos phi, sign(b) sin phi).
// Every square region of area A maps to a sphere region of solid angle 4 pi A:
// d(omega) = 4 pi du dv (sr per unit square area), the property the pdf of a sampled image uses.
//
// Known points: square centre (1/2, 1/2) -> +z; the four corners -> -z; edge midpoints
// (1, 1/2) -> +x, (0, 1/2) -> -x, (1/2, 1) -> +y, (1/2, 0) -> -y; the diamond |a| + |b| = 1 is the
// equator. The square's edges fold onto the southern octants: (u, 0) and (1 - u, 0) are the same
// direction (likewise for each edge), which is what the wrap rule below uses.
//
// pbrt-v4 addresses an image's pixels by (u, v) = ((x + 1/2) / width, (y + 1/2) / height) with
// pixel row y = 0 the first (top) row of the file; callers reading images keep that convention.
#pragma once

#include "geometry/vec3.h"

namespace candela {

// A point of the unit square [0,1]^2 (dimensionless).
struct SquarePoint {
    double u = 0, v = 0;
};

// Square -> sphere; p in [0,1]^2 (clamped), returns a unit vector.
Vec3 equalAreaSquareToSphere(SquarePoint p);

// Sphere -> square, the inverse of equalAreaSquareToSphere; d need not be normalised (it is),
// d != 0. Uses the exact atan2 (pbrt-v4 uses a polynomial fit of atan with error ~1e-6).
SquarePoint equalAreaSphereToSquare(const Vec3& d);

// Maps a point up to one unit outside the square to the square point of the same direction's
// neighbour across the edge: mirror across the edge, then across the square's perpendicular
// midline (pbrt-v4's WrapEqualAreaSquare). Used by bilinear lookups whose 2x2 footprint crosses
// an edge; points already inside are returned unchanged.
SquarePoint wrapEqualAreaSquare(SquarePoint p);

// The same rule on pixel indices of a width x height image over the square (pbrt-v4's
// OctahedralSphere wrap mode): pixel x = -1 is pixel 0 of the mirrored row, x = width is pixel
// width-1 of the mirrored row, likewise in y. Indices up to one image outside are supported.
// This is the pixel form of wrapEqualAreaSquare at pixel centres on all four edges; pbrt-v4's
// RemapPixelCoords does so on the high edges but maps x = -1 to 1 (and y = -1 to 1) on the low
// ones, a half-pixel difference within half a pixel of those edges.
void wrapEqualAreaPixel(int* x, int* y, int width, int height);

}  // namespace candela

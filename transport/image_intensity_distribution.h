// The angular intensity distribution of a goniometric light: a grid of relative intensities over
// the sphere of directions (SPEC.md sections 3 and 9; pbrt-v4's GoniometricLight). The grid is
// a relative shape, no absolute unit: the light's `intensity` or `flux` sets the size. This file
// takes a float grid and knows nothing of image files (scene_io/goniometric_image.h reads them).
//
// Frame: the grid lives in a local frame (X, Y, Z) given as three orthonormal world directions,
// of either handedness (pbrt-v4's y/z swap makes its frame a mirror image). A world direction d
// has local coordinates (d.X, d.Y, d.Z).
//
// Mappings from a local direction to grid coordinates (u, v) in [0,1]^2, pixel (i, j) with row
// j = 0 the first (top) row centred at ((i + 1/2) / width, (j + 1/2) / height):
//   EqualArea: Clarberg's octahedral map (geometry/equal_area_sphere.h, pbrt-v4's orientation):
//              the grid centre is +Z, the corners -Z, (1, 1/2) is +X, (1/2, 1) is +Y (the bottom
//              edge's midpoint; the top edge's midpoint is -Y). Square grids only. Every pixel
//              covers the same solid angle, 4 pi / (width height) sr.
//   LatLong:   u = phi / (2 pi) with phi = atan2(Y, X) in [0, 2 pi), v = theta / pi with theta
//              the angle from +Z (pbrt-v3's goniometric convention): the top row is about +Z,
//              the bottom row about -Z, column 0 starts at +X and runs toward +Y.
// Interpolation:
//   Bilinear: between pixel centres. EqualArea grids wrap across their edges by the octahedral
//             rule (wrapEqualAreaPixel); LatLong grids repeat in u and clamp in v (the rows
//             nearest the poles are held constant over their last half pixel).
//   Nearest:  the value of the pixel containing (u, v), pbrt-v4's GoniometricLight::I lookup.
// Either way the interpolant is a convex mix of pixel values equal to each pixel's value at its
// centre, so its maximum over the sphere is the largest pixel value P_max.
//
// shape(d) = interpolated(d) / P_max (1 at the brightest pixel's centre: `intensity` is the
// peak). fluxPerIntensity_sr() = int shape dw, exactly (to rounding) for the interpolant:
//   EqualArea, nearest:  (4 pi / (w h)) sum_ij P_ij / P_max  (equal-area pixels).
//   EqualArea, bilinear: dw = 4 pi du dv and the interpolant is a sum of pixel tents; each tent
//             integrates over the square to (1/(w h)) a_i b_j with a = 1 for interior columns,
//             7/8 for the edge columns and 1/8 for the ghost columns -1 and w (whose values are
//             the wrapped pixels'), likewise b in rows (w = 1: a_0 = 3/4).
//   LatLong:  dw = 2 pi^2 sin(pi v) du dv; columns integrate to 1/w each (periodic, either
//             interpolation); rows carry the closed-form integral of their tent (bilinear) or box
//             (nearest) times sin(pi v).
// No sampling is provided: point lights are delta lights, reached by next-event estimation and
// by sensors' exact delta-light sums, neither of which samples directions from the light.
#pragma once

#include <vector>

#include "geometry/vec3.h"
#include "transport/intensity_distribution.h"

namespace candela {

enum class SphereMapping { EqualArea, LatLong };
enum class PixelInterpolation { Bilinear, Nearest };

// Relative intensities (dimensionless, >= 0 and finite), rows from the top.
struct IntensityGrid {
    int width = 0, height = 0;
    std::vector<double> values;  // width * height, values[j * width + i]
    double at(int i, int j) const { return values[static_cast<size_t>(j) * width + i]; }
};

// World directions of the grid's local axes; orthonormal (checked to 1e-6), either handedness.
struct GridFrame {
    Vec3 x, y, z;
};

class ImageIntensityDistribution final : public IntensityDistribution {
  public:
    // InputError (message without a file name; the reader adds it) if the grid is empty, has a
    // negative or non-finite value, is zero everywhere, is not square for EqualArea, or the frame
    // is not orthonormal.
    ImageIntensityDistribution(IntensityGrid grid, SphereMapping mapping,
                               PixelInterpolation interpolation, const GridFrame& frame);

    double shape(const Vec3& direction) const override { return relative(direction) / peak_; }
    double fluxPerIntensity_sr() const override { return flux_per_peak_sr_; }

    // The interpolated grid value toward a world direction (the grid's own scale).
    double relative(const Vec3& direction) const;
    double peakValue() const { return peak_; }  // P_max
    // Grid coordinates (u, v) of a world direction under this mapping.
    void gridCoordinates(const Vec3& direction, double* u, double* v) const;
    const GridFrame& frame() const { return frame_; }

  private:
    double pixel(int i, int j) const;  // with the mapping's wrap rule for i, j one step outside
    double integral_sr() const;        // int interpolated dw

    IntensityGrid grid_;
    SphereMapping mapping_;
    PixelInterpolation interpolation_;
    GridFrame frame_;
    double peak_ = 0, flux_per_peak_sr_ = 0;
};

}  // namespace candela

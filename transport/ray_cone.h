// Ray cones: the footprint a ray stands for, for texture level of detail (Akenine-Moller,
// Nilsson, Andersson, Barre-Brisebois, Toth and Karras, "Texture Level of Detail Strategies for
// Real-Time Ray Tracing", Ray Tracing Gems, 2019, chapter 20).
//
// A cone around each ray has a width w (m) at the ray's origin and a spread angle gamma (rad);
// after a distance t it is w + gamma t wide (the paper's small-angle propagation).
//   - Camera rays start at the pinhole with w = 0 and gamma = the pixel's spread angle,
//     atan(2 tan(fov_x / 2) / width_px) (the paper's pixel spread angle with the horizontal
//     field of view; Candela's pixels are square): at distance t the cone is one pixel wide.
//   - At every bounce the cone goes on from the width it has reached, so it widens along the
//     whole path length: w' = w + gamma t, gamma' = gamma + beta with the surface spread angle
//     beta = 0, the surface taken as flat (the paper's beta from curvature is left out, so a
//     convex mirror under-filters what it reflects). Rough and diffuse bounces follow the same
//     rule: the texture seen after them is already averaged by the Monte Carlo integral over the
//     lobe, and widening the cone by the lobe would blur texture into lighting where the two
//     vary together (a bias) to remove noise the estimator removes anyway.
//   - Sensor rays (irradiance and radiance sensors have no pixel) are points: w = gamma = 0,
//     every texture they reach is read at its finest level.
// Where the cone meets a surface at angle theta (cos theta = |n . d|) its cross-section w covers
// w / |cos theta| along the tilt: the footprint is that width, isotropically (as in the paper;
// it over-blurs across the tilt at grazing angles), in (u, v) units after times uv_per_m
// (geometry/shape.h), which ShadingPoint::uv_width carries to the texture.
#pragma once

#include <cmath>

namespace candela {

struct RayCone {
    double width_m = 0;     // at the ray's origin
    double spread_rad = 0;  // full angle; 0 with width 0 is a plain ray

    // The cone after t_m metres: where the ray meets a surface, and where the next ray starts.
    RayCone after(double t_m) const { return {width_m + spread_rad * t_m, spread_rad}; }
};

// The footprint's width in (u, v) units for a cone of width_m meeting a surface at |cos theta| =
// abs_cos with uv_per_m (u, v) units per metre; 0 for a point cone or a surface without (u, v).
inline double footprintUvWidth(double width_m, double abs_cos, double uv_per_m) {
    if (!(width_m > 0) || !(uv_per_m > 0)) return 0.0;
    // Edge-on: the widest footprint, which the texture clamps to its coarsest level.
    return abs_cos > 0 ? width_m / abs_cos * uv_per_m : INFINITY;
}

}  // namespace candela

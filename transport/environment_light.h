// An image-based environment light (SPEC.md section 3, `"type": "environment"`): radiance from
// every direction, read from an RGB image (linear Rec.709) wrapped around the scene.
//
// Radiance: the pixel a direction falls in (nearest lookup, as pbrt-v4's ImageInfiniteLight),
// its rgb uplifted to an emission spectrum (spectral/rgb_illuminant_table.h: rgb (1, 1, 1) is
// exactly D65), times the light's factor k:
//     L(w, lambda) = k s_rgb(w)(lambda)  W/m2/sr/nm.
// So k D65(lambda) is what a pixel of rgb (1, 1, 1) radiates (D65 = 1 at 560 nm).
//
// Mappings, in the map's own frame (x, y, z), z its pole; image rows from the top:
//   latlong (equirectangular, width x height, any aspect): at image point (u, v) in [0,1]^2
//     (u = (x + 1/2) / width for the centre of pixel column x, v likewise down the rows),
//     theta = pi v from the pole and phi = 2 pi u:
//         w_map = (sin theta sin phi, -sin theta cos phi, cos theta),
//     so the top row is the pole +z, the bottom row -z, the left edge looks along the map's -y,
//     a quarter across along +x, the middle along +y, three quarters across along -x.
//   equal_area (square): pbrt-v4's equal-area octahedral square (geometry/equal_area_sphere.h),
//     pixel (x, y) at (u, v) = ((x + 1/2) / n, (y + 1/2) / n), centre +z.
// The frame's world axes (EnvironmentFrame) come from `up` and `rotate_deg`
// (environmentFrameFromUp) or a matrix (the pbrt-v4 light transform).
//
// Sampling (next-event estimation): a pixel with probability proportional to its luminance
// times its solid angle (PiecewiseConstant2D), then a direction uniform in solid angle inside
// it, so the pdf per sr is constant over each pixel, P(pixel) / Omega(pixel), exactly
// proportional to the (luminance of the) radiance: latlong pixels are uniform in phi and cos
// theta (Omega = (2 pi / width)(cos theta_top - cos theta_bottom)), equal-area pixels uniform in
// the square (Omega = 4 pi / n^2). The path tracer weighs these samples against BSDF samples
// with the power heuristic (pdf() for the escaped rays).
#pragma once

#include <vector>

#include "geometry/piecewise_constant_2d.h"
#include "spectral/dense_spectrum.h"
#include "spectral/rgb_illuminant_table.h"
#include "transport/light.h"

namespace candela {

enum class EnvironmentMapping { LatLong, EqualArea };

// An RGB image in memory: width x height pixels, rows from the top, 3 floats each (linear
// Rec.709, finite and >= 0: checked by the scene loader).
struct EnvironmentImage {
    int width = 0, height = 0;
    std::vector<float> rgb;
    const float* at(int x, int y) const { return &rgb[(static_cast<size_t>(y) * width + x) * 3]; }
};

// World directions of the map's x, y, z axes: orthonormal, either handedness.
struct EnvironmentFrame {
    Vec3 x{1, 0, 0}, y{0, 1, 0}, z{0, 0, 1};
    Vec3 toWorld(const Vec3& m) const { return x * m.x + y * m.y + z * m.z; }
    Vec3 toMap(const Vec3& w) const { return {dot(w, x), dot(w, y), dot(w, z)}; }
};

// The frame for `up` (the map's pole, any non-zero vector) and `rotate_deg` (about up,
// counter-clockwise seen from above: the right-hand rule). With rotate_deg = 0 the latlong
// image's left edge (the map's -y axis) f0 is world -z projected onto the horizon, or world -x
// when up is within 25.8 degrees of the z axis (|up_z| > 0.9), and the map's x axis is f0 x up.
// For up = +y this is Mitsuba 3's envmap convention: left edge -z, a quarter across +x, middle
// +z, three quarters -x. The frame is left-handed, so the image reads unmirrored from inside.
EnvironmentFrame environmentFrameFromUp(const Vec3& up, double rotate_deg);

// The map's pixel of a direction in the map frame, and back.
struct EnvironmentPixel {
    int x = 0, y = 0;
};

class EnvironmentLight final : public Light {
  public:
    // radiance_scale_W_m2_sr_nm: k above (W/m2/sr/nm per unit of D65). std::invalid_argument on
    // an empty image, a non-square equal_area image, or a pixel of negative or non-finite
    // luminance (the scene loader checks every channel first, with file, key and pixel).
    EnvironmentLight(EnvironmentImage image, EnvironmentMapping mapping,
                     const EnvironmentFrame& frame, double radiance_scale_W_m2_sr_nm, double min_nm,
                     double max_nm);

    LightSample sample(const Vec3& p, const Vec3& n, const SampledWavelengths& wl, double u1,
                       double u2, LightSampling how) const override;
    bool isDelta() const override { return false; }
    // Radiance arriving from direction wi (unit, pointing away from the receiver, toward the
    // sky), W/m2/sr/nm.
    SampledSpectrum radiance(const Vec3& wi, const SampledWavelengths& wl) const;
    // The pdf per sr with which sample() picks wi (0 where the map is black).
    double pdf(const Vec3& wi) const;

  private:
    EnvironmentPixel pixelOf(const Vec3& w_map) const;
    // The direction (map frame) at fractions (fx, fy) in [0,1)^2 inside a pixel, uniform in
    // solid angle within it (fx, fy = 1/2: near its centre).
    Vec3 directionIn(int x, int y, double fx, double fy) const;
    double pixelSolidAngle_sr(int y) const;
    SampledSpectrum radianceOfPixel(const EnvironmentPixel& px, const SampledWavelengths& wl) const;
    double pdfOfPixel(const EnvironmentPixel& px) const;

    EnvironmentImage image_;
    EnvironmentMapping mapping_;
    EnvironmentFrame frame_;
    const RgbIlluminantTable& table_;
    DenseSpectrum d65_times_factor_;  // k D65(lambda), W/m2/sr/nm
    PiecewiseConstant2D distribution_;
    std::vector<double> row_cos_;  // latlong: cos theta at the row boundaries (height + 1)
};

// The map's content with k = 1, for its amounts (scene_io): its illuminance on a plane facing
// the map's pole (+z) from the upper hemisphere, E = int_{z > 0} L cos dw, photometric
// (K_m int V E_lambda dl over 360-830 nm clipped to the scene range, lx) and radiometric (int
// over [min_nm, max_nm], W/m2). Per pixel the blended node integrals of the illuminant table
// times the pixel's cosine-weighted solid angle above the horizon: exact in theta for latlong
// rows, the pixel centre's cosine times 4 pi / n^2 for equal-area pixels (8 x 8 sub-points in
// the pixels the horizon crosses).
struct EnvironmentIlluminance {
    double photometric_lx = 0;
    double radiometric_W_m2 = 0;
};
EnvironmentIlluminance environmentUpperIlluminance(const EnvironmentImage& image,
                                                   EnvironmentMapping mapping, double min_nm,
                                                   double max_nm);

}  // namespace candela

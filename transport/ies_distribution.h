// The angular intensity distribution of a measured luminaire: an IES LM-63 photometric web (the
// candela table of a goniophotometer) interpolated over the sphere (SPEC.md section 3,
// `"distribution": {"ies": "file.ies"}`). scene_io/ies_file.h reads the file and fills PhotometricWeb;
// this file knows nothing of files.
//
// Photometric types and their angles (LM-63-2002 section 3; IES LM-75 for the goniometers),
// in the luminaire frame built from the light's axis f (see IesDistribution for p):
//   C (1): polar axis along f (nadir for a downlight). Vertical angle theta = angle from f,
//          0..180; horizontal angle phi about f, counterclockwise seen looking along f (from above
//          for a downlight, LM-63's convention): phi = 0 along p, phi = 90 along q = p x f.
//          d = cos(theta) f + sin(theta) (cos(phi) p + sin(phi) q),  dw = sin(theta) dtheta dphi.
//          Horizontal ranges: [0] rotationally symmetric, [0, 90] quadrant symmetric, [0, 180]
//          bilateral about the 0-180 plane, [90, 270] bilateral about the 90-270 plane, [0, >180
//          .. 360] no symmetry (periodic, the gap to 360 interpolated to phi = 0). Vertical range
//          any sub-range of [0, 180] (0-90, 90-180, 0-180 in practice); zero outside it.
//   B (2): polar axis along p (horizontal, lateral); u = f x p is "up" (+y for a floodlight aimed
//          along +z). Vertical angle V = rotation about p (f turns toward u: the B-plane angle),
//          horizontal angle H = angle out of the plane (f, u) toward p (the in-plane beta of the
//          B-beta system of CIE 121 / LM-75).
//          d = cos(H) (cos(V) f + sin(V) u) + sin(H) p,  dw = cos(H) dH dV.
//   A (3): polar axis along u. Horizontal angle H = rotation about u (f turns toward p), vertical
//          angle V = elevation toward u.
//          d = cos(V) (cos(H) f + sin(H) p) + sin(V) u,  dw = cos(V) dV dH.
//   For A and B both angles lie in [-90, 90]; a table starting at 0 is mirrored (symmetric about
//   0), and directions outside the measured ranges (e.g. behind the luminaire) get zero.
//
// Interpolation: in the vertical angle a monotone piecewise cubic Hermite (Steffen 1990, A&A
// 239, 443: no overshoot, so the peak of the interpolant is the largest table value), in the
// horizontal angle linear; both exact at the measured angles and continuous everywhere.
//
// shape(d) = I(d) / I_peak (1 at the largest table value); fluxPerIntensity_sr() = int shape dw
// and totalFlux_lm() = int I dw, both by Gauss-Legendre quadrature on every cell of the
// interpolated web (exact to rounding for the cubic-times-trigonometric integrand to ~1e-10).
#pragma once

#include <vector>

#include "geometry/vec3.h"
#include "transport/intensity_distribution.h"

namespace candela {

enum class PhotometricType { C = 1, B = 2, A = 3 };

// The measured web. candela_cd[h * vertical_deg.size() + v] is the intensity (cd) at
// (vertical_deg[v], horizontal_deg[h]): for each horizontal angle, all vertical angles, as in the
// file, already multiplied by whatever factors the reader applies (scene_io/ies_file.h).
struct PhotometricWeb {
    PhotometricType type = PhotometricType::C;
    std::vector<double> vertical_deg;    // strictly increasing
    std::vector<double> horizontal_deg;  // strictly increasing
    std::vector<double> candela_cd;      // >= 0
};

class IesDistribution final : public IntensityDistribution {
  public:
    // axis: photometric zero (nadir for type C, the 0-0 ray for A and B) in world space.
    // p (horizontal angle 0 for type C, the lateral axis for A and B) is world x made
    // perpendicular to the axis, or world z when the axis is (within 1e-6) parallel to x.
    // For the default axis [0, -1, 0]: p = +x, q = p x f = -z (type C phi = 90), u = f x p = +z.
    // Throws InputError when the angle ranges are not one of the forms above or I_peak = 0.
    IesDistribution(PhotometricWeb web, const Vec3& axis);

    double shape(const Vec3& direction) const override;
    double fluxPerIntensity_sr() const override { return flux_lm_ / peak_cd_; }

    // I(direction) in cd (the web's units).
    double intensity_cd(const Vec3& direction) const;
    // I at the file's own angles (degrees, any value; symmetry and ranges applied).
    double intensityAtAngles_cd(double vertical_deg, double horizontal_deg) const;
    double peakIntensity_cd() const { return peak_cd_; }
    // The luminaire's luminous flux int I dw over the sphere, lm.
    double totalFlux_lm() const { return flux_lm_; }
    const PhotometricWeb& web() const { return web_; }
    const Vec3& axis() const { return f_; }
    const Vec3& horizontalZero() const { return p_; }

  private:
    enum class Fold { None, Rotational, Quadrant, Bilateral0, Bilateral90, Periodic, Mirror };
    double verticalProfile(size_t h, double v_deg) const;  // cubic along one horizontal angle
    double integrate() const;

    PhotometricWeb web_;
    Vec3 f_, p_, q_;  // axis, horizontal zero, q = p x f (u = -q)
    Fold h_fold_ = Fold::None, v_fold_ = Fold::None;
    std::vector<double> slopes_;  // Steffen tangents, dI/dv per degree, same layout as candela_cd
    double peak_cd_ = 0, flux_lm_ = 0;
};

}  // namespace candela

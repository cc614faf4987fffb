// Linear RGB colour spaces defined by the CIE 1931 xy chromaticities of their three primaries and
// of their white point, and the matrices between their RGB and CIE XYZ.
//
// The RGB -> XYZ matrix follows SMPTE RP 177-1993 (also IEC 61966-2-1 Annex, ITU-R BT.2020):
//   P = [X_r X_g X_b; Y_r Y_g Y_b; Z_r Z_g Z_b] with (X, Y, Z)_k = (x_k / y_k, 1, (1 - x_k - y_k) /
//   y_k) W = XYZ of the white with Y = 1 S = P^-1 W, and rgb_to_xyz = P diag(S), so that RGB (1, 1,
//   1) maps to W exactly.
// Hence the middle row of rgb_to_xyz holds the luminance coefficients of the space, and XYZ here is
// relative with Y = 1 for the white (not 100). All values are dimensionless; RGB is scene-linear
// (no transfer function) and no chromatic adaptation is applied: each space keeps its own white.
//
// Primaries and whites (xy):
//   Rec.709 / sRGB linear  ITU-R BT.709-6, IEC 61966-2-1   R .640 .330 G .300 .600 B .150 .060, D65
//   Rec.2020               ITU-R BT.2020-2                 R .708 .292 G .170 .797 B .131 .046, D65
//   Display P3             SMPTE EG 432-1 (P3-D65)         R .680 .320 G .265 .690 B .150 .060, D65
//   ACES AP0 (2065-1)      SMPTE ST 2065-1                 R .7347 .2653 G 0 1 B .0001 -.0770, ACES
//   white ACES AP1 (ACEScg)      Academy S-2014-004              R .713 .293 G .165 .830 B .128
//   .044, ACES white
// D65 is xy (0.3127, 0.3290) as in BT.709; the ACES white is xy (0.32168, 0.33767) (~D60).
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "spectral/chromatic_adaptation.h"
#include "spectral/colorimetry.h"
#include "spectral/matrix3.h"

namespace candela {

struct RgbColorSpace {
    std::string name;
    Chromaticity red, green, blue, white;
    Mat3 rgb_to_xyz;  // linear RGB -> XYZ (white Y = 1)
    Mat3 xyz_to_rgb;  // its inverse

    Vec3d toXyz(const Vec3d& rgb) const { return rgb_to_xyz * rgb; }
    Vec3d fromXyz(const Vec3d& xyz) const { return xyz_to_rgb * xyz; }
    // XYZ scaled so the white has Y = 1 (as the matrices expect) -> linear RGB.
    Vec3d fromXyz(const XYZ& xyz) const { return xyz_to_rgb * Vec3d{{xyz.X, xyz.Y, xyz.Z}}; }
};

// SMPTE RP 177 normalised primary matrix. Throws InputError when a chromaticity has y <= 0 where
// it is needed (the white), when the primaries are collinear (no matrix exists), or when the
// white lies outside their triangle (no positive mix of them makes it).
Mat3 rgbToXyzMatrix(const Chromaticity& red, const Chromaticity& green, const Chromaticity& blue,
                    const Chromaticity& white);

// A space from its chromaticities, with both matrices filled in.
RgbColorSpace makeRgbColorSpace(std::string name, const Chromaticity& red,
                                const Chromaticity& green, const Chromaticity& blue,
                                const Chromaticity& white);

// Linear RGB of `from` -> linear RGB of `to`, seen as the same colour by an observer adapted to
// each space's white:  to.xyz_to_rgb * A * from.rgb_to_xyz, with A the chromatic adaptation of
// from's white to to's white (chromatic_adaptation.h; Bradford by default, as OCIO's ACES configs
// and ICC profiles adapt), the identity when the two whites have the same xy. from's RGB
// (1, 1, 1) maps to to's (1, 1, 1) (to rounding).
Mat3 rgbConversionMatrix(const RgbColorSpace& from, const RgbColorSpace& to,
                         CatMethod method = CatMethod::Bradford);

// The white points used above.
inline constexpr Chromaticity kWhiteD65{0.3127, 0.3290};
inline constexpr Chromaticity kWhiteAces{0.32168, 0.33767};

const RgbColorSpace& rec709();  // also linear sRGB; the scene file's {"rgb": [...]} space
const RgbColorSpace& rec2020();
const RgbColorSpace& displayP3();
const RgbColorSpace& acesAp0();  // ACES2065-1
const RgbColorSpace& acesAp1();  // ACEScg

// By name, case-sensitive: "rec709" (alias "srgb-linear"), "rec2020", "display-p3", "aces2065-1"
// (alias "ap0"), "acescg" (alias "ap1"). InputError naming the text and the known names otherwise.
const RgbColorSpace& rgbColorSpace(std::string_view name);
const std::vector<std::string>& rgbColorSpaceNames();

}  // namespace candela

// Candela's own definitions of the colour encodings `candela pipeline-check` decodes: how the
// three numbers a colour space or display holds map to CIE 1931 XYZ. Each is primaries + white
// (rgb_colorspace.h) + a transfer function, or CIE XYZ itself:
//
//   lin_rec709     Rec.709 primaries, D65, linear            ITU-R BT.709-6
//   srgb           Rec.709 primaries, D65, sRGB curve         IEC 61966-2-1:1999
//   rec1886        Rec.709 primaries, D65, gamma 2.4          ITU-R BT.1886 (black 0, white 1)
//   lin_rec2020    Rec.2020 primaries, D65, linear            ITU-R BT.2020-2
//   lin_p3d65      P3 primaries, D65, linear                  SMPTE EG 432-1
//   display_p3     P3 primaries, D65, sRGB curve              Apple Display P3 (EG 432-1 + sRGB)
//   acescg         AP1 primaries, ACES white, linear          Academy S-2014-004
//   aces2065_1     AP0 primaries, ACES white, linear          SMPTE ST 2065-1
//   cie_xyz_d65    CIE XYZ as is, D65 white                   CIE 15:2004
//
// sRGB curve (IEC 61966-2-1 section 5.2): linear = V / 12.92 for V <= 0.04045, else
// ((V + 0.055) / 1.055)^2.4; below 0 the linear segment continues (as OCIO's
// ExponentWithLinearTransform does). XYZ here is relative (white Y = 1) and always in Candela's
// frame, the D65 white of SPEC.md section 1: a space with another white (the ACES white, xy
// 0.32168, 0.33767) is adapted to D65 with Bradford (chromatic_adaptation.h), the convention by
// which Candela enters OCIO configs (picture_io/ocio_config.h).
//
// A "bounded" encoding holds code values in [0, 1]: a display, or a file with a transfer function
// (an 8-bit texture). Scene-linear encodings are unbounded floats.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "spectral/colorimetry.h"
#include "spectral/rgb_colorspace.h"

namespace candela {

enum class TransferFunction { Linear, Srgb, Gamma24 };

// Code value -> linear and back, per channel (dimensionless).
double transferToLinear(TransferFunction tf, double code);
double transferFromLinear(TransferFunction tf, double linear);

struct ColorEncoding {
    std::string name;                          // Candela's name, e.g. "srgb"
    std::string definition;                    // one line: primaries, white, curve, standard
    const RgbColorSpace* primaries = nullptr;  // nullptr: the values are CIE XYZ (D65) themselves
    TransferFunction transfer = TransferFunction::Linear;
    bool bounded = false;
    std::vector<std::string> known_as;  // names configs use for it (matched loosely, see below)

    // Linear RGB (before the transfer function) of XYZ in Candela's D65 frame.
    Vec3d linearFromXyz(const XYZ& xyz_d65) const;
    // Code values -> XYZ in Candela's D65 frame.
    XYZ toXyz(const Vec3d& code) const;
    // XYZ (D65 frame) -> code values (not clipped).
    Vec3d fromXyz(const XYZ& xyz_d65) const;
};

const std::vector<ColorEncoding>& colorEncodings();

// The encoding a colour space or display name stands for, or nullptr. Names match when they are
// equal ignoring case and every character that is not a letter or digit ("Linear Rec.709 (sRGB)"
// = "linear rec709 srgb"), against Candela's names and each encoding's known_as list.
const ColorEncoding* findColorEncoding(std::string_view name);

}  // namespace candela

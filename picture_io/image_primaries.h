// The RGB primaries and white an image file declares (the `chromaticities` attribute OpenImageIO
// reports: OpenEXR's standard header attribute, CIE 1931 xy of red, green, blue and white, 8
// numbers; e.g. an ACEScg or ACES2065-1 map, a BT.2020 texture) and the matrix that takes the
// file's linear RGB to Candela's linear Rec.709 (D65), the space light and reflectance are
// uplifted from:
//     rgb_709 = M rgb_file,  M = XYZ->Rec.709 * Bradford(file white -> D65) * RGB_file->XYZ
// with RGB_file->XYZ the SMPTE RP 177 normalised primary matrix of the file's chromaticities
// (spectral/rgb_colorspace.h rgbToXyzMatrix, rgbConversionMatrix). Dimensionless; scene-linear
// values (after any transfer function is undone).
//
// A file without the attribute, or whose 8 numbers are Rec.709's and D65's to within 1e-4 in x
// and y, is Rec.709 as stored: no matrix, the pixels exactly as Candela read them before it
// looked at the attribute.
#pragma once

#include <array>
#include <optional>
#include <string>

#include "picture_io/image_file.h"
#include "spectral/rgb_colorspace.h"

namespace candela {

struct ImagePrimaries {
    RgbColorSpace space;  // the file's primaries and white
    Mat3 to_rec709;       // M above

    // "primaries R (0.713, 0.293) G (0.165, 0.83) B (0.128, 0.044), white (0.32168, 0.33767)"
    std::string description() const;
};

// Within this distance in x and y of every Rec.709 / D65 number a file counts as Rec.709.
inline constexpr double kRec709ChromaticityTolerance = 1e-4;

// Whether red, green, blue and white x, y (in that order) are Rec.709's and D65's to within
// kRec709ChromaticityTolerance: the one test of "Rec.709 as stored" for every reader.
bool isRec709Chromaticities(const std::array<double, 8>& xy);

// nullopt when `file` is Rec.709 as stored (above). InputError "<path>: the \"chromaticities\"
// attribute ..." when the attribute is not 8 finite numbers, the white has y <= 0, the primaries
// are collinear, or the white lies outside the primaries' triangle (no RGB space has it).
std::optional<ImagePrimaries> imagePrimaries(const ImageFile& file, const std::string& path);

}  // namespace candela

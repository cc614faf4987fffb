// Reading pictures and textures in any format OpenImageIO reads (PNG, JPEG, TIFF, OpenEXR, HDR,
// TGA, ...): the first subimage's full-resolution level as float RGBA with the file's metadata.
//
// Values are as stored, not linearised: an 8-bit code c reads as c / 255 in the file's own
// encoding (color_space says which, e.g. "sRGB"), a 16-bit one as c / 65535, an OpenEXR half or
// float as its value. Channels: R, G, B and A by name where the file names them; a single
// channel (Y or unnamed), with or without alpha, is grey; a missing alpha reads as 1, and colour
// beside an alpha is as stored (PNG's unassociated alpha is not premultiplied).
// Spectral OpenEXR files are picture_io/spectral_exr.h's; here they are an error (no R, G, B).
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

namespace candela {

struct ImageFile {
    int width = 0, height = 0;
    std::vector<float> rgba;  // width * height * 4, rows from the top
    std::string format;       // OIIO's name: "png", "openexr", "jpeg", ...
    std::string sample_type;  // as stored: "uint8", "uint16", "half", ...
    // OIIO's "oiio:ColorSpace": "sRGB", "Linear", "GammaCorrected2.2", ... OIIO assumes "sRGB"
    // for an 8-bit PNG without a colour chunk, so "sRGB" does not prove the file is tagged.
    std::string color_space;
    std::vector<std::string> channel_names;         // as in the file
    std::map<std::string, std::string> attributes;  // every metadata item, as text
    // The "chromaticities" attribute's numbers as stored (OpenEXR's: red, green, blue and white
    // CIE 1931 x, y, 8 floats), nullopt when the file has none; empty when it is not numbers.
    // Not checked here: picture_io/image_primaries.h reads it for light and reflectance.
    std::optional<std::vector<double>> chromaticities;

    const float* at(int x, int y) const {
        return &rgba[(static_cast<std::size_t>(y) * width + x) * 4];
    }
};

// InputError naming `path` when the file is missing, not an image OIIO can read, or has no
// channels this reader can map to RGBA.
ImageFile readImageFile(const std::string& path);
// The same from an encoded file held in memory (a texture embedded in a .glb); `name` ends in
// the format's extension (".png", ".jpg") so OIIO picks the reader, and names it in errors.
ImageFile readImageMemory(const std::string& name, const std::vector<unsigned char>& bytes);

}  // namespace candela

// Image textures for reflectances (SPEC.md section 3): `{"texture": "file.png", "encoding":
// "sRGB" | "linear"}`, any format OpenImageIO reads (PNG, JPEG, EXR, HDR, TIFF, ...), read
// through picture_io/image_file.h (the one OIIO reader), so materials never see OIIO.
//
// Each texel's RGB (sRGB-decoded or as stored, Rec.709 primaries, times an optional RGB factor
// such as glTF's baseColorFactor or MTL's Kd) becomes the smooth reflectance spectrum `{"rgb"}`
// gives (spectral/rgb_to_spectrum.h, the Jakob-Hanika sigmoid), fitted once per distinct colour
// at load time and stored as three coefficients per texel. A lookup filters the *spectra*
// bilinearly: the reflectance at lambda is the bilinear mix of the four nearest texels'
// sigmoids at lambda, which is the exact area average of reflectance the filter weights say
// (filtering RGB first and uplifting the mix would not be: the uplift is not linear).
// OpenImageIO's TextureSystem is not used for the lookups for that reason (it filters RGB).
//
// Coordinates: (u, v) with v upward, (0, 0) the image's lower-left corner, texel centres at
// ((i + 1/2) / width, 1 - (j + 1/2) / height) for column i, row j from the top; outside [0, 1]
// the image repeats (the OBJ and glTF default). No MIP map: lookups read the finest level only.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "materials/spectrum_texture.h"

namespace candela {

// Auto (for textures named by mesh files): sRGB for integer images, linear for float ones.
enum class TextureEncoding { Srgb, Linear, Auto };

// A texture already loaded with the same file (unchanged on disk), encoding and factor, and still
// alive, is shared rather than read again.
// InputError "<path>: ..." if the file cannot be read, or if a texel's linear RGB (after the
// factor) lies outside [0, 1] (a reflectance is never clamped).
SpectrumTextureRef loadImageTexture(const std::string& path, TextureEncoding encoding,
                                    const std::array<double, 3>& rgb_factor = {1, 1, 1});

// The same from an encoded image in memory (a texture embedded in a .glb); `name` ends in the
// format's extension.
SpectrumTextureRef loadImageTexture(const std::string& name,
                                    const std::vector<unsigned char>& bytes,
                                    TextureEncoding encoding,
                                    const std::array<double, 3>& rgb_factor = {1, 1, 1});

// Load-time statistics of the last texture loaded on this thread (for bench/ and tests).
struct ImageTextureStats {
    int width = 0, height = 0;
    size_t distinct_colours = 0;  // sigmoid fits made
};
ImageTextureStats lastImageTextureStats();

}  // namespace candela

// Image textures for reflectances (SPEC.md section 3): `{"texture": "file.png", "encoding":
// "sRGB" | "linear", "filter": "trilinear" | "bilinear"}`, any format OpenImageIO reads (PNG,
// JPEG, EXR, HDR, TIFF, ...), read through picture_io/image_file.h (the one OIIO reader), so
// materials never see OIIO.
//
// Each texel's RGB (sRGB-decoded or as stored, Rec.709 primaries -- or converted to Rec.709 when
// the file's `chromaticities` attribute declares others, picture_io/image_primaries.h -- times an
// optional RGB factor such as glTF's baseColorFactor or MTL's Kd) becomes the smooth reflectance
// spectrum `{"rgb"}` gives (spectral/rgb_to_spectrum.h, the Jakob-Hanika sigmoid), fitted once per
// distinct colour at load time (~2 us a fit, spread over the cores) and stored as three
// coefficients per texel.
//
// MIP map: the linear RGB image (after decoding and the factor) is box-filtered into a pyramid
// by picture_io/image_pyramid.h: level k + 1 is half of level k in each dimension (rounded
// down), each texel the area mean of what it covers below (the 2 x 2 texels below it where a
// side halves exactly), down to 1 x 1.
// Every level's texels are uplifted like level 0's (one fit per distinct colour over all levels:
// at most 4/3 of level 0's texels). A level's spectrum is therefore the uplift of the mean RGB,
// which has exactly the mean's colour under D65 but is not the mean of the level-0 spectra (the
// uplift is not linear); for greys the two are the same flat spectrum.
//
// Lookups (ShadingPoint::uv_width, the footprint's width in (u, v) units from the ray cone):
//   - "trilinear" (the default): level lambda = log2(uv_width * max(width, height)), i.e. log2 of
//     the texels the footprint spans (the ray-cone level of Akenine-Moller et al. 2019, Ray
//     Tracing Gems ch. 20), clamped to [0, levels - 1]; the reflectance is the blend
//     f = lambda - floor(lambda) of the bilinear lookups in levels floor(lambda) and
//     floor(lambda) + 1 (Williams 1983, "Pyramidal Parametrics"; pbrt-v4's MIPMap::Filter
//     "trilinear"). uv_width = 0 (sensors, a point) reads level 0 bilinearly.
//   - "bilinear": level 0 only, whatever the footprint (no MIP map is built): what Candela did
//     before MIP maps, for comparisons.
// Within a level the *spectra* are filtered: the reflectance at lambda is the weighted mix of
// the texels' sigmoids at lambda, the exact area average the weights say (filtering RGB first
// and uplifting the mix would not be). OpenImageIO's TextureSystem is not used for the lookups
// for that reason (it filters RGB).
//
// Coordinates: (u, v) with v upward, (0, 0) the image's lower-left corner, texel centres at
// ((i + 1/2) / w_k, 1 - (j + 1/2) / h_k) for column i, row j from the top of a w_k x h_k level;
// outside [0, 1] the image repeats (the OBJ and glTF default).
#pragma once

#include <array>
#include <string>
#include <vector>

#include "materials/spectrum_texture.h"

namespace candela {

// Auto (for textures named by mesh files): sRGB for integer images, linear for float ones.
enum class TextureEncoding { Srgb, Linear, Auto };
enum class TextureFilter { Trilinear, Bilinear };

// A texture already loaded with the same file (unchanged on disk), encoding, factor and filter,
// and still alive, is shared rather than read again.
// InputError "<path>: ..." if the file cannot be read, its chromaticities are malformed, or a
// texel's linear Rec.709 RGB (after any conversion and the factor) lies outside [0, 1] (a
// reflectance is never clamped; the message says when the texel came from the file's primaries).
SpectrumTextureRef loadImageTexture(const std::string& path, TextureEncoding encoding,
                                    const std::array<double, 3>& rgb_factor = {1, 1, 1},
                                    TextureFilter filter = TextureFilter::Trilinear);

// The same from an encoded image in memory (a texture embedded in a .glb); `name` ends in the
// format's extension.
SpectrumTextureRef loadImageTexture(const std::string& name,
                                    const std::vector<unsigned char>& bytes,
                                    TextureEncoding encoding,
                                    const std::array<double, 3>& rgb_factor = {1, 1, 1},
                                    TextureFilter filter = TextureFilter::Trilinear);

// Load-time statistics of the last texture loaded on this thread (for bench/ and tests).
struct ImageTextureStats {
    int width = 0, height = 0;    // level 0
    int levels = 0;               // MIP levels, 1 with the bilinear filter
    size_t texels = 0;            // over all levels
    size_t distinct_colours = 0;  // sigmoid fits made, over all levels
};
ImageTextureStats lastImageTextureStats();

}  // namespace candela

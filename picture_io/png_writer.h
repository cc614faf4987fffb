// 8-bit RGB PNG output through libpng (ISO/IEC 15948). Values are
// written as they are: the caller has already encoded them for the display (OCIO). Pictures for
// an sRGB display are tagged so: the PNG sRGB chunk (rendering intent 3, absolute colorimetric)
// with the gAMA (1/2.2) and cHRM (Rec. 709 primaries, D65) chunks the PNG specification
// recommends beside it for decoders that ignore sRGB. Written atomically (atomic_file.h): to a temporary in the target's folder,
// then renamed.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace candela {

struct Rgb8Image {
    int width = 0, height = 0;
    std::vector<std::uint8_t> rgb;  // width * height * 3, rows from the top
};

// srgb_chunk: tag the picture as sRGB-encoded (see above); false writes no colour-space tag.
// IoError on failure, naming `path`; nothing is left at `path` then.
void writePng(const std::string& path, const Rgb8Image& image, bool srgb_chunk = true);

// Quantises display-encoded floats in [0, 1] (clamped) to 8 bits, round to nearest.
std::uint8_t quantise8(float v);

}  // namespace candela

#include "picture_io/png_writer.h"

#include <OpenImageIO/imageio.h>

#include <cmath>

#include "picture_io/atomic_file.h"
#include "spectral/error.h"

namespace candela {

std::uint8_t quantise8(float v) {
    if (!(v > 0.0f)) return 0;  // also NaN
    if (v >= 1.0f) return 255;
    return static_cast<std::uint8_t>(std::lround(v * 255.0f));
}

void writePng(const std::string& path, const Rgb8Image& image, bool srgb_chunk) {
    if (image.width <= 0 || image.height <= 0 ||
        image.rgb.size() != static_cast<std::size_t>(image.width) * image.height * 3)
        throw IoError(path + ": PNG image has inconsistent dimensions");
    OIIO::ImageSpec spec(image.width, image.height, 3, OIIO::TypeDesc::UINT8);
    if (srgb_chunk) spec.attribute("oiio:ColorSpace", "sRGB");

    AtomicFile out(path);
    // The writer by format name: the temporary's name ends in ".tmp", not ".png".
    const auto png = OIIO::ImageOutput::create("png");
    if (!png) throw IoError(path + ": OpenImageIO has no PNG writer: " + OIIO::geterror());
    if (!png->open(out.tempPath().string(), spec))
        throw IoError(path + ": cannot write PNG file: " + png->geterror());
    const bool written = png->write_image(OIIO::TypeDesc::UINT8, image.rgb.data());
    if (!png->close() || !written)
        throw IoError(path + ": cannot write PNG file: " + png->geterror());
    out.commit();
}

}  // namespace candela

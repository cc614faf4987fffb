#include "picture_io/image_pyramid.h"

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>

#include <algorithm>
#include <string>

#include "spectral/error.h"

namespace candela {

std::vector<RgbLevel> buildBoxPyramid(RgbLevel finest) {
    std::vector<RgbLevel> levels;
    levels.push_back(std::move(finest));
    while (levels.back().width > 1 || levels.back().height > 1) {
        const RgbLevel& below = levels.back();
        const OIIO::ImageSpec from(below.width, below.height, 3, OIIO::TypeDesc::FLOAT);
        // Wraps the level's own buffer (no copy); resize only reads it.
        const OIIO::ImageBuf src(from, const_cast<float*>(below.rgb.data()));
        RgbLevel above;
        above.width = std::max(1, below.width / 2);
        above.height = std::max(1, below.height / 2);
        // A box one destination texel wide (resize measures filter widths in destination texels).
        const OIIO::ImageBuf dst = OIIO::ImageBufAlgo::resize(
            src, "box", 1.0f, OIIO::ROI(0, above.width, 0, above.height, 0, 1, 0, 3));
        if (dst.has_error())
            throw IoError("MIP level " + std::to_string(levels.size()) + ": " + dst.geterror());
        above.rgb.resize(static_cast<size_t>(above.width) * above.height * 3);
        if (!dst.get_pixels(OIIO::ROI(0, above.width, 0, above.height, 0, 1, 0, 3),
                            OIIO::TypeDesc::FLOAT, above.rgb.data()))
            throw IoError("MIP level " + std::to_string(levels.size()) + ": " + dst.geterror());
        levels.push_back(std::move(above));
    }
    return levels;
}

}  // namespace candela

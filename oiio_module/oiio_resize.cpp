// The module's MIP step (picture_io/image_pyramid.h says what it builds).
#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>

#include <algorithm>

#include "oiio_module/oiio_entries.h"

namespace candela {

std::string oiioBoxHalve(const RgbLevel& below, RgbLevel* above) {
    const OIIO::ImageSpec from(below.width, below.height, 3, OIIO::TypeDesc::FLOAT);
    // Wraps the level's own buffer (no copy); resize only reads it.
    const OIIO::ImageBuf src(from, const_cast<float*>(below.rgb.data()));
    above->width = std::max(1, below.width / 2);
    above->height = std::max(1, below.height / 2);
    const OIIO::ROI roi(0, above->width, 0, above->height, 0, 1, 0, 3);
    // A box one destination texel wide (resize measures filter widths in destination texels).
    const OIIO::ImageBuf dst = OIIO::ImageBufAlgo::resize(src, "box", 1.0f, roi);
    if (dst.has_error()) return dst.geterror();
    above->rgb.resize(static_cast<size_t>(above->width) * above->height * 3);
    if (!dst.get_pixels(roi, OIIO::TypeDesc::FLOAT, above->rgb.data())) return dst.geterror();
    return "";
}

}  // namespace candela

// MIP pyramids of linear RGB images for texture filtering (scene_io/image_texture.h), built with
// OpenImageIO's ImageBufAlgo::resize (called only from oiio_module/oiio_resize.cpp): level k + 1
// is level k halved in each dimension (rounded down, at least 1 texel) with a box filter one
// level-(k + 1) texel wide, so where a dimension halves exactly each texel is the plain mean of
// the 2 x 2 (or 2 x 1) texels below it; an odd dimension spreads the box over its neighbours by OIIO's filter weights.
// The last level is 1 x 1. Filtering is in whatever space the values are in: callers pass linear
// RGB (averaging sRGB codes would darken every edge).
#pragma once

#include <vector>

namespace candela {

struct RgbLevel {
    int width = 0, height = 0;
    std::vector<float> rgb;  // width * height * 3, rows from the top
};

// Levels 0 (the input, moved in) to the 1 x 1 level: floor(log2(max(width, height))) + 1 levels.
// IoError if OIIO fails.
std::vector<RgbLevel> buildBoxPyramid(RgbLevel finest);

}  // namespace candela

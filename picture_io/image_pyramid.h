// MIP pyramids of linear RGB images for texture filtering (scene_io/image_texture.h): level
// k + 1 is level k halved in each dimension (rounded down, at least 1 texel), each of its texels
// the area-weighted mean of the part of level k it covers. Where a dimension halves exactly that
// is the plain mean of the 2 x 2 (or 2 x 1) texels below; where it is odd (5 -> 2), each texel
// covers 2.5 texels below, the middle one counted half in each. So every level keeps the mean
// of level 0 (the 1 x 1 level is its exact mean): OpenImageIO's resize with a box filter
// weighted whole texels by where their centres fell, and the 1 x 1 level of a 5 x 3 texture was
// 11% off its mean. Filtering is in whatever space the values are in: callers pass linear RGB
// (averaging sRGB codes would darken every edge).
#pragma once

#include <vector>

namespace candela {

struct RgbLevel {
    int width = 0, height = 0;
    std::vector<float> rgb;  // width * height * 3, rows from the top
};

// Levels 0 (the input, moved in) to the 1 x 1 level: floor(log2(max(width, height))) + 1 levels.
std::vector<RgbLevel> buildBoxPyramid(RgbLevel finest);
// One step: `below` halved as above.
RgbLevel halveByArea(const RgbLevel& below);

}  // namespace candela

// Published primaries and whites as OpenEXR's chromaticities attribute orders them (red x, y,
// green x, y, blue x, y, white x, y), for the tests of images tagged with them:
//   AP1 (ACEScg) and AP0 (ACES2065-1): Academy S-2014-004 and SMPTE ST 2065-1, white the ACES
//   white (0.32168, 0.33767); BT.2020: ITU-R BT.2020; Rec.709: ITU-R BT.709, white D65
//   (0.3127, 0.3290).
#pragma once

#include <vector>

namespace candela::test {

inline const std::vector<float> kAp1 = {0.713f, 0.293f, 0.165f,   0.830f,
                                        0.128f, 0.044f, 0.32168f, 0.33767f};
inline const std::vector<float> kAp0 = {0.7347f, 0.2653f,  0.0f,     1.0f,
                                        0.0001f, -0.0770f, 0.32168f, 0.33767f};
inline const std::vector<float> kBt2020 = {0.708f, 0.292f, 0.170f,  0.797f,
                                           0.131f, 0.046f, 0.3127f, 0.3290f};
inline const std::vector<float> kRec709 = {0.64f, 0.33f, 0.30f,   0.60f,
                                           0.15f, 0.06f, 0.3127f, 0.3290f};

}  // namespace candela::test

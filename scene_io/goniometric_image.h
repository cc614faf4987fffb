// Goniometric light images (SPEC.md section 3, `"distribution": {"goniometric": "file.exr"}`;
// pbrt-v4's LightSource "goniometric"): any image OpenImageIO reads, through
// picture_io/image_file.h, turned into the relative intensity grid of
// transport/image_intensity_distribution.h.
//
// Channels as pbrt-v4's GoniometricLight::Create combines them: a single channel (Y or unnamed)
// is the intensity; R, G, B are averaged, (R + G + B) / 3 (pbrt's ImageChannelValues::Average);
// alpha is ignored. Encoding: Srgb decodes each channel with the sRGB curve first, Linear takes
// the values as stored, Auto (pbrt-v4's Image::Read) is sRGB for integer files (PNG, JPEG, 8 and
// 16 bit) and linear for half and float ones (EXR, HDR, float TIFF).
// Rows are read from the top of the file (row 0 = v near 0).
#pragma once

#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "scene_io/scene_context.h"
#include "transport/image_intensity_distribution.h"

namespace candela {

enum class IntensityImageEncoding { Srgb, Linear, Auto };

// InputError "<path>: ..." when the file cannot be read or a pixel is negative or not finite
// (checked here as well as by the distribution, so the message can name the file).
IntensityGrid readIntensityImage(const std::string& path, IntensityImageEncoding encoding);

// The scene file's `"distribution": {"goniometric": "file", "mapping": "equal_area" | "latlong",
// "interpolation": "bilinear" | "nearest", "encoding": "sRGB" | "linear", "x_axis": [..],
// "y_axis": [..]}` object at `at` (keys other than goniometric optional; defaults equal_area,
// bilinear, by file type). The grid's frame: Z = `axis` (the light's photometric zero: the
// equal-area image's centre, the latlong image's top row); X = `x_axis`, or else world x made
// perpendicular to Z (world z when Z is within 1e-6 of x, as for IES files); Y = `y_axis`, or
// else Z x X (right-handed; giving y_axis = -(Z x X) mirrors the image, as pbrt-v4's y/z swap
// does). x_axis and y_axis must be perpendicular to Z and to each other. Errors name the key.
std::unique_ptr<ImageIntensityDistribution> goniometricDistribution(const SceneContext& ctx,
                                                                    const nlohmann::json& d,
                                                                    const JsonLoc& at,
                                                                    const Vec3& axis);

}  // namespace candela

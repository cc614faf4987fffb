// The scene file's image environment light (SPEC.md section 3, README "Environment maps"):
//   {"type": "environment", "file": "sky.exr", "mapping": "latlong" | "equal_area",
//    "up": [0, 1, 0], "rotate_deg": 0,            (or "matrix": [[...], [...], [...]])
//    "radiance": {"value": v, "unit": "cd/m2" | "W/m2/sr" | "W/m2/sr/nm"}
//    | "illuminance": {"value": v, "unit": "lx" | "W/m2"}}
// - file: any image OpenImageIO reads (OpenEXR, Radiance HDR, TIFF, PNG, ...), R, G, B as linear
//   Rec.709; 8- and 16-bit files are decoded from their sRGB curve. A file whose `chromaticities`
//   attribute declares other primaries or white (an ACEScg or ACES2065-1 OpenEXR) is converted
//   to linear Rec.709 first (picture_io/image_primaries.h: Bradford to D65). Alpha is ignored.
// - mapping: "latlong" (default; equirectangular, any size) or "equal_area" (pbrt-v4's square).
// - up, rotate_deg: the map's pole and its turn about it (transport/environment_light.h says
//   which pixel looks where); "matrix" instead: world = matrix x map-frame direction, rows as
//   written, a rotation (optionally mirrored, uniformly scaled) -- the form pbrt-v4's light
//   transform takes.
// - radiance: what a pixel of rgb (1, 1, 1) reads (its spectrum is D65's shape); illuminance:
//   the illuminance the map's upper hemisphere (about up) gives a plane facing up, as pbrt-v4's
//   infinite light `illuminance` means. Exactly one of the two.
// - clamp_negative (default false): negative pixel values (after any conversion to Rec.709, so
//   also colours outside Rec.709's gamut) read as 0 instead of being an error, as pbrt-v4 clamps
//   them (the pbrt importer sets it); NaN and infinity are always errors.
// Errors (InputError with file, key and line): unreadable image, a malformed `chromaticities`
// attribute, a non-square equal_area image, negative or non-finite pixels, a bad amount, a black
// upper hemisphere under `illuminance`.
#pragma once

#include <memory>
#include <nlohmann/json.hpp>

#include "scene_io/scene_context.h"
#include "transport/environment_light.h"

namespace candela {

std::unique_ptr<EnvironmentLight> parseEnvironmentLight(const SceneContext& ctx,
                                                        const nlohmann::json& v, const JsonLoc& at,
                                                        double min_nm, double max_nm);

// The image as the light reads it: R, G, B of readImageFile (picture_io/image_file.h), 8/16-bit
// files decoded from sRGB, converted to linear Rec.709 when the file's chromaticities say other
// primaries or white (not clamped: values may be negative). `converted_from`, if given, is set to
// the file's primaries (ImagePrimaries::description) when it was converted, else cleared.
// InputError naming the file when it cannot be read or its chromaticities are malformed.
EnvironmentImage readEnvironmentImage(const std::string& path,
                                      std::string* converted_from = nullptr);

}  // namespace candela

#include "scene_io/goniometric_image.h"

#include <cmath>
#include <sstream>

#include "picture_io/image_file.h"
#include "spectral/color_encoding.h"
#include "spectral/error.h"

namespace candela {

IntensityGrid readIntensityImage(const std::string& path, IntensityImageEncoding encoding) {
    const ImageFile image = readImageFile(path);
    if (image.width <= 0 || image.height <= 0) throw InputError(path + ": image has no pixels");
    if (encoding == IntensityImageEncoding::Auto)
        encoding = image.sample_type == "half" || image.sample_type == "float" ||
                           image.sample_type == "double"
                       ? IntensityImageEncoding::Linear
                       : IntensityImageEncoding::Srgb;
    IntensityGrid grid{image.width, image.height, {}};
    grid.values.resize(static_cast<size_t>(image.width) * image.height);
    for (int y = 0; y < image.height; ++y)
        for (int x = 0; x < image.width; ++x) {
            const float* px = image.at(x, y);
            double sum = 0;
            for (int c = 0; c < 3; ++c) {
                const double code = px[c];
                if (!(std::isfinite(code) && code >= 0)) {
                    std::ostringstream s;
                    s << path << ": pixel (" << x << ", " << y << ") from the top left has "
                      << "RGB"[c] << " = " << code
                      << "; a goniometric image holds relative intensities, finite and >= 0";
                    throw InputError(s.str());
                }
                sum += encoding == IntensityImageEncoding::Srgb
                           ? transferToLinear(TransferFunction::Srgb, code)
                           : code;
            }
            grid.values[static_cast<size_t>(y) * image.width + x] = sum / 3.0;  // pbrt's Average
        }
    return grid;
}

std::unique_ptr<ImageIntensityDistribution> goniometricDistribution(const SceneContext& ctx,
                                                                    const nlohmann::json& d,
                                                                    const JsonLoc& at,
                                                                    const Vec3& axis) {
    ctx.checkKeys(d, at,
                  {"goniometric", "mapping", "interpolation", "encoding", "x_axis", "y_axis"});
    auto choice = [&](const char* key, std::initializer_list<const char*> names,
                      int fallback) -> int {
        const nlohmann::json* v = ctx.find(d, key);
        if (!v) return fallback;
        const std::string s = ctx.string(*v, at.key(key));
        int i = 0;
        std::string list;
        for (const char* n : names) {
            if (s == n) return i;
            list += std::string(list.empty() ? "" : ", ") + n;
            ++i;
        }
        ctx.fail(at.key(key), "unknown value \"" + s + "\" (known: " + list + ")");
    };
    const SphereMapping mapping = choice("mapping", {"equal_area", "latlong"}, 0) == 0
                                      ? SphereMapping::EqualArea
                                      : SphereMapping::LatLong;
    const PixelInterpolation interpolation =
        choice("interpolation", {"bilinear", "nearest"}, 0) == 0 ? PixelInterpolation::Bilinear
                                                                 : PixelInterpolation::Nearest;
    const int enc = choice("encoding", {"sRGB", "linear"}, 2);
    const IntensityImageEncoding encoding = enc == 0   ? IntensityImageEncoding::Srgb
                                            : enc == 1 ? IntensityImageEncoding::Linear
                                                       : IntensityImageEncoding::Auto;
    // The frame.
    const Vec3 z = normalize(axis);
    auto perpendicular = [&](const char* key, const Vec3& v, const Vec3& to, const char* what) {
        if (std::abs(dot(v, to)) > 1e-6)
            ctx.fail(at.key(key), std::string("must be perpendicular to ") + what);
    };
    GridFrame frame;
    frame.z = z;
    if (ctx.find(d, "x_axis")) {
        frame.x = ctx.direction(d["x_axis"], at.key("x_axis"));
        perpendicular("x_axis", frame.x, z, "the light's axis");
    } else {
        Vec3 ref(1, 0, 0);  // world x made perpendicular to the axis (world z if parallel)
        if (std::abs(dot(ref, z)) > 1 - 1e-6) ref = Vec3(0, 0, 1);
        frame.x = normalize(ref - z * dot(ref, z));
    }
    if (ctx.find(d, "y_axis")) {
        frame.y = ctx.direction(d["y_axis"], at.key("y_axis"));
        perpendicular("y_axis", frame.y, z, "the light's axis");
        perpendicular("y_axis", frame.y, frame.x, "x_axis (or its default)");
    } else {
        frame.y = cross(z, frame.x);  // right-handed
    }

    const JsonLoc file_at = at.key("goniometric");
    const std::string path = ctx.filePath(ctx.require(d, at, "goniometric"), file_at);
    try {
        return std::make_unique<ImageIntensityDistribution>(readIntensityImage(path, encoding),
                                                            mapping, interpolation, frame);
    } catch (const InputError& e) {
        const std::string m = e.what();
        // The reader's messages start with the path; the distribution's do not.
        ctx.fail(file_at, m.rfind(path, 0) == 0 ? m : path + ": " + m);
    }
}

}  // namespace candela

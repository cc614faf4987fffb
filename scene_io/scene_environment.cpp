#include "scene_io/scene_environment.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "picture_io/image_file.h"
#include "picture_io/image_primaries.h"
#include "scene_io/scene_spectra.h"
#include "spectral/amount.h"
#include "spectral/color_encoding.h"
#include "spectral/error.h"
#include "spectral/named_spectra.h"

namespace candela {

using nlohmann::json;

EnvironmentImage readEnvironmentImage(const std::string& path, std::string* converted_from) {
    ImageFile file = readImageFile(path);
    const std::optional<ImagePrimaries> primaries = imagePrimaries(file, path);
    if (converted_from) *converted_from = primaries ? primaries->description() : "";
    const bool encoded = file.sample_type == "uint8" || file.sample_type == "uint16";
    EnvironmentImage im;
    im.width = file.width, im.height = file.height;
    im.rgb.resize(static_cast<size_t>(file.width) * file.height * 3);
    const size_t n = static_cast<size_t>(file.width) * file.height;
    for (size_t p = 0; p < n; ++p) {
        Vec3d rgb;
        for (int c = 0; c < 3; ++c) {
            const float v = file.rgba[p * 4 + c];
            rgb[c] = encoded ? transferToLinear(TransferFunction::Srgb, v) : v;
        }
        // The file's linear RGB -> linear Rec.709 (image_primaries.h); negative results are left
        // for the loader's clamp_negative rule.
        if (primaries) rgb = primaries->to_rec709 * rgb;
        for (int c = 0; c < 3; ++c) im.rgb[p * 3 + c] = static_cast<float>(rgb[c]);
    }
    return im;
}

namespace {

// The frame from "matrix": rows as written, world = M m; its columns are the map's axes.
EnvironmentFrame frameFromMatrix(const SceneContext& ctx, const json& v, const JsonLoc& at) {
    if (!v.is_array() || v.size() != 3) ctx.fail(at, "expected 3 rows of 3 numbers");
    double m[3][3];
    for (int r = 0; r < 3; ++r) {
        const Vec3 row = ctx.vec3(v[r], at.index(r));
        m[r][0] = row.x, m[r][1] = row.y, m[r][2] = row.z;
    }
    const Vec3 c[3] = {
        {m[0][0], m[1][0], m[2][0]}, {m[0][1], m[1][1], m[2][1]}, {m[0][2], m[1][2], m[2][2]}};
    const double det = dot(c[0], cross(c[1], c[2]));
    const double s2 = std::pow(std::abs(det), 2.0 / 3.0);
    bool ok = std::abs(det) > 0 && std::isfinite(det);
    for (int i = 0; ok && i < 3; ++i)
        for (int j = 0; j < 3; ++j)
            if (std::abs(dot(c[i], c[j]) / s2 - (i == j ? 1.0 : 0.0)) > 1e-6) ok = false;
    if (!ok)
        ctx.fail(at,
                 "must be a rotation (optionally mirrored and uniformly scaled): its "
                 "columns orthogonal and of one length");
    const double s = std::sqrt(s2);
    EnvironmentFrame f;
    f.x = c[0] / s, f.y = c[1] / s, f.z = c[2] / s;
    return f;
}

}  // namespace

std::unique_ptr<EnvironmentLight> parseEnvironmentLight(const SceneContext& ctx, const json& v,
                                                        const JsonLoc& at, double min_nm,
                                                        double max_nm) {
    ctx.checkKeys(v, at,
                  {"type", "file", "mapping", "up", "rotate_deg", "matrix", "radiance",
                   "illuminance", "clamp_negative"});
    const JsonLoc file_at = at.key("file");
    const std::string file = ctx.string(ctx.require(v, at, "file"), file_at);  // as written
    const std::string path = ctx.filePath(v["file"], file_at);
    EnvironmentMapping mapping = EnvironmentMapping::LatLong;
    if (auto* m = ctx.find(v, "mapping")) {
        const std::string name = ctx.string(*m, at.key("mapping"));
        if (name == "equal_area")
            mapping = EnvironmentMapping::EqualArea;
        else if (name != "latlong")
            ctx.fail(at.key("mapping"),
                     "unknown mapping \"" + name + "\" (known: latlong, equal_area)");
    }
    EnvironmentFrame frame;
    if (auto* m = ctx.find(v, "matrix")) {
        for (const char* k : {"up", "rotate_deg"})
            if (v.contains(k))
                ctx.fail(at.key(k), std::string("give either matrix or up/rotate_deg, not both"));
        frame = frameFromMatrix(ctx, *m, at.key("matrix"));
    } else {
        const Vec3 up = ctx.find(v, "up") ? ctx.direction(v["up"], at.key("up")) : Vec3(0, 1, 0);
        const double rotate =
            ctx.find(v, "rotate_deg") ? ctx.number(v["rotate_deg"], at.key("rotate_deg")) : 0.0;
        frame = environmentFrameFromUp(up, rotate);
    }

    // Amount key first (cheap checks before the image is read).
    const bool by_radiance = v.contains("radiance");
    if (by_radiance == v.contains("illuminance"))
        ctx.fail(by_radiance ? at.key("illuminance") : at,
                 "needs exactly one amount key: radiance or illuminance");
    const char* key = by_radiance ? "radiance" : "illuminance";
    const RadiometricQuantity q =
        by_radiance ? RadiometricQuantity::Radiance : RadiometricQuantity::Irradiance;
    const Amount amount = parseAmount(ctx, v[key], at.key(key), q);
    if (!by_radiance && unitKind(q, amount.unit) == UnitKind::Spectral)
        ctx.fail(at.key(key).key("unit"), "illuminance of a map takes lx or W/m2");

    EnvironmentImage image;
    std::string converted_from;  // the file's primaries when its RGB was converted to Rec.709
    try {
        image = readEnvironmentImage(path, &converted_from);
    } catch (const InputError& e) {
        ctx.fail(file_at, e.what());
    }
    if (mapping == EnvironmentMapping::EqualArea && image.width != image.height) {
        std::ostringstream m;
        m << "\"" << file << "\" is " << image.width << " x " << image.height
          << " pixels; an equal_area map must be square";
        ctx.fail(at.key("mapping"), m.str());
    }
    const bool clamp_negative =
        ctx.find(v, "clamp_negative") && ctx.boolean(v["clamp_negative"], at.key("clamp_negative"));
    for (size_t i = 0; i < image.rgb.size(); ++i) {
        if (clamp_negative && image.rgb[i] < 0) image.rgb[i] = 0;
        if (!(image.rgb[i] >= 0) || !std::isfinite(image.rgb[i])) {
            const size_t p = i / 3;
            std::ostringstream m;
            m << "\"" << file << "\": pixel (" << p % image.width << ", " << p / image.width
              << ") has "
              << "RGB"[i % 3] << " = " << image.rgb[i];
            if (!converted_from.empty())
                m << " in linear Rec.709, converted from the file's " << converted_from;
            m << "; an environment map needs finite values >= 0"
              << (clamp_negative ? "" : " (\"clamp_negative\": true reads negative ones as 0)");
            ctx.fail(file_at, m.str());
        }
    }

    double factor = 0;    // k: a pixel of rgb (1, 1, 1) radiates k D65 W/m2/sr/nm
    double per_unit = 1;  // by illuminance: what k = 1 gives, lx or W/m2
    try {
        if (by_radiance) {
            factor = amountScaleFactor(namedSpectrum("D65"), q, amount, min_nm, max_nm);
        } else {
            const EnvironmentIlluminance e =
                environmentUpperIlluminance(image, mapping, min_nm, max_nm);
            const bool lux = unitKind(q, amount.unit) == UnitKind::Photometric;
            per_unit = lux ? e.photometric_lx : e.radiometric_W_m2;
        }
    } catch (const InputError& e) {
        ctx.fail(at.key(key), e.what());
    }
    // Outside the try: its own message already names the key (caught, it was named twice).
    if (!by_radiance) {
        if (!(per_unit > 0))
            ctx.fail(at.key(key),
                     "the map is black above its horizon (about up), so no scale gives it an "
                     "illuminance");
        factor = amount.value / per_unit;
    }
    // Its brightest pixel, as D65 at its largest component (the uplift of a saturated colour
    // peaks within a small factor of that; the limit is 13 orders of magnitude below float's).
    float brightest = 0;
    for (float v : image.rgb) brightest = std::max(brightest, v);
    checkSpectralAmount(ctx, namedSpectrum("D65").scaled(factor * brightest), at.key(key),
                        "W/m2/sr/nm", min_nm, max_nm);
    return std::make_unique<EnvironmentLight>(std::move(image), mapping, frame, factor, min_nm,
                                              max_nm);
}

}  // namespace candela

#include <algorithm>
#include <cmath>

#include "geometry/equal_area_sphere.h"
#include "scene_io/goniometric_image.h"
#include "scene_io/pbrt_converter.h"
#include "scene_io/scene_environment.h"
#include "spectral/constants.h"
#include "spectral/error.h"
#include "spectral/rgb_colorspace.h"

namespace candela::pbrt_import {

json Converter::lightSpectrum(Params& p, const char* name, double* factor) {
    const PbrtParam* s = p.findTyped(name, {"rgb", "spectrum", "blackbody"});
    *factor = 1.0;
    if (!s) return "D65";  // the colour space's illuminant (sRGB: D65)
    json j = spectrum(*s, SpectrumKind::Illuminant, p.what(), factor);
    if (j.is_number()) fail(s->loc, p.what() + ": \"" + name + "\" must be a spectrum");
    return j;
}

void Converter::light(const PbrtStatement& st) {
    const std::string& type = st.strings[0];
    Params p(*this, st, attributes("light"), "LightSource \"" + type + "\"");
    const double scale = p.getFloat("scale", 1);
    json l;
    double f = 1;
    if (type == "point") {
        json s = lightSpectrum(p, "I", &f);
        const double power = p.getFloat("power", -1);
        const Vec3 from = p.getPoint("from").value_or(Vec3(0, 0, 0));
        const double cd = scale * f * (power > 0 ? power / (4 * kPi) : 1.0);
        l = {{"type", "point"},
             {"position", vec(gs_.ctm.point(from))},
             {"spectrum", s},
             {"intensity", {{"value", num(cd)}, {"unit", "cd"}}}};
    } else if (type == "spot") {
        json s = lightSpectrum(p, "I", &f);
        const double power = p.getFloat("power", -1);
        const double cone = p.getFloat("coneangle", 30), delta = p.getFloat("conedeltaangle", 5);
        const Vec3 from = p.getPoint("from").value_or(Vec3(0, 0, 0));
        const Vec3 to = p.getPoint("to").value_or(Vec3(0, 0, 1));
        if (length(to - from) == 0) fail(st.loc, p.what() + ": from and to coincide");
        const double cos_end = std::cos(cone * kPi / 180),
                     cos_start = std::cos((cone - delta) * kPi / 180);
        const double k_e = 2 * kPi * ((1 - cos_start) + (cos_start - cos_end) / 2);
        const double cd = scale * f * (power > 0 ? power / k_e : 1.0);
        l = {{"type", "spot"},
             {"position", vec(gs_.ctm.point(from))},
             {"direction", vec(normalize(gs_.ctm.vector(to - from)))},
             {"cone_deg", num(std::max(cone - delta, 1e-6))},
             {"falloff_deg", num(cone)},
             {"spectrum", s},
             {"intensity", {{"value", num(cd)}, {"unit", "cd"}}}};
    } else if (type == "distant") {
        json s = lightSpectrum(p, "L", &f);
        const double e = p.getFloat("illuminance", -1);
        const Vec3 from = p.getPoint("from").value_or(Vec3(0, 0, 0));
        const Vec3 to = p.getPoint("to").value_or(Vec3(0, 0, 1));
        if (length(to - from) == 0) fail(st.loc, p.what() + ": from and to coincide");
        l = {{"type", "distant"},
             {"direction", vec(normalize(gs_.ctm.vector(to - from)))},
             {"spectrum", s},
             {"irradiance", {{"value", num(scale * f * (e > 0 ? e : 1.0))}, {"unit", "lx"}}}};
    } else if (type == "infinite") {
        if (p.find("filename") && !p.getString("filename", "").empty()) {
            l = imageInfiniteLight(p, st, scale);
        } else {
            if (p.find("portal")) unsupported("portal", st.loc, "infinite light portal");
            json s = lightSpectrum(p, "L", &f);
            const double e = p.getFloat("illuminance", -1);
            l = {{"type", "dome"},
                 {"spectrum", s},
                 {"radiance",
                  {{"value", num(scale * f * (e > 0 ? e / kPi : 1.0))}, {"unit", "cd/m2"}}}};
        }
    } else if (type == "goniometric") {
        l = goniometric(p, st, scale);
    } else {
        unsupported("light " + type, st.loc, "LightSource \"" + type + "\"");
        return;
    }
    p.finish();
    const size_t i = out_.scene["lights"].size();
    out_.scene["lights"].push_back(l);
    at("/lights/" + std::to_string(i), st.loc);
}

// pbrt-v4's GoniometricLight::Create (lights.cpp): the image read as one channel (Y, or the
// average of R, G, B), square, no infinite or NaN pixels; scale /= SpectrumToPhotometric(I) (the
// factor f here); with "power" P > 0, scale *= P / k_e with k_e = 4 pi sum(pixels) / (w h) (the
// image's integral over the sphere, its pixels being equal solid angles). Its I(w) is
// scale I(lambda) pixel(EqualAreaSphereToSquare(w')) with the nearest pixel (LookupNearest,
// clamped) and w' = (renderFromLight swapYZ)^-1 w: light-space (x, z, y). So in Candela the image
// is an equal-area, nearest-pixel goniometric distribution whose frame is X, Y, Z = rows 0, 2, 1
// of the CTM's inverse 3x3 part (the swap makes it a mirror image of the light's frame:
// Y = -(Z x X)), at the light-space origin, with I0 = scale f P_max (P / k_e) cd at the
// brightest pixel P_max (pbrt-v4's luminous intensity is int ybar I dl: scene_io/pbrt_scene.h).
json Converter::goniometric(Params& p, const PbrtStatement& st, double scale) {
    double f = 1;
    json s = lightSpectrum(p, "I", &f);
    const double power = p.getFloat("power", -1);
    const std::string file = p.getString("filename", "");
    if (file.empty())
        fail(st.loc, p.what() + ": needs \"string filename\" (an equal-area intensity image)");
    const std::string path = resolveFile(file, st.loc);
    IntensityGrid grid;
    try {
        grid = readIntensityImage(path, IntensityImageEncoding::Auto);
    } catch (const InputError& e) {
        fail(st.loc, p.what() + ": " + e.what());
    }
    if (grid.width != grid.height)
        fail(st.loc, p.what() + ": " + path + ": image resolution (" + std::to_string(grid.width) +
                         ", " + std::to_string(grid.height) +
                         ") is not square, as pbrt-v4's equal-area images must be");
    double sum = 0, peak = 0;
    for (double v : grid.values) sum += v, peak = std::max(peak, v);
    if (!(peak > 0)) fail(st.loc, p.what() + ": " + path + ": the image is zero everywhere");
    const double k_e = 4 * kPi * sum / (static_cast<double>(grid.width) * grid.height);
    const double cd = scale * f * peak * (power > 0 ? power / k_e : 1.0);

    PbrtMatrix inv;
    if (!gs_.ctm.inverse(&inv)) fail(st.loc, p.what() + ": the transform is singular");
    auto row = [&](int i) { return Vec3(inv.m[i][0], inv.m[i][1], inv.m[i][2]); };
    const Vec3 r0 = row(0), r1 = row(1), r2 = row(2);
    const double n0 = length(r0);
    const bool rigid = std::abs(n0 - 1) <= 1e-6 && std::abs(length(r1) - 1) <= 1e-6 &&
                       std::abs(length(r2) - 1) <= 1e-6 && std::abs(dot(r0, r1)) <= 1e-6 &&
                       std::abs(dot(r1, r2)) <= 1e-6 && std::abs(dot(r2, r0)) <= 1e-6;
    Vec3 z = normalize(r1), x = normalize(r0 - z * dot(r0, z));
    Vec3 y = cross(z, x);
    if (dot(y, r2) < 0) y = -y;  // the handedness the transform and the swap give
    if (!rigid)
        unsupported("goniometric transform", st.loc,
                    "a goniometric light under a transform with scale or shear (pbrt-v4 looks up "
                    "its image at an unnormalised direction there)",
                    "drawn with the transform's rotation alone");
    return {{"type", "point"},
            {"position", vec(gs_.ctm.point(Vec3(0, 0, 0)))},
            {"axis", vec(z)},
            {"spectrum", s},
            {"distribution",
             {{"goniometric", relativePath(path)},
              {"mapping", "equal_area"},
              {"interpolation", "nearest"},
              {"x_axis", vec(x)},
              {"y_axis", vec(y)}}},
            {"intensity", {{"value", num(cd)}, {"unit", "cd"}}}};
}

// pbrt-v4's ImageInfiniteLight (lights.cpp, LightBase::Create "infinite" and ImageLe): an
// equal-area square image of RGB (its colour space taken as sRGB; a file whose chromaticities
// say otherwise is converted to Rec.709 by readEnvironmentImage, Bradford to D65, where pbrt-v4
// uplifts in the file's space if it is one it knows, with that space's illuminant, and warns and
// reads sRGB otherwise), each pixel's radiance
// scale' x RGBIlluminantSpectrum(rgb clamped at 0), nearest lookup, direction in the light's
// frame w_light = normalize(renderFromLight^-1 w). scale' = scale / SpectrumToPhotometric(D65),
// so rgb (1, 1, 1) has int ybar L = scale "nits" = Candela's `radiance` in cd/m2 (pbrt_scene.h);
// with "illuminance" E_v, scale' *= E_v / illuminance_per_scale_lx, pbrt's sum over the pixel
// centres with w.z > 0:
//     illuminance_per_scale_lx = 2 pi / (width height) sum_pixels sum_c rgb_c lum_c w.z,
// lum the colour space's luminance row (unclamped values). Reproduced as written: each pixel
// subtends 4 pi / (width height), so a map's true upper-hemisphere illuminance is twice that
// sum and the imported light, as pbrt-v4 renders it, gives 2 E_v on a plane facing the light's
// +z (README).
json Converter::imageInfiniteLight(Params& p, const PbrtStatement& st, double scale) {
    const std::string file = p.getString("filename", "");
    if (p.find("L"))
        fail(st.loc, p.what() +
                         ": can't specify both emission \"L\" and \"filename\" (as "
                         "pbrt-v4)");
    if (p.find("portal"))
        unsupported("portal", st.loc,
                    "infinite light portal (the image lights the scene from every direction)");
    const double e_v = p.getFloat("illuminance", -1);
    const std::string path = resolveFile(file, st.loc);
    EnvironmentImage image;
    try {
        image = readEnvironmentImage(path);
    } catch (const std::exception& e) {
        fail(st.loc, p.what() + ": cannot read image \"" + file + "\": " + e.what());
    }
    if (image.width != image.height)
        fail(st.loc, p.what() + ": image \"" + file + "\" is " + std::to_string(image.width) +
                         " x " + std::to_string(image.height) +
                         " pixels; pbrt-v4 needs a square equal-area image");
    for (float v : image.rgb)
        if (!std::isfinite(v))
            fail(st.loc, p.what() + ": image \"" + file +
                             "\" has infinite or not-a-number pixels (pbrt-v4 rejects them)");
    double radiance_nits = scale;
    if (e_v > 0) {
        const Mat3& m = rec709().rgb_to_xyz;
        const double lum[3] = {m.m[1][0], m.m[1][1], m.m[1][2]};
        double illuminance_per_scale_lx = 0;
        for (int y = 0; y < image.height; ++y)
            for (int x = 0; x < image.width; ++x) {
                const Vec3 w = equalAreaSquareToSphere(
                    SquarePoint{(x + 0.5) / image.width, (y + 0.5) / image.height});
                if (w.z <= 0) continue;
                const float* rgb = image.at(x, y);
                for (int c = 0; c < 3; ++c) illuminance_per_scale_lx += rgb[c] * lum[c] * w.z;
            }
        illuminance_per_scale_lx *= 2 * kPi / (static_cast<double>(image.width) * image.height);
        if (!(illuminance_per_scale_lx > 0))
            fail(st.loc, p.what() +
                             ": \"illuminance\" with an image that is black above its "
                             "horizon (+z)");
        radiance_nits *= e_v / illuminance_per_scale_lx;
    }
    // The light's axes in the world: the columns of the CTM's linear part. A rotation, mirrored
    // or uniformly scaled, maps directions exactly as pbrt-v4's normalize(M^-1 w); under a
    // non-uniform scale or shear pbrt-v4 bends the map's directions, which one frame can't: keep
    // the pole (light +z, the illuminance hemisphere), orthonormalise x against it, y = z x x
    // with the transform's handedness, and report it.
    const PbrtMatrix& c = gs_.ctm;
    auto column = [&](int i) { return Vec3(c.m[0][i], c.m[1][i], c.m[2][i]); };
    Vec3 a[3] = {column(0), column(1), column(2)};
    const double det = dot(a[0], cross(a[1], a[2]));
    if (!(std::abs(det) > 0) || !std::isfinite(det))
        fail(st.loc, p.what() + ": the light transform is singular");
    const double s2 = std::pow(std::abs(det), 2.0 / 3.0);
    bool rotation = true;
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j)
            if (std::abs(dot(a[i], a[j]) / s2 - (i == j ? 1.0 : 0.0)) > 1e-6) rotation = false;
    if (!rotation) {
        const Vec3 z = normalize(a[2]), x = normalize(a[0] - z * dot(a[0], z));
        Vec3 y = cross(z, x);
        if (dot(y, a[1]) < 0) y = -y;
        a[0] = x, a[1] = y, a[2] = z;
        unsupported("infinite light transform", st.loc,
                    "an image infinite light under a transform with non-uniform scale or shear "
                    "(pbrt-v4 looks up its image at normalize(M^-1 w), bending the map)",
                    "drawn with the transform orthonormalised (its +z axis kept)");
    }
    json matrix = json::array();
    for (int r = 0; r < 3; ++r) {
        auto at = [&](const Vec3& v) { return r == 0 ? v.x : r == 1 ? v.y : v.z; };
        matrix.push_back(json::array({num(at(a[0])), num(at(a[1])), num(at(a[2]))}));
    }
    return {{"type", "environment"},
            {"file", relativePath(path)},
            {"mapping", "equal_area"},
            {"matrix", matrix},
            {"clamp_negative", true},  // pbrt-v4's ClampZero(rgb) in ImageLe
            {"radiance", {{"value", num(radiance_nits)}, {"unit", "cd/m2"}}}};
}

// The area light's emission for a pbrt shape of area A (per triangle for meshes; NaN: not
// known, `power` ignored and reported).
std::optional<json> Converter::emission(const GraphicsState& g, double area_m2) {
    if (!g.area_light) return std::nullopt;
    const PbrtStatement& st = *g.area_light;
    Params p(*this, st, nullptr, "AreaLightSource \"diffuse\"");
    double f = 1;
    json s = lightSpectrum(p, "L", &f);
    const double scale = p.getFloat("scale", 1);
    const bool two_sided = p.getBool("twosided", false);
    const double power = p.getFloat("power", -1);
    if (p.find("filename")) unsupported("emission image", st.loc, "an area light image");
    double nits = scale * f;
    if (power > 0 && std::isfinite(area_m2)) nits *= power / ((two_sided ? 2 : 1) * area_m2 * kPi);
    p.finish();
    json e = {{"spectrum", s}, {"radiance", {{"value", num(nits)}, {"unit", "cd/m2"}}}};
    if (two_sided) e["two_sided"] = true;
    return e;
}

}  // namespace candela::pbrt_import

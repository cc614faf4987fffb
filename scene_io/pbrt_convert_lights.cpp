#include <algorithm>
#include <cmath>

#include "scene_io/pbrt_converter.h"
#include "spectral/constants.h"
#include "spectral/error.h"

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
            unsupported("image infinite", st.loc,
                        "LightSource \"infinite\" with an image (no environment maps in Candela)");
            return;
        }
        if (p.find("portal")) unsupported("portal", st.loc, "infinite light portal");
        json s = lightSpectrum(p, "L", &f);
        const double e = p.getFloat("illuminance", -1);
        l = {
            {"type", "dome"},
            {"spectrum", s},
            {"radiance", {{"value", num(scale * f * (e > 0 ? e / kPi : 1.0))}, {"unit", "cd/m2"}}}};
    } else {
        unsupported("light " + type, st.loc, "LightSource \"" + type + "\"");
        return;
    }
    p.finish();
    const size_t i = out_.scene["lights"].size();
    out_.scene["lights"].push_back(l);
    at("/lights/" + std::to_string(i), st.loc);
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

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "picture_io/image_file.h"
#include "scene_io/pbrt_converter.h"
#include "scene_io/pbrt_named_spectra.h"
#include "spectral/error.h"
#include "spectral/rgb_to_spectrum.h"

namespace candela::pbrt_import {

namespace fs = std::filesystem;

void Converter::texture(const PbrtStatement& st) {
    const std::string& name = st.strings[0];
    const std::string& type = st.strings[1];
    const std::string& cls = st.strings[2];
    Params p(*this, st, attributes("texture"), "Texture \"" + name + "\"");
    if (type != "spectrum" && type != "float" && type != "color")
        fail(st.loc, "Texture \"" + name + "\": type must be \"spectrum\" or \"float\", got \"" +
                         type + "\"");
    TextureValue tv;
    tv.is_float = type == "float";
    if (tv.is_float) {
        unsupported("float texture", st.loc, "Texture of type \"float\" (roughness etc.)");
        textures_[name] = tv;
        return;
    }
    if (cls == "imagemap") {
        const std::string file = p.getString("filename", "");
        if (file.empty()) fail(st.loc, "Texture \"" + name + "\": imagemap needs a filename");
        const std::string path = resolveFile(file, st.loc);
        try {
            readImageFile(path);
        } catch (const std::exception& e) {
            fail(st.loc,
                 "Texture \"" + name + "\": cannot read image \"" + file + "\": " + e.what());
        }
        std::string ext = fs::path(file).extension().string();
        std::transform(ext.begin(), ext.end(), ext.begin(), ::tolower);
        // As pbrt-v4's Image::Read: only PNG follows "encoding" (default sRGB); EXR, PFM and HDR
        // are linear and the formats it reads through stb_image (JPEG, TGA, BMP, ...) sRGB,
        // whatever the parameter says. Formats pbrt-v4 cannot read (TIFF, ...) follow it,
        // linear by default.
        const bool linear_format = ext == ".exr" || ext == ".pfm" || ext == ".hdr";
        const bool stb_format = ext == ".jpg" || ext == ".jpeg" || ext == ".tga" || ext == ".bmp" ||
                                ext == ".gif" || ext == ".psd" || ext == ".pnm" || ext == ".ppm" ||
                                ext == ".pgm" || ext == ".pic";
        const std::string stated = p.getString("encoding", ext == ".png" ? "sRGB" : "linear");
        std::string encoding = linear_format ? "linear" : stb_format ? "sRGB" : stated;
        if (encoding != "sRGB" && encoding != "linear") {
            unsupported("texture encoding", st.loc,
                        "Texture encoding \"" + encoding + "\" (sRGB or linear only)");
            encoding = "sRGB";
        }
        if (p.getFloat("scale", 1) != 1)
            unsupported("texture scale", st.loc, "imagemap \"scale\" other than 1");
        if (p.getBool("invert", false)) unsupported("texture invert", st.loc, "imagemap invert");
        const std::string wrap = p.getString("wrap", "repeat");
        if (wrap != "repeat")
            unsupported("texture wrap", st.loc, "imagemap wrap other than repeat");
        // pbrt-v4's filters all read its MIP pyramid at the footprint's level: "bilinear" (its
        // default) in the level below, "trilinear" blending the two around it, as Candela's
        // trilinear filter (the default of the JSON it becomes) does for both. "point" and "ewa"
        // (anisotropic) have no Candela counterpart: they are filtered trilinearly too.
        const std::string filter = p.getString("filter", "bilinear");
        if (filter == "point" || filter == "ewa")
            unsupported("texture filter " + filter, st.loc, "imagemap filter \"" + filter + "\"",
                        "filtered trilinearly");
        else if (filter != "bilinear" && filter != "trilinear")
            fail(st.loc, "Texture \"" + name + "\": unknown filter \"" + filter +
                             "\" (pbrt-v4 knows point, bilinear, trilinear, ewa)");
        p.getFloat("maxanisotropy", 8);
        if (p.find("mapping") && p.getString("mapping", "uv") != "uv")
            unsupported("texture mapping", st.loc, "texture mapping other than uv");
        if (p.getFloat("uscale", 1) != 1 || p.getFloat("vscale", 1) != 1 ||
            p.getFloat("udelta", 0) != 0 || p.getFloat("vdelta", 0) != 0)
            unsupported("uv transform", st.loc, "texture uscale/vscale/udelta/vdelta");
        tv.value = {{"texture", relativePath(path)}, {"encoding", encoding}};
    } else if (cls == "constant") {
        const PbrtParam* v = p.findTyped("value", {"float", "rgb", "spectrum", "blackbody"});
        tv.value = v ? spectrum(*v, SpectrumKind::Albedo, p.what()) : json(1);
    } else if (cls == "scale") {
        // tex x scale: representable when both are plain numbers.
        auto tex = spectrumOrTexture(p, "tex", SpectrumKind::Albedo);
        auto sc = spectrumOrTexture(p, "scale", SpectrumKind::Albedo);
        const json a = tex ? *tex : json(1), b = sc ? *sc : json(1);
        if (a.is_number() && b.is_number())
            tv.value = num(a.get<double>() * b.get<double>());
        else if (b.is_number() && b.get<double>() == 1)
            tv.value = a;
        else if (a.is_number() && a.get<double>() == 1)
            tv.value = b;
        else
            unsupported("scale texture", st.loc, "a \"scale\" texture of non-constant values");
    } else {
        unsupported("texture " + cls, st.loc, "Texture class \"" + cls + "\"");
        textures_[name] = tv;
        return;
    }
    textures_[name] = tv;
    p.finish();
}

const std::vector<PbrtParam>* Converter::attributes(const std::string& target) const {
    auto it = gs_.attributes.find(target);
    return it == gs_.attributes.end() ? nullptr : &it->second;
}

// pbrt's roughness parameters as Candela's GGX alpha: number or [alpha_u, alpha_v].
std::optional<json> Converter::roughness(Params& p, bool isotropic_only) {
    const bool remap = p.getBool("remaproughness", true);
    auto get = [&](const char* n) -> std::optional<double> {
        const PbrtParam* q = p.findTyped(n, {"float", "texture"});
        if (!q) return std::nullopt;
        if (q->type == "texture") {
            unsupported("roughness texture", q->loc, p.what() + ": a roughness texture");
            return std::nullopt;
        }
        return p.one(*q).numbers[0];
    };
    const std::optional<double> r = get("roughness");
    std::optional<double> u = get("uroughness"), v = get("vroughness");
    if (!u) u = r;
    if (!v) v = r;
    const double ru = u.value_or(0), rv = v.value_or(0);
    if (ru < 0 || rv < 0) fail(p.statement().loc, p.what() + ": roughness must not be negative");
    const double au = remap ? std::sqrt(ru) : ru, av = remap ? std::sqrt(rv) : rv;
    if (au == 0 && av == 0) return std::nullopt;
    if (au > 1 || av > 1) {
        unsupported("roughness > 1", p.statement().loc, p.what() + ": a GGX alpha above 1",
                    "clamped to 1");
    }
    const double cu = std::min(au, 1.0), cv = std::min(av, 1.0);
    if (cu == cv || isotropic_only) {
        if (cu != cv)
            unsupported("anisotropic coating", p.statement().loc,
                        p.what() + ": anisotropic roughness of a coating", "uroughness used");
        return num(cu);
    }
    return json::array({num(cu), num(cv)});
}

json Converter::eta(Params& p, double fallback) {
    const PbrtParam* e = p.findTyped("eta", {"float", "spectrum", "texture"});
    if (!e) return num(fallback);
    if (e->type == "texture") {
        unsupported("eta texture", e->loc, p.what() + ": an eta texture");
        return num(fallback);
    }
    return spectrum(*e, SpectrumKind::Unbounded, p.what());
}

// The Candela material for a pbrt Material/MakeNamedMaterial; nullopt for "interface".
std::optional<json> Converter::material(const PbrtStatement& st, const std::string& type,
                                        const std::string& what) {
    Params p(*this, st, attributes("material"), what);
    if (st.keyword == "MakeNamedMaterial") p.find("type");
    json m;
    if (type == "interface" || type == "" || type == "none") {
        p.finish();
        return std::nullopt;
    }
    if (p.find("displacement")) unsupported("displacement", st.loc, what + ": displacement");
    if (p.find("normalmap")) unsupported("normalmap", st.loc, what + ": normalmap");
    if (type == "diffuse") {
        m = {{"type", "diffuse"},
             {"albedo",
              spectrumOrTexture(p, "reflectance", SpectrumKind::Albedo).value_or(num(0.5))}};
    } else if (type == "conductor") {
        m = {{"type", "conductor"}};
        const PbrtParam* refl = p.find("reflectance");
        if (refl && (p.find("eta") || p.find("k")))
            fail(st.loc, what + ": give either reflectance or eta and k");
        if (refl) {
            // pbrt-v4: eta = 1, k = 2 sqrt(r) / sqrt(1 - r), r clamped to [0, 0.9999].
            const PbrtParam* r =
                p.findTyped("reflectance", {"float", "rgb", "spectrum", "texture"});
            if (r->type == "texture") {
                unsupported("conductor reflectance texture", r->loc,
                            what + ": a reflectance texture on a conductor");
            } else {
                const json rj = spectrum(*r, SpectrumKind::Albedo, what);
                std::optional<Spectrum> rs;
                if (rj.is_number())
                    rs = Spectrum::constant(rj.get<double>());
                else if (rj.contains("rgb"))
                    rs = rgbToReflectance(rj["rgb"][0], rj["rgb"][1], rj["rgb"][2]);
                else
                    rs = Spectrum::piecewiseLinear(rj["nm"].get<std::vector<double>>(),
                                                   rj["values"].get<std::vector<double>>(),
                                                   "reflectance");
                json nm = json::array(), kv = json::array();
                for (int l = 360; l <= 830; l += 5) {
                    const double c = std::clamp((*rs)(l), 0.0, 0.9999);
                    nm.push_back(l);
                    kv.push_back(2 * std::sqrt(c) / std::sqrt(1 - c));
                }
                m["eta"] = 1;
                m["k"] = {{"nm", nm}, {"values", kv}};
            }
        } else {
            const PbrtParam* e = p.findTyped("eta", {"float", "spectrum", "rgb", "texture"});
            const PbrtParam* k = p.findTyped("k", {"float", "spectrum", "rgb", "texture"});
            auto value = [&](const PbrtParam* q, const char* fallback) -> json {
                if (!q) return *pbrtNamedSpectrum(fallback);
                if (q->type == "texture") {
                    unsupported("conductor texture", q->loc, what + ": an eta/k texture");
                    return *pbrtNamedSpectrum(fallback);
                }
                return spectrum(*q, SpectrumKind::Unbounded, what);
            };
            m["eta"] = value(e, "metal-Cu-eta");
            m["k"] = value(k, "metal-Cu-k");
        }
        if (auto r = roughness(p, false)) m["roughness"] = *r;
    } else if (type == "dielectric") {
        m = {{"type", "dielectric"}, {"ior", eta(p, 1.5)}};
        if (auto r = roughness(p, false)) m["roughness"] = *r;
    } else if (type == "thindielectric") {
        // No absorption in pbrt's thin dielectric: the thickness changes nothing.
        m = {{"type", "thin_dielectric"}, {"ior", eta(p, 1.5)}, {"thickness_mm", 1}};
    } else if (type == "coateddiffuse") {
        m = {{"type", "coated_diffuse"},
             {"albedo",
              spectrumOrTexture(p, "reflectance", SpectrumKind::Albedo).value_or(num(0.5))},
             {"ior", eta(p, 1.5)}};
        if (m["ior"].is_object())
            unsupported("coating dispersion", st.loc, what + ": a spectral coating eta");
        if (auto r = roughness(p, true)) m["roughness"] = *r;
        // pbrt's layered BSDF: a layer of optical depth `thickness` (default 0.01) and albedo
        // `albedo` (default 0) between coating and base, walked stochastically. With albedo 0 the
        // layer only attenuates, exp(-thickness / cos) a pass: Candela's coating_optical_depth.
        // A scattering layer (albedo > 0) is not modelled.
        if (p.find("albedo")) unsupported("coating albedo", st.loc, what + ": coating albedo");
        const double thickness = p.getFloat("thickness", 0.01);
        if (!(std::isfinite(thickness) && thickness >= 0))
            fail(st.loc, what + ": \"thickness\" must be finite and >= 0");
        m["coating_optical_depth"] = thickness;
        p.getInt("maxdepth", 10);
        p.getInt("nsamples", 1);
        p.findTyped("g", {"float"});
    } else {
        unsupported("material " + type, st.loc, "Material \"" + type + "\"",
                    "replaced by a diffuse of its reflectance or 0.5");
        json albedo = num(0.5);
        const PbrtParam* r = p.find("reflectance");
        if (r && r->type != "texture") {
            try {
                albedo = spectrum(*r, SpectrumKind::Albedo, what);
            } catch (const InputError&) {
                albedo = num(0.5);
            }
        }
        return json{{"type", "diffuse"}, {"albedo", albedo}};
    }
    p.finish();
    return m;
}

std::string Converter::addMaterial(const std::string& wanted, const json& m,
                                   const PbrtStatement& st) {
    std::string name = wanted;
    while (out_.scene["materials"].contains(name))
        name = wanted + "_" + std::to_string(++anonymous_materials_);
    out_.scene["materials"][name] = m;
    at("/materials/" + pointerSegment(name), st.loc);
    return name;
}

void Converter::materialStatement(const PbrtStatement& st) {
    auto m = material(st, st.strings[0], "Material \"" + st.strings[0] + "\"");
    gs_.interface_material = !m;
    gs_.material =
        m ? addMaterial("material_" + std::to_string(++anonymous_materials_), *m, st) : "";
}

void Converter::makeNamedMaterial(const PbrtStatement& st) {
    const std::string& name = st.strings[0];
    if (named_materials_.count(name)) fail(st.loc, "MakeNamedMaterial: \"" + name + "\" redefined");
    std::string type;
    for (const auto& p : st.params)
        if (p.name == "type") {
            if (p.type != "string" || p.strings.size() != 1)
                fail(p.loc, "MakeNamedMaterial \"" + name + "\": \"type\" must be one string");
            type = p.strings[0];
        }
    if (type.empty()) fail(st.loc, "MakeNamedMaterial \"" + name + "\": needs \"string type\"");
    auto m = material(st, type, "MakeNamedMaterial \"" + name + "\"");
    named_interface_[name] = !m;
    named_materials_[name] = m ? addMaterial(name, *m, st) : "";
}

std::string Converter::currentMaterial(const PbrtStatement& st) {
    if (!gs_.material.empty()) return gs_.material;
    if (!out_.scene["materials"].contains("pbrt_default")) {
        out_.scene["materials"]["pbrt_default"] = {{"type", "diffuse"}, {"albedo", 0.5}};
        at("/materials/pbrt_default", st.loc);
    }
    return "pbrt_default";
}

}  // namespace candela::pbrt_import

#include "scene_io/scene_materials.h"

#include <cmath>
#include <optional>
#include <sstream>

#include "materials/coated_diffuse.h"
#include "materials/conductor.h"
#include "materials/dielectric.h"
#include "materials/diffuse.h"
#include "materials/named_materials.h"
#include "materials/thin_dielectric.h"
#include "scene_io/image_texture.h"
#include "scene_io/scene_spectra.h"
#include "spectral/error.h"

namespace candela {
namespace {

using nlohmann::json;

std::string number(double x) {
    std::ostringstream s;
    s << x;
    return s.str();
}

class MaterialReader {
  public:
    MaterialReader(const SceneContext& ctx, double min_nm, double max_nm)
        : ctx_(ctx), min_nm_(min_nm), max_nm_(max_nm) {}

    ParsedMaterial read(const json& v, const JsonLoc& at) {
        ctx_.object(v, at);
        const std::string type = ctx_.string(ctx_.require(v, at, "type"), at.key("type"));
        ParsedMaterial out;
        needs_uv_ = false;
        if (type == "diffuse") {
            ctx_.checkKeys(v, at, {"type", "albedo"});
            out.material = std::make_unique<DiffuseMaterial>(albedo(v, at));
        } else if (type == "conductor") {
            ctx_.checkKeys(v, at, {"type", "metal", "eta", "k", "roughness", "coating"});
            out.material = conductor(v, at);
        } else if (type == "dielectric") {
            ctx_.checkKeys(
                v, at, {"type", "ior", "roughness", "absorption_per_m", "exterior_ior", "coating"});
            SpectrumTextureRef absorption = optionalAbsorption(v, at);
            out.needs_closed_shape = absorption != nullptr;
            out.needs_outward_normals = true;
            const double exterior =
                ctx_.find(v, "exterior_ior")
                    ? ctx_.positive(*ctx_.find(v, "exterior_ior"), at.key("exterior_ior"))
                    : 1.0;
            out.material = std::make_unique<DielectricMaterial>(
                ior(ctx_.require(v, at, "ior"), at.key("ior")), exterior, roughness(v, at),
                absorption, film(v, at));
        } else if (type == "thin_dielectric") {
            ctx_.checkKeys(v, at, {"type", "ior", "thickness_mm", "absorption_per_m"});
            const double thickness_mm =
                ctx_.positive(ctx_.require(v, at, "thickness_mm"), at.key("thickness_mm"));
            out.material = std::make_unique<ThinDielectricMaterial>(
                ior(ctx_.require(v, at, "ior"), at.key("ior")), thickness_mm * 1e-3,  // mm -> m
                optionalAbsorption(v, at));
        } else if (type == "coated_diffuse") {
            ctx_.checkKeys(
                v, at, {"type", "albedo", "ior", "roughness", "coating", "coating_optical_depth"});
            SpectrumTextureRef n = ctx_.find(v, "ior") ? ior(*ctx_.find(v, "ior"), at.key("ior"))
                                                       : constantTexture(1.5, min_nm_, max_nm_);
            double alpha = 0;
            if (auto* r = ctx_.find(v, "roughness")) {
                if (r->is_array())
                    ctx_.fail(at.key("roughness"),
                              "coated_diffuse takes one (isotropic) roughness, not [alpha_u, "
                              "alpha_v]");
                alpha = unitInterval(*r, at.key("roughness"));
            }
            out.material = std::make_unique<CoatedDiffuseMaterial>(
                albedo(v, at), n, alpha, film(v, at), min_nm_, max_nm_, opticalDepth(v, at));
        } else {
            ctx_.fail(at.key("type"),
                      "unknown material type \"" + type +
                          "\" (known: diffuse, conductor, dielectric, thin_dielectric, "
                          "coated_diffuse)");
        }
        out.needs_uv = needs_uv_;
        return out;
    }

  private:
    SpectrumTextureRef albedo(const json& v, const JsonLoc& at) const {
        const json& a = ctx_.require(v, at, "albedo");
        if (a.is_object() && ctx_.find(a, "texture")) return imageTexture(a, at.key("albedo"));
        return constantTexture(
            parseAlbedo(ctx_, ctx_.require(v, at, "albedo"), at.key("albedo"), min_nm_, max_nm_),
            min_nm_, max_nm_);
    }

    // {"texture": "file.png", "encoding": "sRGB" | "linear", "filter": "trilinear" | "bilinear"}
    // (encoding required: an 8-bit PNG is usually sRGB, an EXR linear, and a wrong guess changes
    // every reflectance; filter optional, trilinear MIP mapping by default).
    SpectrumTextureRef imageTexture(const json& v, const JsonLoc& at) const {
        ctx_.checkKeys(v, at, {"texture", "encoding", "filter"});
        const std::string file = ctx_.filePath(ctx_.require(v, at, "texture"), at.key("texture"));
        const JsonLoc eat = at.key("encoding");
        const std::string enc = ctx_.string(ctx_.require(v, at, "encoding"), eat);
        TextureEncoding encoding = TextureEncoding::Srgb;
        if (enc == "sRGB" || enc == "srgb")
            encoding = TextureEncoding::Srgb;
        else if (enc == "linear")
            encoding = TextureEncoding::Linear;
        else
            ctx_.fail(eat, "unknown encoding \"" + enc + "\" (known: \"sRGB\", \"linear\")");
        TextureFilter filter = TextureFilter::Trilinear;
        if (const json* f = ctx_.find(v, "filter")) {
            const JsonLoc fat = at.key("filter");
            const std::string name = ctx_.string(*f, fat);
            if (name == "bilinear")
                filter = TextureFilter::Bilinear;
            else if (name != "trilinear")
                ctx_.fail(fat,
                          "unknown filter \"" + name + "\" (known: \"trilinear\", \"bilinear\")");
        }
        needs_uv_ = true;
        try {
            return loadImageTexture(file, encoding, {1, 1, 1}, filter);
        } catch (const InputError& e) {
            ctx_.fail(at.key("texture"), e.what());
        }
    }

    double unitInterval(const json& v, const JsonLoc& at) const {
        const double x = ctx_.number(v, at);
        if (x < 0 || x > 1) ctx_.fail(at, "must lie in [0, 1] (GGX alpha), got " + v.dump());
        return x;
    }

    TrowbridgeReitz roughness(const json& v, const JsonLoc& at) const {
        const json* r = ctx_.find(v, "roughness");
        if (!r) return TrowbridgeReitz(0, 0);
        const JsonLoc rat = at.key("roughness");
        if (r->is_array()) {
            if (r->size() != 2) ctx_.fail(rat, "expected a number or [alpha_u, alpha_v]");
            return TrowbridgeReitz(unitInterval((*r)[0], rat.index(0)),
                                   unitInterval((*r)[1], rat.index(1)));
        }
        const double a = unitInterval(*r, rat);
        return TrowbridgeReitz(a, a);
    }

    // Checks a spectrum over the scene's range at every nanometre (and both ends): `ok` must hold.
    template <class Ok>
    void checkEverywhere(const Spectrum& s, const JsonLoc& at, Ok ok, const char* what) const {
        for (double l = min_nm_;; l = std::min(max_nm_, l + 1.0)) {
            const double x = s(l);
            if (!ok(x))
                ctx_.fail(at, std::string(what) + " at " + number(l) + " nm (got " + number(x) +
                                  "; the scene simulates " + number(min_nm_) + "-" +
                                  number(max_nm_) + " nm)");
            if (l >= max_nm_) break;
        }
    }

    // An index n(lambda): number, spectrum, {"sellmeier"}, {"cauchy"} or {"glass": NAME}.
    SpectrumTextureRef ior(const json& v, const JsonLoc& at) const {
        Spectrum n;
        bool constant = false;
        if (v.is_number()) {
            const double x = ctx_.number(v, at);
            if (!(x > 0)) ctx_.fail(at, "the index of refraction must be > 0, got " + v.dump());
            return constantTexture(x, min_nm_, max_nm_);
        }
        if (v.is_object() && ctx_.find(v, "sellmeier")) {
            ctx_.checkKeys(v, at, {"sellmeier"});
            const JsonLoc sat = at.key("sellmeier");
            const json& s = ctx_.object(*ctx_.find(v, "sellmeier"), sat);
            ctx_.checkKeys(s, sat, {"B", "C_um2"});
            SellmeierCoefficients c;
            c.B = threeNumbers(ctx_.require(s, sat, "B"), sat.key("B"));
            c.C_um2 = threeNumbers(ctx_.require(s, sat, "C_um2"), sat.key("C_um2"));
            n = sellmeierSpectrum(c);
        } else if (v.is_object() && ctx_.find(v, "cauchy")) {
            ctx_.checkKeys(v, at, {"cauchy"});
            const JsonLoc cat = at.key("cauchy");
            const json& c = ctx_.object(*ctx_.find(v, "cauchy"), cat);
            ctx_.checkKeys(c, cat, {"A", "B_um2"});
            n = cauchySpectrum(ctx_.number(ctx_.require(c, cat, "A"), cat.key("A")),
                               ctx_.number(ctx_.require(c, cat, "B_um2"), cat.key("B_um2")));
        } else if (v.is_object() && ctx_.find(v, "glass")) {
            ctx_.checkKeys(v, at, {"glass"});
            const std::string name = ctx_.string(*ctx_.find(v, "glass"), at.key("glass"));
            try {
                n = sellmeierSpectrum(namedGlass(name).coefficients);
            } catch (const InputError& e) {
                ctx_.fail(at.key("glass"), e.what());
            }
        } else {
            // Named spectra are illuminants (relative power), never indices of refraction.
            if (v.is_string())
                ctx_.fail(at,
                          "an index of refraction is a number, {\"nm\", \"values\"}, "
                          "{\"file\"}, {\"sellmeier\"}, {\"cauchy\"} or {\"glass\": "
                          "NAME}, not the spectrum name " +
                              v.dump());
            n = parseSpectrum(ctx_, v, at, SpectrumUse::Light);
            // A tabulated index that is flat over the range does not disperse.
            constant = n.minValue(min_nm_, max_nm_) == n.maxValue(min_nm_, max_nm_);
        }
        checkEverywhere(
            n, at, [](double x) { return std::isfinite(x) && x > 0; },
            "the index of refraction must be finite and > 0");
        return constantTexture(n, min_nm_, max_nm_, constant);
    }

    std::vector<double> threeNumbers(const json& v, const JsonLoc& at) const {
        if (!v.is_array() || v.size() != 3) ctx_.fail(at, "expected an array of three numbers");
        std::vector<double> out;
        for (size_t i = 0; i < 3; ++i) out.push_back(ctx_.number(v[i], at.index(i)));
        return out;
    }

    // A number or spectrum >= 0 under `key`, or null if absent: coated_diffuse's
    // "coating_optical_depth" (dimensionless), a dielectric's "absorption_per_m" (1/m).
    SpectrumTextureRef optionalNonNegative(const json& v, const JsonLoc& at, const char* key,
                                           const std::string& what) const {
        const json* a = ctx_.find(v, key);
        if (!a) return nullptr;
        const JsonLoc aat = at.key(key);
        if (a->is_number()) {  // one number: the same at every wavelength (one table)
            const double x = ctx_.number(*a, aat);
            if (!(std::isfinite(x) && x >= 0))
                ctx_.fail(aat, what + " must be >= 0, got " + a->dump());
            return constantTexture(x, min_nm_, max_nm_);
        }
        const Spectrum s = parseSpectrum(ctx_, *a, aat, SpectrumUse::Light);
        checkEverywhere(
            s, aat, [](double x) { return std::isfinite(x) && x >= 0; },
            (what + " must be >= 0").c_str());
        return constantTexture(s, min_nm_, max_nm_);
    }
    SpectrumTextureRef opticalDepth(const json& v, const JsonLoc& at) const {
        return optionalNonNegative(v, at, "coating_optical_depth", "the coating's optical depth");
    }
    SpectrumTextureRef optionalAbsorption(const json& v, const JsonLoc& at) const {
        return optionalNonNegative(v, at, "absorption_per_m", "the absorption coefficient (1/m)");
    }

    std::unique_ptr<Material> conductor(const json& v, const JsonLoc& at) const {
        Spectrum eta, k;
        const json* metal = ctx_.find(v, "metal");
        if (metal) {
            if (ctx_.find(v, "eta") || ctx_.find(v, "k"))
                ctx_.fail(at.key("metal"), "give either \"metal\" or \"eta\" and \"k\", not both");
            const std::string name = ctx_.string(*metal, at.key("metal"));
            try {
                const ComplexIndexSpectra m = namedMetal(name);
                eta = m.eta, k = m.k;
            } catch (const InputError& e) {
                ctx_.fail(at.key("metal"), e.what());
            }
        } else {
            if (!ctx_.find(v, "eta") || !ctx_.find(v, "k"))
                ctx_.fail(at, "a conductor needs \"metal\" or both \"eta\" and \"k\"");
            eta = parseSpectrum(ctx_, *ctx_.find(v, "eta"), at.key("eta"), SpectrumUse::Light);
            k = parseSpectrum(ctx_, *ctx_.find(v, "k"), at.key("k"), SpectrumUse::Light);
            checkEverywhere(
                eta, at.key("eta"), [](double x) { return std::isfinite(x) && x > 0; },
                "eta must be finite and > 0");
            checkEverywhere(
                k, at.key("k"), [](double x) { return std::isfinite(x) && x >= 0; },
                "k must be finite and >= 0");
        }
        return std::make_unique<ConductorMaterial>(constantTexture(eta, min_nm_, max_nm_),
                                                   constantTexture(k, min_nm_, max_nm_),
                                                   roughness(v, at), film(v, at));
    }

    std::optional<ThinFilm> film(const json& v, const JsonLoc& at) const {
        const json* c = ctx_.find(v, "coating");
        if (!c) return std::nullopt;
        const JsonLoc cat = at.key("coating");
        ctx_.object(*c, cat);
        ctx_.checkKeys(*c, cat, {"thin_film"});
        const JsonLoc fat = cat.key("thin_film");
        const json& f = ctx_.object(ctx_.require(*c, cat, "thin_film"), fat);
        ctx_.checkKeys(f, fat, {"ior", "thickness_nm"});
        ThinFilm film;
        film.ior = ctx_.number(ctx_.require(f, fat, "ior"), fat.key("ior"));
        if (!(film.ior > 0)) ctx_.fail(fat.key("ior"), "the film's index must be > 0");
        film.thickness_nm =
            ctx_.number(ctx_.require(f, fat, "thickness_nm"), fat.key("thickness_nm"));
        if (!(film.thickness_nm > 0))
            ctx_.fail(fat.key("thickness_nm"),
                      "the film's thickness must be > 0 nm, got " + f["thickness_nm"].dump());
        return film;
    }

    const SceneContext& ctx_;
    double min_nm_, max_nm_;
    mutable bool needs_uv_ = false;
};

}  // namespace

ParsedMaterial parseMaterial(const SceneContext& ctx, const json& v, const JsonLoc& at,
                             double min_nm, double max_nm) {
    return MaterialReader(ctx, min_nm, max_nm).read(v, at);
}

}  // namespace candela

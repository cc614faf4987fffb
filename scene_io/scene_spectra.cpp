#include "scene_io/scene_spectra.h"

#include <cmath>
#include <cstdio>
#include <string>

#include "spectral/csv_spectrum.h"
#include "spectral/error.h"
#include "spectral/human_response.h"
#include "spectral/integrate.h"
#include "spectral/named_spectra.h"
#include "spectral/photometry.h"
#include "spectral/rgb_to_spectrum.h"
#include "transport/spectral_estimator.h"

namespace candela {

Spectrum parseSpectrum(const SceneContext& ctx, const nlohmann::json& v, const JsonLoc& at,
                       SpectrumUse use) {
    try {
        if (v.is_number()) return Spectrum::constant(ctx.number(v, at));
        if (v.is_string()) return namedSpectrum(v.get<std::string>());
        if (!v.is_object()) ctx.fail(at, "expected a number, a spectrum name or an object");
        if (v.contains("rgb")) {
            ctx.checkKeys(v, at, {"rgb"});
            if (use != SpectrumUse::Reflectance)
                ctx.fail(at.key("rgb"), "RGB spectra are for reflectances only");
            const Vec3 c = ctx.vec3(v["rgb"], at.key("rgb"));
            for (int i = 0; i < 3; ++i)
                if (c[i] < 0 || c[i] > 1)
                    ctx.fail(at.key("rgb").index(i),
                             "must be in [0, 1], got " + v["rgb"][i].dump());
            return rgbToReflectance(c.x, c.y, c.z, at.path);
        }
        if (v.contains("file")) {
            ctx.checkKeys(v, at, {"file"});
            const std::string path = ctx.filePath(v["file"], at.key("file"));
            // The file's own errors name it and its line; the catch below adds the scene's.
            // Negative values are checked per use (lights here, albedo range in parseAlbedo).
            return spectrumFromCsvFile(path, false);
        }
        ctx.checkKeys(v, at, {"nm", "values"});
        const auto& nm = ctx.require(v, at, "nm");
        const auto& values = ctx.require(v, at, "values");
        if (!nm.is_array()) ctx.fail(at.key("nm"), "expected an array of wavelengths");
        if (!values.is_array()) ctx.fail(at.key("values"), "expected an array of values");
        std::vector<double> n, x;
        for (size_t i = 0; i < nm.size(); ++i)
            n.push_back(ctx.number(nm[i], at.key("nm").index(i)));
        for (size_t i = 0; i < values.size(); ++i)
            x.push_back(ctx.number(values[i], at.key("values").index(i)));
        return Spectrum::piecewiseLinear(n, x, "spectrum");
    } catch (const InputError& e) {
        // Errors from the spectral library carry no position: add it once.
        const std::string msg = e.what();
        if (ctx.doc().locates(msg)) throw;
        ctx.fail(at, msg);
    }
}

Spectrum parseLightSpectrum(const SceneContext& ctx, const nlohmann::json& v, const JsonLoc& at,
                            double min_nm, double max_nm) {
    const Spectrum s = parseSpectrum(ctx, v, at, SpectrumUse::Light);
    const double lo = s.minValue(min_nm, max_nm);
    if (lo < 0)
        ctx.fail(at, "a light spectrum must not be negative, but reaches " + std::to_string(lo));
    return s;
}

Spectrum parseAlbedo(const SceneContext& ctx, const nlohmann::json& v, const JsonLoc& at,
                     double min_nm, double max_nm) {
    const Spectrum s = parseSpectrum(ctx, v, at, SpectrumUse::Reflectance);
    const double lo = s.minValue(min_nm, max_nm), hi = s.maxValue(min_nm, max_nm);
    if (lo < 0 || hi > 1)
        ctx.fail(at, "albedo must be in [0, 1] at every wavelength of [" + std::to_string(min_nm) +
                         ", " + std::to_string(max_nm) + "] nm, but ranges over [" +
                         std::to_string(lo) + ", " + std::to_string(hi) + "]");
    return s;
}

Amount parseAmount(const SceneContext& ctx, const nlohmann::json& v, const JsonLoc& at,
                   RadiometricQuantity q) {
    ctx.object(v, at);
    ctx.checkKeys(v, at, {"value", "unit"});
    Amount a;
    a.value = ctx.number(ctx.require(v, at, "value"), at.key("value"));
    if (a.value < 0) ctx.fail(at.key("value"), "must not be negative");
    a.unit = ctx.string(ctx.require(v, at, "unit"), at.key("unit"));
    try {
        unitKind(q, a.unit);
    } catch (const InputError& e) {
        ctx.fail(at.key("unit"), e.what());
    }
    return a;
}

namespace {

constexpr EqualAmount kEqualAmounts[] = {EqualAmount::RadiantPower, EqualAmount::LuminousFlux,
                                         EqualAmount::Melanopic,
                                         EqualAmount::PhotosyntheticPhotons};

}  // namespace

const char* equalAmountWhat(EqualAmount equal) {
    switch (equal) {
        case EqualAmount::RadiantPower:
            return "radiant power";
        case EqualAmount::LuminousFlux:
            return "luminous flux";
        case EqualAmount::Melanopic:
            return "melanopic radiant power";
        case EqualAmount::PhotosyntheticPhotons:
            return "photosynthetic (400-700 nm) photon flux";
    }
    return "";
}

const char* equalAmountName(EqualAmount equal) {
    switch (equal) {
        case EqualAmount::RadiantPower:
            return "W";
        case EqualAmount::LuminousFlux:
            return "lm";
        case EqualAmount::Melanopic:
            return "melanopic";
        case EqualAmount::PhotosyntheticPhotons:
            return "ppf";
    }
    return "";
}

EqualAmount equalAmountFromName(const std::string& name) {
    std::string known;
    for (EqualAmount e : kEqualAmounts) {
        if (name == equalAmountName(e)) return e;
        known += std::string(known.empty() ? "" : ", ") + equalAmountName(e);
    }
    throw InputError("--equal: unknown amount \"" + name + "\" (known: " + known + ")");
}

double equalAmountIntegral(const Spectrum& s, EqualAmount equal, double min_nm, double max_nm) {
    // Per unit of s's own (W/nm, W/sr/nm ...): W, lm, melanopic W, umol/s.
    switch (equal) {
        case EqualAmount::RadiantPower:
            return radiometricIntegral(s, min_nm, max_nm);
        case EqualAmount::LuminousFlux:
            return photometricIntegral(s, min_nm, max_nm);
        case EqualAmount::Melanopic:
            return weightingIntegral(Weighting::Melanopic, s, min_nm, max_nm);
        case EqualAmount::PhotosyntheticPhotons:
            return weightingIntegral(Weighting::Ppf, s, min_nm, max_nm);
    }
    return 0.0;
}

void checkSpectralAmount(const SceneContext& ctx, const Spectrum& s, const JsonLoc& at,
                         const char* unit, double min_nm, double max_nm) {
    double peak = 0, at_nm = min_nm;
    for (double l = min_nm; l <= max_nm + 1e-9; l += 1.0) {
        const double v = std::abs(s(l));
        if (!std::isfinite(v) || v > peak) peak = v, at_nm = l;
        if (!std::isfinite(v)) break;
    }
    if (std::isfinite(peak) && peak <= kMaxSpectralAmount) return;
    char text[160];
    std::snprintf(text, sizeof text,
                  "%.3g %s at %g nm: beyond the %.0e %s the renderer's single-precision spectra "
                  "hold (is the amount a typing error?)",
                  peak, unit, at_nm, kMaxSpectralAmount, unit);
    ctx.fail(at, text);
}

Spectrum lightAmountSpectrum(const SceneContext& ctx, const Spectrum& shape, RadiometricQuantity q,
                             const Amount& amount, const JsonLoc& amount_at, double min_nm,
                             double max_nm, const SpectrumOverride* override_spectrum) {
    Spectrum s;
    try {
        s = scaleToAmount(shape, q, amount, min_nm, max_nm);
    } catch (const InputError& e) {
        ctx.fail(amount_at, e.what());
    }
    checkSpectralAmount(ctx, s, amount_at, unitsOf(q).spectral, min_nm, max_nm);
    if (!override_spectrum) return s;
    // The replacement keeps the chosen amount of the light as written (W, lm, melanopic, PPF).
    const Spectrum& o = override_spectrum->shape;
    const EqualAmount equal = override_spectrum->equal;
    const double target = equalAmountIntegral(s, equal, min_nm, max_nm);
    const double current = equalAmountIntegral(o, equal, min_nm, max_nm);
    if (!(current > 0)) {
        char range[64];
        std::snprintf(range, sizeof range, " over %g-%g nm", min_nm, max_nm);
        ctx.fail(amount_at, std::string("the replacement spectrum has no ") +
                                equalAmountWhat(equal) + range + " to scale (--equal " +
                                equalAmountName(equal) + ")");
    }
    const Spectrum replaced = o.scaled(target / current);
    checkSpectralAmount(ctx, replaced, amount_at, unitsOf(q).spectral, min_nm, max_nm);
    return replaced;
}

}  // namespace candela

// Spectra and amounts in a scene file (SPEC.md section 3):
//   spectrum: number | name (named_spectra.h) | {"nm": [...], "values": [...]} |
//             {"file": "x.csv"} (nm, value; # comments) | {"rgb": [r, g, b]} (reflectances only)
//   amount:   {"value": v, "unit": "U"}; exactly one amount key per light.
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "scene_io/scene_context.h"
#include "spectral/amount.h"
#include "spectral/spectrum.h"

namespace candela {

enum class SpectrumUse { Light, Reflectance };

Spectrum parseSpectrum(const SceneContext& ctx, const nlohmann::json& v, const JsonLoc& at,
                       SpectrumUse use);

// A light's spectral shape: non-negative at every wavelength of [min_nm, max_nm] (InputError).
Spectrum parseLightSpectrum(const SceneContext& ctx, const nlohmann::json& v, const JsonLoc& at,
                            double min_nm, double max_nm);

// A reflectance in [0, 1] at every wavelength of [min_nm, max_nm] (values outside are an error,
// not clamped).
Spectrum parseAlbedo(const SceneContext& ctx, const nlohmann::json& v, const JsonLoc& at,
                     double min_nm, double max_nm);

Amount parseAmount(const SceneContext& ctx, const nlohmann::json& v, const JsonLoc& at,
                   RadiometricQuantity q);

// What `candela compare --equal` keeps of every light as written (SPEC.md sections 2 and 6), each
// the integral of the light's spectral amount s (W/nm, W/sr/nm, W/m2/nm or W/m2/sr/nm):
//   RadiantPower           "W"          int s dl over the scene range             (W, ...)
//   LuminousFlux           "lm"         K_m int V s dl (photometry.h)             (lm, cd, lx ...)
//   Melanopic              "melanopic"  int s_mel s dl, CIE S 026 (human_response.h): melanopic
//                                       W, so the melanopic EDI (EDL) a light gives is kept too
//   PhotosyntheticPhotons  "ppf"        photons of 400-700 nm, umol/s (PPF, PPFD ...)
// each over the part of its weighting's range inside the scene's [min_nm, max_nm].
enum class EqualAmount { RadiantPower, LuminousFlux, Melanopic, PhotosyntheticPhotons };

// The command-line name ("W", "lm", "melanopic", "ppf").
const char* equalAmountName(EqualAmount equal);
// What the amount is, in words, for messages and tables ("radiant power", ...).
const char* equalAmountWhat(EqualAmount equal);
// The inverse; InputError listing the known names for any other.
EqualAmount equalAmountFromName(const std::string& name);
// The integral that `equal` keeps, of a spectral amount per nm, over [min_nm, max_nm].
double equalAmountIntegral(const Spectrum& spectral_quantity_per_nm, EqualAmount equal,
                           double min_nm, double max_nm);

// Replaces every light's spectrum for `candela compare`: the new shape scaled so the light keeps
// the amount `equal` names (radiant power, luminous flux, melanopic or PPF) it has as written.
struct SpectrumOverride {
    Spectrum shape;
    EqualAmount equal = EqualAmount::RadiantPower;

    SpectrumOverride(Spectrum shape_, EqualAmount equal_ = EqualAmount::RadiantPower)
        : shape(std::move(shape_)), equal(equal_) {}
};

// The largest spectral amount a light may have, in its own unit per nm (W/nm, W/sr/nm, W/m2/nm,
// W/m2/sr/nm): 1e25, a million million times the sun's radiance. The renderer's spectra are single
// precision (at most 3.4e38) and a path's throughput divides by densities: 1e42 lm on a panel
// gave infinite pixels, exit 0.
inline constexpr double kMaxSpectralAmount = 1e25;

// InputError at `at` if s (per nm, in `unit`) exceeds kMaxSpectralAmount anywhere on the 1 nm
// grid of [min_nm, max_nm], or is not finite there.
void checkSpectralAmount(const SceneContext& ctx, const Spectrum& s, const JsonLoc& at,
                         const char* unit, double min_nm, double max_nm);

// The light's spectral amount (per nm) from its `spectrum` and amount, with an optional override;
// checked by checkSpectralAmount.
Spectrum lightAmountSpectrum(const SceneContext& ctx, const Spectrum& shape, RadiometricQuantity q,
                             const Amount& amount, const JsonLoc& amount_at, double min_nm,
                             double max_nm, const SpectrumOverride* override_spectrum);

}  // namespace candela

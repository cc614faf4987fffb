// A pbrt-v4 scene file (SPEC.md section 9) converted to a Candela scene document (SPEC.md
// section 3): the JSON that `candela import` writes and that the JSON loader then builds the
// in-memory scene from, so a .pbrt file and its imported JSON are the same scene by construction.
// Every JSON value remembers the pbrt statement (file and line) that produced it, so the loader's
// errors on the converted scene name the pbrt file and line.
//
// Units, as pbrt-v4 applies them (src/pbrt/lights.cpp, util/spectrum.cpp, paramdict.cpp):
//   - every light spectrum s is divided by its photometric integral sum_{360..830 nm} ybar s
//     before `scale` (for an RGB illuminant by that of the colour space's illuminant only);
//     `power` (point: 4 pi; spot: 2 pi (1 - cos start + (cos start - cos end) / 2); goniometric:
//     4 pi x the image's mean pixel; area: pi A, twice for twosided, per pbrt shape, i.e. per
//     triangle of a mesh) and `illuminance` (distant: E; infinite: E / pi; image infinite:
//     E / k_e with pbrt's own pixel sum k_e, see pbrt_convert_lights.cpp) then fix the amount;
//     an image infinite light becomes an "environment" light (equal_area, the light transform
//     as its matrix);
//   - Candela's absolute units for the result: pbrt-v4 calls int ybar L dl = 1 "1 nit" (its
//     comment in lights.cpp) and its `power` and `illuminance` lumens and lux, so that integral is
//     taken as luminance in cd/m2 (intensity in cd, illuminance in lx): every imported light gets a
//     photometric amount, and a pbrt-v4 film value Y (sensor cie1931, iso 100, exposure 1) is
//     Candela's luminance in cd/m2. Spectral radiance in W/m2/sr/nm is then L_pbrt / 683.002.
//   - RGB: reflectances ({"rgb": ...}, Candela's Jakob-Hanika fit, as RGBAlbedoSpectrum);
//     unbounded values (2 m S(rgb / 2m), m = max component, as RGBUnboundedSpectrum) and
//     illuminants (the same times the colour space's illuminant, D65 for sRGB, as
//     RGBIlluminantSpectrum) tabulated at 5 nm over 360-830 nm.
//   - roughness: alpha = sqrt(roughness) when "remaproughness" is true (the default), as
//     TrowbridgeReitzDistribution::RoughnessToAlpha.
// Anything Candela cannot represent is reported once per kind with its file and line (warnings)
// and skipped; with `strict` it is an InputError instead. Malformed input (syntax, wrong
// parameter types, missing files, unknown named spectra, unreadable textures) is always an
// InputError "<file>:<line>: ...".
#pragma once

#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "scene_io/json_document.h"

namespace candela {

struct PbrtImportOptions {
    bool strict = false;
    // Folder that file paths in the JSON are relative to (meshes, textures); empty: the pbrt
    // file's own folder.
    std::string paths_relative_to;
    // Stem of the output pictures (a spectral Film names its EXR); empty: the pbrt file's stem.
    std::string output_stem;
};

struct PbrtImport {
    nlohmann::json scene;                             // "format": "candela/1"
    std::map<std::string, JsonSourceLine> locations;  // JSON pointer -> pbrt statement
    std::vector<std::string> warnings;                // "<file>:<line>: ... (skipped)"
    std::string source;                               // the main pbrt file

    JsonDocument document() const { return JsonDocument::fromValue(scene, source, locations); }
};

PbrtImport importPbrtFile(const std::string& path, const PbrtImportOptions& options = {});
// From text (tests): `source` names it; relative paths resolve against `dir`.
PbrtImport importPbrtText(const std::string& text, const std::string& source,
                          const std::string& dir, const PbrtImportOptions& options = {});

bool isPbrtScenePath(const std::string& path);  // ends in .pbrt (any case)

}  // namespace candela

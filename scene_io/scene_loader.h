// Reads a scene file (SPEC.md section 3) into a ready-to-render Scene plus the camera, sensors
// and outputs it asks for. Every key is checked; unknown keys, wrong types and out-of-range
// physics are InputErrors "<file>:<line>: <key.path>: <message>". Paths are relative to the
// scene file.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "scene_io/scene_spectra.h"
#include "transport/camera.h"
#include "transport/path_tracer.h"
#include "transport/sampler.h"
#include "transport/scene.h"
#include "transport/sensor.h"

namespace candela {

// The most samples per pixel and per sensor point render.spp and --spp take (2^24; a sensor's own
// "spp" key takes up to 2^26).
inline constexpr int kMaxSamplesPerPoint = 1 << 24;
// The most spectral bins outputs.spectral_bin_nm may ask for (0.047 nm over 360-830 nm).
inline constexpr int kMaxSpectralBins = 10000;

struct CameraSpec {
    Vec3 from{0, 0, 0}, to{0, 0, -1}, up{0, 1, 0};
    double fov_deg = 40;
    int width = 256, height = 256;
};

struct OutputSpec {
    std::string exr;  // resolved path, or empty
    std::string png;
    std::string sensors;
    std::string falsecolor;  // false-colour luminance PNG (Candela extension)
    // Where each was named ("scene.json:12: outputs.png", or the defaults' "scene.json:
    // outputs.exr (default)"), and each sensor's luxmap (indexed as LoadedScene::sensors, empty
    // for none), for messages about the files themselves: a missing folder, two keys naming one
    // file (render's checks, app/output_targets.h).
    std::string exr_at, png_at, sensors_at, falsecolor_at;
    std::vector<std::string> luxmap_at;
    double spectral_bin_nm = 10.0;
    // Exposure of the PNG before the OCIO view, in EV (Candela extension); NaN means "auto"
    // (log-average luminance to 18% grey). Default 0, as `candela convert --to rgb`.
    double png_exposure_EV = 0.0;
};

// render.light_sampling: PathSettings' rule, or solid angle at every vertex.
enum class LightSamplingRule { Auto, SolidAngle };

struct LoadedScene {
    std::string path;
    SpectralSettings spectral;
    int spp = 64;  // in [1, kMaxSamplesPerPoint]
    // Default 64 bounces (Russian roulette ends most paths far earlier): a closed room of
    // albedo 0.8 then loses < 1e-6 of its interreflected light. SPEC.md's example sets 16.
    int max_depth = 64;
    uint64_t seed = 0;
    SamplerKind sampler = SamplerKind::Sobol;  // "render": {"sampler": ...}
    // "render": {"light_sampling": "auto" | "solid_angle"}: PathSettings' rule (Product before
    // two diffuse bounces, Economical behind), or solid angle at every vertex (pathSettings below
    // sets PathSettings' two fields from it).
    LightSamplingRule light_sampling = LightSamplingRule::Auto;
    std::optional<CameraSpec> camera;
    std::vector<SensorSpec> sensors;
    OutputSpec outputs;
    std::unique_ptr<Scene> scene;
    // Luminous flux (lm) and radiant power (W) of every light as written, for reports.
    std::vector<std::string> light_names;
    // Warnings while loading (unsupported properties of mesh-file materials, ...), each once;
    // also printed on stderr as "candela: warning: ...".
    std::vector<std::string> warnings;
};

// The scene file's name of a light sampling rule (render.light_sampling).
inline const char* lightSamplingName(LightSamplingRule rule) {
    return rule == LightSamplingRule::SolidAngle ? "solid_angle" : "auto";
}

// pbrt-v4 files (scene_io/pbrt_scene.h): whether unsupported statements and parameters are
// errors rather than warnings for loads that do not say (the CLI's --strict on render, measure
// and compare sets it).
void setPbrtStrictByDefault(bool strict);
bool pbrtStrictByDefault();

struct LoadOptions {
    const SpectrumOverride* override_spectrum = nullptr;  // `candela compare`
    // pbrt-v4 files: unsupported input is an InputError instead of a warning.
    bool strict = pbrtStrictByDefault();
    // pbrt-v4 files: where the warnings go (once per kind, "<file>:<line>: ..."); null: stderr.
    std::vector<std::string>* warnings = nullptr;
};

// A path ending in .pbrt is a pbrt-v4 scene, converted by importPbrtFile (pbrt_scene.h) and
// loaded from that JSON; errors then name the pbrt file and line.
LoadedScene loadScene(const std::string& path, const LoadOptions& options = {});
// The path tracer's settings as the scene's "render" block gives them (max_depth, sampler,
// light_sampling), the rest at their defaults: what every run of the scene uses.
PathSettings pathSettings(const LoadedScene& s);
// From text (tests); `source` names it in messages and `dir` resolves relative paths.
LoadedScene loadSceneFromText(const std::string& text, const std::string& source,
                              const std::string& dir, const LoadOptions& options = {});
// From a document already built (a converted pbrt-v4 scene: JsonDocument::fromValue).
class JsonDocument;
LoadedScene loadSceneFromDocument(const JsonDocument& doc, const std::string& dir,
                                  const LoadOptions& options = {});

}  // namespace candela

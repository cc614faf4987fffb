// What `render`, `measure` and `compare` share: loading a scene with the command-line overrides
// (--spp, --seed, --threads) and evaluating its sensors.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "scene_io/scene_loader.h"
#include "picture_io/film_image.h"
#include "picture_io/spectral_image.h"
#include "transport/renderer.h"
#include "transport/sensor.h"

namespace candela {

struct RunOverrides {
    std::optional<int> spp;
    std::optional<uint64_t> seed;
    int threads = 0;
    bool quiet = false;
};

// CLI11 options shared by the commands (adds --spp, --seed, --threads).
void validateOverrides(const RunOverrides& o);

int effectiveSpp(const LoadedScene& s, const RunOverrides& o);
uint64_t effectiveSeed(const LoadedScene& s, const RunOverrides& o);

// Shows a progress bar on stderr when it is a terminal and not o.quiet.
std::vector<SensorResult> runSensors(const LoadedScene& s, const RunOverrides& o,
                                     RenderStats* stats);

// The EXR header facts of a render of `spp` samples per pixel (film_image.h).
FilmMetadata filmMetadata(const LoadedScene& s, const RunOverrides& o, int spp);

// Renders the scene's camera (which must exist) into the EXR image of SPEC.md section 4.
SpectralImage renderImage(const LoadedScene& s, const RunOverrides& o, RenderStats* stats,
                          const ProgressCallback& progress = {});

}  // namespace candela

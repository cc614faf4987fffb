#include "app/scene_run.h"

#include <utility>

#include "app/progress.h"
#include "picture_io/film_image.h"
#include "spectral/error.h"

namespace candela {

void validateOverrides(const RunOverrides& o) {
    if (o.spp && *o.spp < 1) throw InputError("--spp must be at least 1");
    if (o.threads < 0) throw InputError("--threads must not be negative");
}

int effectiveSpp(const LoadedScene& s, const RunOverrides& o) { return o.spp ? *o.spp : s.spp; }
uint64_t effectiveSeed(const LoadedScene& s, const RunOverrides& o) {
    return o.seed ? *o.seed : s.seed;
}

std::vector<SensorResult> runSensors(const LoadedScene& s, const RunOverrides& o,
                                     RenderStats* stats) {
    SensorSettings settings;
    settings.path = pathSettings(s);
    settings.spp = effectiveSpp(s, o);
    settings.spp_overrides_sensors = o.spp.has_value();
    settings.seed = effectiveSeed(s, o);
    settings.threads = o.threads;
    settings.bin_nm = s.outputs.spectral_bin_nm;
    ProgressBar bar("sensors  ", o.quiet);
    return evaluateSensors(*s.scene, s.sensors, settings, stats,
                           [&](uint64_t done, uint64_t total) { bar.update(done, total); });
}

FilmMetadata filmMetadata(const LoadedScene& s, const RunOverrides& o, int spp) {
    FilmMetadata meta;
    meta.spp = spp;
    meta.spp_requested = effectiveSpp(s, o);
    meta.seed = effectiveSeed(s, o);
    meta.min_nm = s.spectral.min_nm;
    meta.max_nm = s.spectral.max_nm;
    meta.max_depth = s.max_depth;
    meta.wavelengths_per_sample = s.spectral.wavelengths_per_sample;
    meta.sampler = s.sampler == SamplerKind::Sobol ? "sobol" : "independent";
    meta.light_sampling = lightSamplingName(s.light_sampling);
    return meta;
}

SpectralImage renderImage(const LoadedScene& s, const RunOverrides& o, RenderStats* stats,
                          const ProgressCallback& progress) {
    const CameraSpec& c = *s.camera;
    const PerspectiveCamera camera(c.from, c.to, c.up, c.fov_deg, c.width, c.height);
    const SpectralEstimator estimator(s.spectral.min_nm, s.spectral.max_nm,
                                      s.outputs.spectral_bin_nm);
    Film film(c.width, c.height, estimator);
    const int spp = effectiveSpp(s, o);
    const uint64_t seed = effectiveSeed(s, o);
    const RenderStats r =
        renderCamera(*s.scene, camera, pathSettings(s), spp, seed, o.threads, film, progress);
    if (stats) stats->seconds += r.seconds, stats->rays += r.rays, stats->samples += r.samples;
    const FilmMetadata meta = filmMetadata(s, o, spp);
    return filmToImage(std::move(film), meta);
}

}  // namespace candela

// Runs a scene's camera and sensors in progressive passes (transport/pass_plan.h, SPEC.md
// section 8): --time-limit, --checkpoint/--checkpoint-every/--resume, SIGINT/SIGTERM, and the
// split over MPI ranks (app/mpi_world.h: tile t and sensor point j belong to rank t mod N and
// j mod N; rank 0 gathers). Every way of cutting the work gives the same sums in the same order,
// so the result is bit for bit that of one uninterrupted process with the same seed.
#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "app/scene_run.h"
#include "transport/film.h"
#include "transport/renderer.h"
#include "transport/sensor.h"

namespace CLI {
class App;
}

namespace candela {

struct ProgressiveOptions {
    std::optional<double> time_limit_s;  // stop after the last whole pass that fits
    std::string checkpoint;              // write checkpoints here (empty: none)
    double checkpoint_every_s = 300;
    std::string resume;                  // go on from this checkpoint (empty: start afresh)
};

struct ProgressiveResult {
    // On rank 0 only (other ranks get neither).
    std::optional<Film> film;
    std::vector<SensorResult> sensors;
    int camera_spp = 0;     // samples per pixel reached
    int pass = 0, passes = 0;
    int stop_signal = 0;    // SIGINT or SIGTERM if one ended the run early
    bool time_limited = false;
    double stopped_at_s = 0;  // seconds since the process started, when the run stopped
    RenderStats stats;      // this rank's work (rays, samples, seconds of passes)
    double communication_s = 0;
};

// Checks the options (InputError for a time limit or interval <= 0) before any work. The
// checkpoint file is an output: render and measure check it with checkOutputTargets.
void validateProgressiveOptions(const ProgressiveOptions& options);

// camera: render the camera (the scene must have one); sensors: evaluate the sensors.
ProgressiveResult runProgressive(const LoadedScene& scene, const RunOverrides& run,
                                 const ProgressiveOptions& options, bool camera, bool sensors,
                                 bool quiet);

// Why the run ended early, as the outputs' stoppedEarly says it: "SIGINT", "SIGTERM", "SIGUSR1",
// "time limit", or "" for a finished run.
std::string stopReason(const ProgressiveResult& run);

// --time-limit, --checkpoint, --checkpoint-every, --resume on a sub-command.
void addProgressiveOptions(CLI::App* sub, ProgressiveOptions& options);

// The sensor JSON (SPEC.md section 5) of a run that reached `pass` of `passes`: "spp" is the
// samples reached; an early stop adds "spp_requested" and "stopped_early" (the reason). "run"
// (a Candela extension) records what else decides the numbers, as the EXR header does: seed,
// sampler, light sampling, maximum depth, wavelengths per sample and range.
nlohmann::json partialSensorsJson(const std::vector<SensorResult>& results, int spp, int pass,
                                  int passes, const std::string& stopped, const FilmMetadata& meta);

// The process's start, for --time-limit (set by runCandela; the limit counts from there).
void markProcessStart();

}  // namespace candela

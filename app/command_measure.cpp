// `candela measure SCENE.json [--spp N] [--seed N] [--threads N]`: evaluates only the sensors and
// prints the sensor JSON document (SPEC.md section 5) on stdout.
#include <CLI/CLI.hpp>
#include <csignal>
#include <iostream>
#include <memory>

#include "app/commands.h"
#include "app/memory_estimate.h"
#include "app/mpi_world.h"
#include "app/output_targets.h"
#include "app/progressive_run.h"
#include "app/scene_run.h"
#include "app/signals.h"
#include "picture_io/sensor_json.h"
#include "spectral/error.h"

namespace candela {
namespace {

struct MeasureCommand {
    std::string scene;
    RunOverrides run;
    ProgressiveOptions progressive;
};

int runMeasure(const MeasureCommand& cmd) {
    validateOverrides(cmd.run);
    const LoadedScene scene = loadScene(cmd.scene);
    if (scene.sensors.empty())
        throw InputError(cmd.scene + ": sensors: the scene has no sensors to measure");
    const int spp = effectiveSpp(scene, cmd.run);
    checkRunMemory(scene, cmd.scene, spp, nullptr);  // before any work, as render
    // The checkpoint, checked as render checks its outputs (rank 0 writes it).
    if (MpiWorld::isRoot() && !cmd.progressive.checkpoint.empty())
        checkOutputTargets({{cmd.progressive.checkpoint, "--checkpoint"}});
    validateProgressiveOptions(cmd.progressive);
    ProgressiveResult run =
        runProgressive(scene, cmd.run, cmd.progressive, false, true, cmd.run.quiet);
    if (!MpiWorld::isRoot()) return 0;  // rank 0 prints
    const std::string stopped = stopReason(run);
    std::cout << partialSensorsJson(run.sensors, spp, run.pass, run.passes, stopped,
                                    filmMetadata(scene, cmd.run, spp))
                     .dump(1)
              << "\n";
    return run.stop_signal ? exitCodeForSignal(run.stop_signal) : 0;
}

}  // namespace

void addRunOptions(CLI::App* sub, RunOverrides& run) {
    sub->add_option("--spp", run.spp,
                    "Samples per pixel and per sensor point (overrides render.spp)")
        ->check(integerIn(1, kMaxSamplesPerPoint), "SPP in [1, 16777216]");
    sub->add_option("--seed", run.seed, "Random seed, 0 to 2147483647 (overrides render.seed)")
        ->check(CLI::Range(0LL, 2147483647LL));
    sub->add_option("--threads", run.threads, "Worker threads (0: all cores)")
        ->check(integerIn(0, kMaxThreads), "THREADS in [0, 1024]");
}

CommandRunner registerMeasureCommand(CLI::App& app) {
    auto cmd = std::make_shared<MeasureCommand>();
    auto* sub = app.add_subcommand(
        "measure", "Evaluate the scene's sensors and print the sensor JSON on stdout");
    sub->add_option("SCENE", cmd->scene, "Scene file (JSON)")->required();
    addRunOptions(sub, cmd->run);
    addProgressiveOptions(sub, cmd->progressive);
    sub->add_flag("--quiet", cmd->run.quiet, "No progress bar");
    return [cmd] { return runMeasure(*cmd); };
}

}  // namespace candela

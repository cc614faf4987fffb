// `candela render SCENE.json [-o OUT.exr] [--spp N] [--seed N] [--threads N] [--quiet]`
// (SPEC.md section 2): renders the camera and all sensors, then writes the outputs the scene
// names (section 4 EXR, the OCIO PNG, the false-colour luminance map, the sensor JSON). Every
// result is computed before any file is written, and each file is written atomically.
#include <CLI/CLI.hpp>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "app/commands.h"
#include "app/memory_estimate.h"
#include "app/mpi_world.h"
#include "app/output_targets.h"
#include "app/progress.h"
#include "app/progressive_run.h"
#include "app/scene_run.h"
#include "app/signals.h"
#include "picture_io/atomic_file.h"
#include "picture_io/display_picture.h"
#include "picture_io/falsecolor.h"
#include "picture_io/film_image.h"
#include "picture_io/lux_map.h"
#include "picture_io/png_writer.h"
#include "picture_io/sensor_json.h"
#include "picture_io/spectral_exr.h"
#include "spectral/error.h"
#include "transport/spectral_estimator.h"

namespace candela {
namespace {

struct RenderCommand {
    std::string scene;
    std::string exr;  // -o
    RunOverrides run;
    ProgressiveOptions progressive;
};

void writeText(const std::string& path, const std::string& text) {
    AtomicFile out(path);
    {
        std::ofstream f(out.tempPath());
        f << text;
        if (!f) throw IoError(path + ": cannot write");
    }
    out.commit();
}

// The files this render writes: the camera's only with a camera, the sensor JSON only with
// sensors, a lux map per grid sensor that names one, and the checkpoint if asked for (an output
// named like it would replace it at the end of the run).
std::vector<OutputTarget> outputTargets(const LoadedScene& s, bool exr_from_option,
                                        const std::string& checkpoint) {
    std::vector<OutputTarget> t;
    if (!checkpoint.empty()) t.push_back({checkpoint, "--checkpoint"});
    const OutputSpec& o = s.outputs;
    if (s.camera) {
        if (!o.exr.empty()) t.push_back({o.exr, exr_from_option ? "-o" : o.exr_at, ".exr"});
        if (!o.png.empty()) t.push_back({o.png, o.png_at, ".png"});
        if (!o.falsecolor.empty()) t.push_back({o.falsecolor, o.falsecolor_at, ".png"});
    }
    if (!s.sensors.empty() && !o.sensors.empty()) t.push_back({o.sensors, o.sensors_at});
    for (size_t i = 0; i < s.sensors.size(); ++i)
        if (!s.sensors[i].luxmap.empty())
            t.push_back(
                {s.sensors[i].luxmap, i < o.luxmap_at.size() ? o.luxmap_at[i] : "", ".png"});
    return t;
}

int runRender(const RenderCommand& cmd) {
    validateOverrides(cmd.run);
    LoadedScene scene = loadScene(cmd.scene);
    if (!cmd.exr.empty()) scene.outputs.exr = cmd.exr;
    if (!scene.camera && scene.sensors.empty())
        throw InputError(cmd.scene +
                         ": the scene has neither a camera nor sensors: nothing to render");
    // -o asks for the camera's EXR: without a camera it used to be ignored in silence.
    if (!cmd.exr.empty() && !scene.camera)
        throw InputError("-o " + cmd.exr + ": " + cmd.scene +
                         " has no camera, so there is no EXR to write (its sensors go to "
                         "outputs.sensors)");
    const int spp = effectiveSpp(scene, cmd.run);

    // Fail before a long render, not after it, if an output cannot be written.
    // (Bad input, exit 2: a lux map named like the EXR used to replace it.)
    // Rank 0 alone writes, so only its folders matter (a failure reaches the other ranks).
    if (MpiWorld::isRoot())
        checkOutputTargets(outputTargets(scene, !cmd.exr.empty(), cmd.progressive.checkpoint));
    SpectralExrWriteOptions exr_options;
    exr_options.threads = cmd.run.threads;
    checkRunMemory(scene, cmd.scene, spp, &exr_options);

    validateProgressiveOptions(cmd.progressive);
    ProgressiveResult run = runProgressive(scene, cmd.run, cmd.progressive, scene.camera.has_value(),
                                           !scene.sensors.empty(), cmd.run.quiet);
    if (!MpiWorld::isRoot()) return 0;  // rank 0 writes every output
    const RenderStats& stats = run.stats;
    std::vector<SensorResult>& sensors = run.sensors;
    const std::string stopped = stopReason(run);

    std::optional<SpectralImage> image;
    std::optional<Rgb8Image> picture, falsecolor;
    if (run.film) {
        FilmMetadata meta = filmMetadata(scene, cmd.run, run.camera_spp);
        meta.stopped = stopped;
        image = filmToImage(std::move(*run.film), meta);
        if (!scene.outputs.png.empty()) {
            const double ev = std::isnan(scene.outputs.png_exposure_EV)
                                  ? autoExposure_EV(image->findPlane("Y")->values)
                                  : scene.outputs.png_exposure_EV;
            picture = displayPicture(*image, ev);
        }
        if (!scene.outputs.falsecolor.empty()) {
            FalseColorOptions fo;
            fo.unit = "cd/m2";
            falsecolor = renderFalseColor(image->findPlane("luminance")->values, image->width(),
                                          image->height(), fo);
        }
    }

    std::vector<std::pair<std::string, Rgb8Image>> luxmaps;
    for (const SensorResult& r : sensors) {
        if (r.spec.luxmap.empty()) continue;
        GridValues g{r.spec.name, r.spec.grid->nu, r.spec.grid->nv, r.photometric};
        FalseColorOptions fo;
        fo.unit = "lx";
        fo.scale = FalseColorScale::Linear;  // uniformity reads best on a linear scale from 0
        luxmaps.emplace_back(r.spec.luxmap, renderLuxMap(g, fo));
    }

    // All results exist; now the files, each atomically.
    std::vector<std::string> written;
    if (image && !scene.outputs.exr.empty())
        writeSpectralExr(scene.outputs.exr, *image, exr_options),
            written.push_back(scene.outputs.exr);
    if (picture) writePng(scene.outputs.png, *picture), written.push_back(scene.outputs.png);
    if (falsecolor)
        writePng(scene.outputs.falsecolor, *falsecolor),
            written.push_back(scene.outputs.falsecolor);
    if (!sensors.empty() && !scene.outputs.sensors.empty()) {
        writeText(scene.outputs.sensors,
                  partialSensorsJson(sensors, spp, run.pass, run.passes, stopped,
                                     filmMetadata(scene, cmd.run, spp))
                          .dump(1) +
                      "\n");
        written.push_back(scene.outputs.sensors);
    }
    for (const auto& [path, png] : luxmaps) writePng(path, png), written.push_back(path);
    for (const auto& w : written) std::cout << "wrote " << w << "\n";
    char summary[256];
    std::snprintf(summary, sizeof summary, "spp %d, %.2f s, %.3g rays/s (%llu rays, %llu samples)",
                  run.film ? run.camera_spp : spp, stats.seconds, stats.seconds > 0 ? stats.rays / stats.seconds : 0.0,
                  static_cast<unsigned long long>(stats.rays),
                  static_cast<unsigned long long>(stats.samples));
    if (!stopped.empty())
        std::cout << "stopped early (" << stopped << ") after pass " << run.pass << " of "
                  << run.passes << ", " << run.stopped_at_s << " s after the start\n";
    if (MpiWorld::size() > 1)
        std::cout << "ranks " << MpiWorld::size() << ", rank 0 communicated "
                  << run.communication_s << " s\n";
    std::cout << summary << std::endl;
    return run.stop_signal ? exitCodeForSignal(run.stop_signal) : 0;
}

}  // namespace

CommandRunner registerRenderCommand(CLI::App& app) {
    auto cmd = std::make_shared<RenderCommand>();
    auto* sub = app.add_subcommand("render",
                                   "Render the camera and all sensors; write the scene's outputs");
    sub->add_option("SCENE", cmd->scene, "Scene file (JSON)")->required();
    sub->add_option("-o,--output", cmd->exr, "Spectral EXR to write (overrides outputs.exr)");
    addRunOptions(sub, cmd->run);
    addProgressiveOptions(sub, cmd->progressive);
    sub->add_flag("--quiet", cmd->run.quiet, "No progress bar");
    return [cmd] { return runRender(*cmd); };
}

}  // namespace candela

// Rendering speed on the shipped Cornell box (data/scenes/cornell.json), and the speed of Embree
// alone on the very same rays (trace only, no shading), so their ratio shows what the rest of
// the renderer costs. Figures are ratios measured in one run; never asserted anywhere.
//
//   build/bench/bench_render [scene.json] [--spp N] [--threads N] [--repeat N]
//                            [--sampler sobol|independent] [--render-only] [--variance K]
//
// Each repeat renders on all threads (or --threads), on one thread, then once more on one thread
// recording every ray, and replays the recorded rays through Embree alone. It prints the ratio of
// the renderer's rays per second to Embree's on one thread, and the speed-up of all threads over
// one (samples per second), both from the same repeat. On a machine shared with other work, take
// the best of a few repeats. --render-only renders (on --threads) and nothing else, for profiling:
//   perf record -g build/bench/bench_render --render-only --threads 1 --repeat 3
// --variance K renders K times on one thread with seeds 1..K and reports the noise of the
// luminance image, sum over pixels of the variance over the seeds / sum of the squared means,
// with the CPU time per render: their product's inverse is the efficiency to compare two
// sampling strategies by (equal noise in less time).
#include <tbb/info.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "bench_args.h"
#include "bench_clock.h"
#include "scene_io/scene_loader.h"
#include "transport/renderer.h"

using namespace candela;
using Clock = std::chrono::steady_clock;

using bench::processCpu_s;
// A one-thread render runs on the calling thread alone (TBB's limit of 1 leaves the workers
// asleep), so its CPU time is this thread's.
using bench::threadCpu_s;

int main(int argc, char** argv) {
    std::string path = CANDELA_DATA_DIR "/scenes/cornell.json";
    int spp = 16, threads = 0, repeat = 1, variance_renders = 0;
    bool render_only = false;
    SamplerKind sampler = SamplerKind::Sobol;
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        if (a == "--spp") {
            spp = bench::intArg(a, bench::valueOf(argc, argv, i));
        } else if (a == "--threads") {
            threads = bench::intArg(a, bench::valueOf(argc, argv, i), 0);
        } else if (a == "--repeat") {
            repeat = bench::intArg(a, bench::valueOf(argc, argv, i));
        } else if (a == "--sampler") {
            const std::string v = bench::valueOf(argc, argv, i);
            if (v != "sobol" && v != "independent")
                bench::badArgument(a, "'" + v + "' is neither sobol nor independent");
            sampler = v == "independent" ? SamplerKind::Independent : SamplerKind::Sobol;
        } else if (a == "--variance") {
            variance_renders = bench::intArg(a, bench::valueOf(argc, argv, i), 2);
        } else if (a == "--render-only") {
            render_only = true;
        } else if (a.rfind("--", 0) == 0) {
            bench::badArgument(a, "unknown option (see the usage at the top of bench_render.cpp)");
        } else {
            path = a;
        }
    }
    const LoadedScene s = loadScene(path);
    if (!s.camera) {
        std::fprintf(stderr, "%s has no camera\n", path.c_str());
        return 1;
    }
    const CameraSpec& c = *s.camera;
    const PerspectiveCamera camera(c.from, c.to, c.up, c.fov_deg, c.width, c.height);
    const SpectralEstimator estimator(s.spectral.min_nm, s.spectral.max_nm,
                                      s.outputs.spectral_bin_nm);
    PathSettings path_settings = pathSettings(s);
    path_settings.sampler = sampler;  // --sampler, sobol by default whatever the scene says
    const int all_threads = threads > 0 ? threads : tbb::info::default_concurrency();

    if (variance_renders > 0) {
        const size_t pixels = static_cast<size_t>(c.width) * c.height;
        std::vector<double> sum(pixels, 0.0), sum2(pixels, 0.0);
        double cpu = 0;
        for (int k = 1; k <= variance_renders; ++k) {
            Film film(c.width, c.height, estimator);
            const double cpu0 = threadCpu_s();
            renderCamera(*s.scene, camera, path_settings, spp, k, 1, film);
            cpu += threadCpu_s() - cpu0;
            for (int y = 0; y < c.height; ++y)
                for (int x = 0; x < c.width; ++x) {
                    const double v = film.totals(x, y)[SpectralEstimator::kPhotometric];
                    sum[y * c.width + x] += v;
                    sum2[y * c.width + x] += v * v;
                }
        }
        const double n = variance_renders;
        double var = 0, mean2 = 0;
        for (size_t i = 0; i < pixels; ++i) {
            const double m = sum[i] / n;
            var += std::max(0.0, (sum2[i] - n * m * m) / (n - 1));
            mean2 += m * m;
        }
        const double rel = var / mean2, t = cpu / n;
        std::printf(
            "variance    %d renders of %d spp: relative variance %.4g, cpu %.3f s per "
            "render, efficiency 1 / (variance time) = %.4g\n",
            variance_renders, spp, rel, t, 1.0 / (rel * t));
        return 0;
    }

    // The fastest of the repeats of each measurement (the one least disturbed by other programs).
    double best_full = 1e300, best_one = 1e300, best_trace = 1e300;
    double best_one_cpu = 1e300, best_trace_cpu = 1e300;
    for (int r = 0; r < repeat; ++r) {
        // 1. Full renderer, all threads (or --threads).
        Film film(c.width, c.height, estimator);
        double cpu0 = processCpu_s();
        const RenderStats full =
            renderCamera(*s.scene, camera, path_settings, spp, 0, threads, film);
        const double full_cpu = processCpu_s() - cpu0;
        std::printf(
            "render %dT   %dx%d, %d spp: %.3f s (cpu %.3f s), %.3g samples/s, %.3g rays/s\n",
            all_threads, c.width, c.height, spp, full.seconds, full_cpu,
            full.samples / full.seconds, full.rays / full.seconds);
        best_full = std::min(best_full, full.seconds);
        if (render_only) continue;

        // 2. One thread, timed without recording; then the same render again (same seed, so the
        //    same rays) recording every ray, and the recorded rays replayed through Embree alone.
        Film film1(c.width, c.height, estimator);
        cpu0 = threadCpu_s();
        const RenderStats one = renderCamera(*s.scene, camera, path_settings, spp, 0, 1, film1);
        const double one_cpu = threadCpu_s() - cpu0;
        PathTracer::RayLog log;
        PathTracer::setRayLogForThisThread(&log);
        Film film_log(c.width, c.height, estimator);
        renderCamera(*s.scene, camera, path_settings, spp, 0, 1, film_log);
        PathTracer::setRayLogForThisThread(nullptr);
        cpu0 = threadCpu_s();
        const auto t0 = Clock::now();
        size_t hits = 0, blocked = 0;
        SurfaceHit hit;
        for (const Ray& ray : log.closest) hits += s.scene->embree().intersect(ray, &hit);
        for (const Ray& ray : log.shadow) blocked += s.scene->embree().occluded(ray);
        const double trace_s = std::chrono::duration<double>(Clock::now() - t0).count();
        const double trace_cpu = threadCpu_s() - cpu0;
        const double n = static_cast<double>(log.closest.size() + log.shadow.size());
        std::printf(
            "render 1T   %.3f s (cpu %.3f s), %.3g samples/s, %.3g rays/s (%zu closest + "
            "%zu shadow)\n",
            one.seconds, one_cpu, one.samples / one.seconds, n / one.seconds, log.closest.size(),
            log.shadow.size());
        std::printf(
            "embree 1T   %.3f s (cpu %.3f s), %.3g rays/s on the same rays (%zu hits, %zu "
            "blocked)\n",
            trace_s, trace_cpu, n / trace_s, hits, blocked);
        std::printf(
            "ratio       renderer / embree-only rays per second, 1 thread = %.2f "
            "(cpu time: %.2f)\n",
            trace_s / one.seconds, trace_cpu / one_cpu);
        // Wall-clock speed-up; and the CPU time of one thread over that of all threads (1.0 when
        // the threads cost no extra CPU time: the speed-up that would be had on idle cores).
        std::printf(
            "scaling     %d threads / 1 thread samples per second = %.2f "
            "(cpu time 1T / %dT: %.2f)\n",
            all_threads, one.seconds / full.seconds, all_threads, one_cpu / full_cpu);
        best_one = std::min(best_one, one.seconds);
        best_trace = std::min(best_trace, trace_s);
        best_one_cpu = std::min(best_one_cpu, one_cpu);
        best_trace_cpu = std::min(best_trace_cpu, trace_cpu);
    }
    if (repeat > 1 && !render_only) {
        std::printf(
            "best of %d   renderer / embree-only = %.2f (cpu time: %.2f), %d threads / 1 "
            "= %.2f\n",
            repeat, best_trace / best_one, best_trace_cpu / best_one_cpu, all_threads,
            best_one / best_full);
    }
    return 0;
}

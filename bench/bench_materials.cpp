// What the non-diffuse materials cost: the shipped Cornell box (data/scenes/cornell.json, diffuse
// only) against the same box with a smooth N-BK7 glass sphere (dispersive: hero wavelength) and a
// slightly rough gold sphere in place of the tall block and the tiled sphere
// (data/scenes/showcase/cornell_glass_metal.json). Both render in the same run, at the same spp
// and thread count, alternately; each figure is the best of --repeat renders, so another process
// stealing a core now and then does not decide the ratio. Never asserted anywhere. --variant
// takes another box instead, e.g. bench/scenes/cornell_coated.json (every surface coated_diffuse:
// rough, absorbing coats and a smooth clear floor).
//
//   build/bench/bench_materials [--spp N] [--threads N] [--repeat N] [--diffuse A.json]
//                               [--variant B.json]
#include <cstdio>
#include <cstdlib>
#include <string>

#include "app/scene_run.h"
#include "bench_args.h"
#include "scene_io/scene_loader.h"
#include "transport/renderer.h"

using namespace candela;

namespace {

struct Best {
    double samples_per_s = 0, rays_per_s = 0, seconds = 0;
    double rays_per_sample = 0;
};

RenderStats renderOnce(const LoadedScene& s, int spp, int threads) {
    const CameraSpec& c = *s.camera;
    const PerspectiveCamera camera(c.from, c.to, c.up, c.fov_deg, c.width, c.height);
    const SpectralEstimator estimator(s.spectral.min_nm, s.spectral.max_nm,
                                      s.outputs.spectral_bin_nm);
    Film film(c.width, c.height, estimator);
    return renderCamera(*s.scene, camera, pathSettings(s), spp, s.seed, threads, film);
}

void keepBest(Best& b, const RenderStats& r) {
    const double sps = r.samples / r.seconds;
    if (sps > b.samples_per_s) {
        b.samples_per_s = sps;
        b.rays_per_s = r.rays / r.seconds;
        b.seconds = r.seconds;
    }
    b.rays_per_sample = static_cast<double>(r.rays) / static_cast<double>(r.samples);
}

void print(const char* label, const LoadedScene& s, int spp, const Best& b) {
    std::printf("%-9s %dx%d, %d spp: %.3f s, %.3g samples/s, %.3g rays/s, %.2f rays/sample  (%s)\n",
                label, s.camera->width, s.camera->height, spp, b.seconds, b.samples_per_s,
                b.rays_per_s, b.rays_per_sample, s.path.c_str());
}

}  // namespace

int main(int argc, char** argv) {
    std::string diffuse_path = CANDELA_DATA_DIR "/scenes/cornell.json";
    std::string variant_path = CANDELA_DATA_DIR "/scenes/showcase/cornell_glass_metal.json";
    int spp = 16, threads = 0, repeat = 3;
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        if (a == "--spp")
            spp = bench::intArg(a, bench::valueOf(argc, argv, i));
        else if (a == "--threads")
            threads = bench::intArg(a, bench::valueOf(argc, argv, i), 0);
        else if (a == "--repeat")
            repeat = bench::intArg(a, bench::valueOf(argc, argv, i));
        else if (a == "--diffuse")
            diffuse_path = bench::valueOf(argc, argv, i);
        else if (a == "--variant")
            variant_path = bench::valueOf(argc, argv, i);
        else
            bench::badArgument(a,
                               "unknown option (bench_materials [--spp N] [--threads N] "
                               "[--repeat N] [--diffuse A.json] [--variant B.json])");
    }
    const LoadedScene diffuse = loadScene(diffuse_path);
    const LoadedScene variant = loadScene(variant_path);
    for (const LoadedScene* s : {&diffuse, &variant})
        if (!s->camera) {
            std::fprintf(stderr, "%s has no camera\n", s->path.c_str());
            return 1;
        }

    // One untimed warm-up each (first-touch allocations, TBB's thread pool), then alternate.
    renderOnce(diffuse, 1, threads);
    renderOnce(variant, 1, threads);
    Best d, v;
    for (int r = 0; r < repeat; ++r) {
        keepBest(d, renderOnce(diffuse, spp, threads));
        keepBest(v, renderOnce(variant, spp, threads));
    }
    std::printf("best of %d renders each, %s threads\n", repeat,
                threads > 0 ? std::to_string(threads).c_str() : "all");
    print("diffuse", diffuse, spp, d);
    print("variant", variant, spp, v);
    std::printf("ratio     variant / diffuse: samples/s %.2f, rays/s %.2f, rays/sample %.2f\n",
                v.samples_per_s / d.samples_per_s, v.rays_per_s / d.rays_per_s,
                v.rays_per_sample / d.rays_per_sample);
    return 0;
}

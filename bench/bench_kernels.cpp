// The cost of each piece of a path's work on its own, ns per call on one thread, next to the cost
// of Embree's closest-hit and shadow rays, on the shipped Cornell box (data/scenes/cornell.json):
// what the renderer would have to shed to reach issue 9's 0.6 of the Embree-only ray rate. The
// inputs are drawn before timing (points inside the box, directions, wavelengths, random numbers),
// each kernel runs over all of them, and the fastest of --repeat rounds is kept. Never asserted.
//
//   build/bench/bench_kernels [--calls N] [--repeat N]
//
// The kernels run back to back on warm caches, so the figures are lower bounds of their cost
// inside a path, where they share the caches with Embree and each other.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <functional>
#include <string>
#include <vector>

#include "bench_args.h"
#include "geometry/sampling.h"
#include "scene_io/scene_loader.h"
#include "transport/camera_wavelengths.h"
#include "transport/light.h"
#include "transport/rng.h"

using namespace candela;
using Clock = std::chrono::steady_clock;

namespace {

volatile double g_sink = 0;  // keeps the optimiser from dropping the kernels' results

// ns per call of `body(i)` for i in [0, n), the fastest of `repeat` rounds.
double nsPerCall(int n, int repeat, const std::function<double(int)>& body) {
    double best = 1e300;
    for (int r = 0; r < repeat; ++r) {
        double sum = 0;
        const auto t0 = Clock::now();
        for (int i = 0; i < n; ++i) sum += body(i);
        const double s = std::chrono::duration<double>(Clock::now() - t0).count();
        g_sink = g_sink + sum;
        best = std::min(best, s);
    }
    return best / n * 1e9;
}

}  // namespace

int main(int argc, char** argv) {
    int calls = 1 << 20, repeat = 5;
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        if (a == "--calls")
            calls = bench::intArg(a, bench::valueOf(argc, argv, i), 1000);
        else if (a == "--repeat")
            repeat = bench::intArg(a, bench::valueOf(argc, argv, i));
        else
            bench::badArgument(a, "unknown option (bench_kernels [--calls N] [--repeat N])");
    }
    const LoadedScene s = loadScene(CANDELA_DATA_DIR "/scenes/cornell.json");
    const Scene& scene = *s.scene;
    const AreaLight* light = nullptr;
    const Material* white = nullptr;
    for (unsigned id = 0; id < scene.shapeCount(); ++id) {
        if (scene.shape(id).light) light = scene.shape(id).light;
        if (!white && scene.shape(id).material && !scene.shape(id).light)
            white = scene.shape(id).material;
    }
    if (!light || !white) {
        std::fprintf(stderr, "cornell.json: no area light or material found\n");
        return 1;
    }

    // Inputs: points in the box below the light (x, z in [-1, 1], y in [0, 1.9]), unit
    // directions, random numbers, wavelengths as the camera draws them.
    Rng rng(7, 0, 0);
    auto u = [&] { return rng.uniform(); };
    std::vector<Vec3> points(calls), dirs(calls);
    std::vector<Sample2D> us(calls);
    std::vector<SampledWavelengths> wls;
    wls.reserve(calls);
    const CameraWavelengths wavelengths(scene.wavelengthSampler(), SamplerKind::Sobol, 1, 16);
    for (int i = 0; i < calls; ++i) {
        points[i] = {2 * u() - 1, 1.9 * u(), 2 * u() - 1};
        const Vec3 d = sampleUniformSphere(u(), u());
        dirs[i] = d;
        us[i] = {u(), u()};
        Sampler sampler = wavelengths.sampler(i / 16, i % 16);
        wls.push_back(wavelengths.draw(sampler));
    }
    const Vec3 z(0, 0, 1);
    const ShadingPoint at{};

    struct Row {
        const char* what;
        double ns;
    };
    std::vector<Row> rows;
    const Shape& panel = light->shape();
    rows.push_back(
        {"rectangle light, solid angle (spherical rectangle)", nsPerCall(calls, repeat, [&](int i) {
             return panel.sampleSolidAngle(points[i], us[i].u, us[i].v, LightSampling::SolidAngle)
                 .pdf;
         })});
    rows.push_back({"rectangle light, area sample converted to solid angle",
                    nsPerCall(calls, repeat, [&](int i) {
                        return panel.Shape::sampleSolidAngle(points[i], us[i].u, us[i].v).pdf;
                    })});
    rows.push_back(
        {"AreaLight::sample (solid angle, with its emitted radiance)",
         nsPerCall(calls, repeat, [&](int i) {
             return light->sample(points[i], z, wls[i], us[i].u, us[i].v, LightSampling::SolidAngle)
                 .pdf;
         })});
    rows.push_back({"cosine-weighted hemisphere direction", nsPerCall(calls, repeat, [&](int i) {
                        return sampleCosineHemisphere(us[i].u, us[i].v).z;
                    })});
    rows.push_back({"shading frame from a normal", nsPerCall(calls, repeat, [&](int i) {
                        return Frame::fromNormal(dirs[i]).toLocal(dirs[(i + 1) % calls]).z;
                    })});
    rows.push_back({"diffuse eval (4 wavelengths)", nsPerCall(calls, repeat, [&](int i) {
                        const Vec3 wi(dirs[i].x, dirs[i].y, std::abs(dirs[i].z));
                        return white->eval(at, z, wi, wls[i])[0];
                    })});
    rows.push_back({"diffuse sample (4 wavelengths)", nsPerCall(calls, repeat, [&](int i) {
                        return white->sample(at, z, wls[i], 0.5, us[i].u, us[i].v).pdf;
                    })});
    rows.push_back(
        {"sampler: construct, wavelength, 16 dimensions", nsPerCall(calls, repeat, [&](int i) {
             Sampler sampler = wavelengths.sampler(i / 16, i % 16);
             double sum = sampler.wavelengthU();
             for (int d = 0; d < 8; ++d) sum += sampler.get2D().u;
             return sum;
         })});
    rows.push_back({"camera wavelengths drawn (4 lanes)", nsPerCall(calls, repeat, [&](int i) {
                        Sampler sampler = wavelengths.sampler(i / 16, i % 16);
                        return wavelengths.draw(sampler).lambda_nm(0);
                    })});
    SurfaceHit hit;
    rows.push_back({"Embree closest hit, with Candela's double refinement",
                    nsPerCall(calls, repeat, [&](int i) {
                        Ray r;
                        r.origin = points[i];
                        r.direction = dirs[i];
                        return scene.embree().intersect(r, &hit) ? hit.t : 0.0;
                    })});
    rows.push_back({"Embree shadow ray to the light", nsPerCall(calls, repeat, [&](int i) {
                        const ShapeSample ss = panel.sampleArea(us[i].u, us[i].v);
                        Ray r;
                        r.origin = points[i];
                        const Vec3 d = ss.point - points[i];
                        const double len = length(d);
                        r.direction = d / len;
                        r.t_max = len * (1 - 1e-5);
                        return scene.embree().occluded(r) ? 1.0 : 0.0;
                    })});
    std::printf("%d calls each, fastest of %d rounds, one thread\n", calls, repeat);
    for (const Row& r : rows) std::printf("%8.1f ns  %s\n", r.ns, r.what);
    std::printf(
        "For 0.6 of the Embree-only ray rate, all the rest of a path may cost at most 2/3 of "
        "Embree's time per ray (closest and shadow rays, about 1.6 per vertex on this box).\n");
    return 0;
}

// The cost of each piece of a path's work on its own, ns per call on one thread, next to the cost
// of Embree's closest-hit and shadow rays, on the shipped Cornell box (data/scenes/cornell.json):
// what the renderer would have to shed to reach issue 9's 0.6 of the Embree-only ray rate. The
// inputs are drawn before timing (points inside the box, directions, wavelengths, random numbers),
// each kernel runs over all of them, and the fastest of --repeat rounds is kept. Never asserted.
//
//   build/bench/bench_kernels [--calls N] [--repeat N]
//
// The kernels run back to back on warm caches: inside a path, where they share the caches with
// Embree and each other, they cost at least as much. The Embree rows trace rays from random points
// of the box (about 7% inside the block or the sphere), not a path's rays: they are 10-35% above
// bench_render's replay average of all a render's rays.
#include <algorithm>
#include <cstdio>
#include <string>
#include <vector>

#include "bench_args.h"
#include "bench_clock.h"
#include "geometry/embree_scene.h"
#include "geometry/sampling.h"
#include "geometry/spherical_rectangle.h"
#include "scene_io/scene_loader.h"
#include "transport/camera_wavelengths.h"
#include "transport/light.h"
#include "transport/rng.h"

using namespace candela;

namespace {

volatile double g_sink = 0;  // keeps the optimiser from dropping the kernels' results

// ns per call of `body(i)` for i in [0, n), the fastest of `repeat` rounds. Every kernel's whole
// result goes into the sum, so the optimiser cannot drop part of the work.
template <class Body>
double nsPerCall(int n, int repeat, const Body& body) {
    double best = 1e300;
    for (int r = 0; r < repeat; ++r) {
        double sum = 0;
        const double t0 = bench::threadCpu_s();
        for (int i = 0; i < n; ++i) sum += body(i);
        const double s = bench::threadCpu_s() - t0;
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
    std::vector<int> next(calls);
    std::vector<Sample2D> us(calls);
    std::vector<SampledWavelengths> wls;
    wls.reserve(calls);
    const CameraWavelengths wavelengths(scene.wavelengthSampler(), SamplerKind::Sobol, 1, 16);
    for (int i = 0; i < calls; ++i) {
        points[i] = {2 * u() - 1, 1.9 * u(), 2 * u() - 1};
        const Vec3 d = sampleUniformSphere(u(), u());
        dirs[i] = d;
        us[i] = {u(), u()};
        next[i] = (i + 1) % calls;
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
    auto add = [&](const char* what, int n, auto body) {
        rows.push_back({what, nsPerCall(n, repeat, body)});
    };
    add("rectangle light, solid angle (spherical rectangle)", calls, [&](int i) {
        return panel.sampleSolidAngle(points[i], z, us[i].u, us[i].v, LightSampling::SolidAngle)
            .pdf;
    });
    // The spherical rectangle's two halves, built as Rectangle::sampleSolidAngle builds it.
    const Vec3 corner = panel.sampleArea(0, 0).point;
    const Vec3 edge_u = panel.sampleArea(1, 0).point - corner,
               edge_v = panel.sampleArea(0, 1).point - corner;
    const double len_u = length(edge_u), len_v = length(edge_v);
    add("  of which: the spherical rectangle's constructor (Omega)", calls, [&](int i) {
        return SphericalRectangle(points[i], corner, edge_u / len_u, len_u, edge_v / len_v, len_v)
            .solidAngle_sr();
    });
    std::vector<SphericalRectangle> spherical;
    spherical.reserve(calls);
    for (int i = 0; i < calls; ++i)
        spherical.emplace_back(points[i], corner, edge_u / len_u, len_u, edge_v / len_v, len_v);
    add("  of which: its sample", calls, [&](int i) {
        double s = 0, t = 0;
        spherical[i].sample(us[i].u, us[i].v, &s, &t);
        return s + t;
    });
    add("rectangle light, area sample converted to solid angle", calls, [&](int i) {
        return panel
            .Shape::sampleSolidAngle(points[i], z, us[i].u, us[i].v, LightSampling::Economical)
            .pdf;
    });
    add("AreaLight::sample in solid angle, with its emitted radiance", calls, [&](int i) {
        const LightSample ls =
            light->sample(points[i], z, wls[i], us[i].u, us[i].v, LightSampling::SolidAngle);
        return ls.pdf + ls.radiance[0];
    });
    // Points where LightSampling::Economical samples the panel by area: its half-diagonal R below
    // half their distance h from its plane (rectangle.cpp).
    const double half_diagonal_m = 0.5 * length(edge_u + edge_v);
    const Vec3 panel_normal = normalize(cross(edge_u, edge_v));
    std::vector<int> far_points;
    for (int i = 0; i < calls; ++i)
        if (half_diagonal_m < 0.5 * std::abs(dot(points[i] - corner, panel_normal)))
            far_points.push_back(i);
    // The three strategies at those points, a receiver facing the panel (only Product reads it).
    const auto at_far_points = [&](LightSampling how) {
        return [&, how](int k) {
            const int i = far_points[k];
            const LightSample ls =
                light->sample(points[i], -panel_normal, wls[i], us[i].u, us[i].v, how);
            return ls.pdf + ls.radiance[0];
        };
    };
    const int far = static_cast<int>(far_points.size());
    add("AreaLight::sample by area (Economical, points with R / h < 0.5)", far,
        at_far_points(LightSampling::Economical));
    add("AreaLight::sample in solid angle (the same points)", far,
        at_far_points(LightSampling::SolidAngle));
    add("AreaLight::sample by Product (bilinear, receiver-weighted; the same points)", far,
        at_far_points(LightSampling::Product));
    add("cosine-weighted hemisphere direction", calls, [&](int i) {
        const Vec3 w = sampleCosineHemisphere(us[i].u, us[i].v);
        return w.x + w.y + w.z;
    });
    add("shading frame from a normal, one direction into it", calls, [&](int i) {
        const Vec3 w = Frame::fromNormal(dirs[i]).toLocal(dirs[next[i]]);
        return w.x + w.y + w.z;
    });
    add("diffuse eval (4 wavelengths)", calls, [&](int i) {
        const Vec3 wi(dirs[i].x, dirs[i].y, std::abs(dirs[i].z));
        return white->eval(at, z, wi, wls[i])[0];
    });
    add("diffuse sample (4 wavelengths)", calls,
        [&](int i) { return white->sample(at, z, wls[i], 0.5, us[i].u, us[i].v).pdf; });
    add("sampler: constructed, its wavelength coordinate, 16 dimensions", calls, [&](int i) {
        Sampler sampler = wavelengths.sampler(i / 16, i % 16);
        double sum = sampler.wavelengthU();
        for (int d = 0; d < 8; ++d) {
            const Sample2D s2 = sampler.get2D();
            sum += s2.u + s2.v;
        }
        return sum;
    });
    add("camera wavelengths drawn (4 lanes, with the sampler constructed)", calls, [&](int i) {
        Sampler sampler = wavelengths.sampler(i / 16, i % 16);
        return wavelengths.draw(sampler).lambda_nm(0);
    });
    std::vector<Ray> closest(calls), shadow(calls);
    for (int i = 0; i < calls; ++i) {
        closest[i].origin = points[i];
        closest[i].direction = dirs[i];
        // To an area sample of the light, stopping short of it as the path tracer's rays do.
        const Vec3 target = panel.sampleArea(us[i].u, us[i].v).point;
        const Vec3 d = target - points[i];
        const double len = length(d);
        shadow[i].origin = points[i];
        shadow[i].direction = d / len;
        shadow[i].t_max = len * (1 - 1e-5) - rayOffset_m(target);
    }
    SurfaceHit hit;
    add("Embree closest hit, with Candela's double refinement", calls,
        [&](int i) { return scene.embree().intersect(closest[i], &hit) ? hit.t : 0.0; });
    add("Embree shadow ray to the light", calls,
        [&](int i) { return scene.embree().occluded(shadow[i]) ? 1.0 : 0.0; });
    std::printf(
        "%d calls each (the Economical row: the %zu points with R / h < 0.5), fastest of %d "
        "rounds, one thread's CPU time\n",
        calls, far_points.size(), repeat);
    for (const Row& r : rows) std::printf("%8.1f ns  %s\n", r.ns, r.what);
    std::printf(
        "For 0.6 of the Embree-only ray rate, all the rest of a path may cost at most 2/3 of "
        "Embree's time per ray: bench_render's replay averages the rays of a render.\n");
    return 0;
}

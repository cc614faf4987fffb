// Equal-error benchmark: speed and noise judged together. The Cornell box (data/scenes/
// cornell.json) at 256 x 256, max depth 5, is rendered with each sampler at several spp; the
// error of each image is the relative RMSE of its luminance against a high-spp reference,
//   error = sqrt(mean_p (Y_p - Y_ref,p)^2) / mean_p Y_ref,p,
// over all pixels and over the pixels away from the light's edge (more than 2 pixels from any
// pixel that sees the emitter, i.e. reference luminance above half the maximum). Time to reach
// an error e goes as wall x error^2, so wall x error^2 (s) is the figure of merit; the time to
// reach pbrt-v4's 64-spp error is interpolated on the measured error(spp) (log-log).
//
// Without --pbrt, pbrt-v4's figures are those quoted in issue 9 (measured on the same scene when
// the issue was filed, by its author's error measure): zsobol (its default) 33 s at error 0.030
// over all pixels (0.043 away from the edge); independent 20 s at 0.085 (0.063).
//
// With --pbrt PATH (a pbrt-v4 binary; built privately for comparisons, never in CI), the same run
// also renders the twin scene bench/scenes/cornell_pbrt.pbrt (--pbrt-scene to change) with
// pbrt-v4: zsobol and independent at --pbrt-spp (64) and its own reference with zsobol (its
// default) at --reference-spp, cached like ours. pbrt runs with --nthreads equal to --threads.
// Its time is its render loop's as pbrt records it in the EXR (renderTimeSeconds), as ours is
// the render call's; its process wall clock (adding start-up, parsing, BVH build and the EXR
// write) is printed beside it. Its RGB OpenEXR (linear sRGB primaries from the cie1931 sensor)
// is read through OpenImageIO and turned into luminance Y = 0.2126 R + 0.7152 G + 0.0722 B, and
// the same error function and mask rule are applied against pbrt's own reference. Candela's
// target errors are then pbrt zsobol's measured ones (all pixels, and away from the light's
// edge, each on its own fitted error(spp)). With --repeat N the timed renders of both renderers
// run N times, interleaved, and each round prints its ratios, so the shared machine's spread
// shows. Each row also gives the render's CPU time (user + system; for pbrt the whole process's),
// and the summary the ratio by CPU time, which other jobs on the machine disturb less.
//
//   build/bench/bench_equal_error [--reference-spp 2048] [--threads 2] [--spp 16,32,64,128]
//       [--pbrt /path/to/pbrt [--pbrt-scene bench/scenes/cornell_pbrt.pbrt] [--pbrt-spp 64]]
//       [--repeat 1]
//
// The references are cached next to the binary
// (bench_equal_error_cornell_reference_<spp>_seed2.lum, rendered with another seed than the images,
// and bench_equal_error_pbrt_<pbrt scene stem>_reference_<spp>.lum) and reused; pbrt's scratch
// files (the sampler wrapper scenes, EXRs and logs) go beside them.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "app/scene_run.h"
#include "bench_args.h"
#include "bench_clock.h"
#include "picture_io/image_file.h"
#include "scene_io/scene_loader.h"
#include "spectral/rgb_colorspace.h"
#include "transport/renderer.h"

using namespace candela;
using Clock = std::chrono::steady_clock;

namespace {

constexpr int kSide = 256;
constexpr int kMaxDepth = 5;

struct Image {
    std::vector<float> luminance;
    double seconds = 0, cpu_seconds = 0;
};

// Seeds: the measured images use kImageSeed; Candela's reference another seed, so that the
// images' samples are not among the reference's (with one seed, the first n samples of a pixel
// are the same paths at every spp, and an n-spp image would be a part of its own reference).
constexpr uint64_t kImageSeed = 1;
constexpr uint64_t kReferenceSeed = 2;

Image render(const LoadedScene& s, SamplerKind kind, int spp, int threads,
             uint64_t seed = kImageSeed) {
    const CameraSpec& c = *s.camera;
    const PerspectiveCamera camera(c.from, c.to, c.up, c.fov_deg, kSide, kSide);
    const SpectralEstimator estimator(s.spectral.min_nm, s.spectral.max_nm, 10);
    Film film(kSide, kSide, estimator);
    PathSettings path = pathSettings(s);
    path.max_depth = kMaxDepth;
    path.sampler = kind;
    const double cpu0 = bench::processCpu_s();
    const auto t0 = Clock::now();
    renderCamera(*s.scene, camera, path, spp, seed, threads, film);
    Image im;
    im.seconds = std::chrono::duration<double>(Clock::now() - t0).count();
    im.cpu_seconds = bench::processCpu_s() - cpu0;
    for (int y = 0; y < kSide; ++y)
        for (int x = 0; x < kSide; ++x)
            im.luminance.push_back(film.totals(x, y)[SpectralEstimator::kPhotometric]);
    return im;
}

// Pixels more than 2 pixels from any pixel that sees the light.
std::vector<bool> awayFromLight(const std::vector<float>& ref) {
    const float peak = *std::max_element(ref.begin(), ref.end());
    std::vector<bool> away(ref.size(), true);
    for (int y = 0; y < kSide; ++y)
        for (int x = 0; x < kSide; ++x) {
            if (!(ref[y * kSide + x] > 0.5f * peak)) continue;
            for (int dy = -2; dy <= 2; ++dy)
                for (int dx = -2; dx <= 2; ++dx) {
                    const int xx = x + dx, yy = y + dy;
                    if (xx >= 0 && yy >= 0 && xx < kSide && yy < kSide)
                        away[yy * kSide + xx] = false;
                }
        }
    return away;
}

double relativeRmse(const std::vector<float>& im, const std::vector<float>& ref,
                    const std::vector<bool>* mask) {
    double se = 0, sum_ref = 0;
    size_t n = 0;
    for (size_t i = 0; i < ref.size(); ++i) {
        if (mask && !(*mask)[i]) continue;
        const double d = static_cast<double>(im[i]) - ref[i];
        se += d * d, sum_ref += ref[i], ++n;
    }
    return std::sqrt(se / n) / (sum_ref / n);
}

// One pbrt-v4 render of `scene` with sampler `sampler_name` at `spp`: a wrapper scene next to
// `scratch_stem` sets the sampler and includes the twin, pbrt writes <scratch_stem>.exr and its
// console output to <scratch_stem>.log. seconds = pbrt's render loop (the renderTimeSeconds it
// writes into the EXR), wall_seconds = the whole process, cpu_seconds = the whole process's CPU.
struct PbrtImage {
    std::vector<float> luminance;
    double seconds = 0, wall_seconds = 0, cpu_seconds = 0;
};

PbrtImage renderPbrt(const std::string& pbrt, const std::string& scene,
                     const std::string& sampler_name, int spp, int threads,
                     const std::string& scratch_stem) {
    namespace fs = std::filesystem;
    const std::string wrapper = scratch_stem + ".pbrt", exr = scratch_stem + ".exr",
                      log = scratch_stem + ".log";
    std::ofstream(wrapper) << "Sampler \"" << sampler_name << "\"\nInclude \""
                           << fs::absolute(scene).string() << "\"\n";
    fs::remove(exr);
    const std::string cmd = "\"" + pbrt + "\" --nthreads " + std::to_string(threads) + " --spp " +
                            std::to_string(spp) + " --outfile \"" + exr + "\" \"" + wrapper +
                            "\" > \"" + log + "\" 2>&1";
    const double cpu0 = bench::childrenCpu_s();
    const auto t0 = Clock::now();
    const int rc = std::system(cmd.c_str());
    PbrtImage im;
    im.wall_seconds = std::chrono::duration<double>(Clock::now() - t0).count();
    im.cpu_seconds = bench::childrenCpu_s() - cpu0;
    if (rc != 0) {
        std::fprintf(stderr, "pbrt failed (%d): %s\nsee %s\n", rc, cmd.c_str(), log.c_str());
        std::exit(1);
    }
    const ImageFile f = readImageFile(exr);
    // pbrt stores its render loop's time in the EXR; else its progress bar's final "(12.3s)".
    im.seconds = im.wall_seconds;
    if (auto it = f.attributes.find("renderTimeSeconds"); it != f.attributes.end()) {
        im.seconds = std::stod(it->second);
    } else {
        std::stringstream text;
        text << std::ifstream(log).rdbuf();
        const std::string out = text.str();
        const std::regex finish("Rendering: \\[[+ ]*\\] +\\(([0-9.]+)s\\)");
        for (std::sregex_iterator it(out.begin(), out.end(), finish), end; it != end; ++it)
            im.seconds = std::stod((*it)[1].str());
    }
    if (f.width != kSide || f.height != kSide) {
        std::fprintf(stderr, "%s: %d x %d, expected %d x %d\n", exr.c_str(), f.width, f.height,
                     kSide, kSide);
        std::exit(1);
    }
    for (int y = 0; y < kSide; ++y)
        for (int x = 0; x < kSide; ++x) {
            const float* c = f.at(x, y);  // linear Rec.709 / sRGB primaries
            // Y from the space's own matrix (its middle row: 0.2126, 0.7152, 0.0722).
            const Vec3d xyz = rec709().toXyz(Vec3d{{c[0], c[1], c[2]}});
            im.luminance.push_back(static_cast<float>(xyz[1]));
        }
    return im;
}

// A cached luminance reference: read `path` if it holds exactly kSide^2 floats, else make and
// store it.
template <class Make>
std::vector<float> cachedReference(const std::string& path, Make make) {
    std::vector<float> ref(kSide * kSide);
    std::error_code ec;
    if (std::filesystem::file_size(path, ec) == ref.size() * sizeof(float) && !ec)
        if (std::ifstream in(path, std::ios::binary);
            in && in.read(reinterpret_cast<char*>(ref.data()), ref.size() * sizeof(float))) {
            std::printf("reference: %s (cached)\n", path.c_str());
            return ref;
        }
    ref = make();
    std::ofstream(path, std::ios::binary)
        .write(reinterpret_cast<const char*>(ref.data()), ref.size() * sizeof(float));
    return ref;
}

// Least-squares line log err = a + b log spp through the measured points.
struct PowerLaw {
    double a = 0, b = 0;
    double sppAt(double err) const { return std::exp((std::log(err) - a) / b); }
};
PowerLaw fitPowerLaw(const std::vector<double>& log_spp, const std::vector<double>& log_err) {
    const size_t n = log_spp.size();
    double mx = 0, my = 0;
    for (size_t i = 0; i < n; ++i) mx += log_spp[i] / n, my += log_err[i] / n;
    double sxy = 0, sxx = 0;
    for (size_t i = 0; i < n; ++i)
        sxy += (log_spp[i] - mx) * (log_err[i] - my), sxx += (log_spp[i] - mx) * (log_spp[i] - mx);
    PowerLaw p;
    p.b = sxy / sxx;
    p.a = my - p.b * mx;
    return p;
}

}  // namespace

int main(int argc, char** argv) {
    int reference_spp = 2048, threads = 2, pbrt_spp = 64, repeats = 1;
    std::vector<int> spps = {16, 32, 64, 128};
    std::string pbrt, pbrt_scene = CANDELA_BENCH_DIR "/scenes/cornell_pbrt.pbrt";
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        if (a == "--reference-spp")
            reference_spp = bench::intArg(a, bench::valueOf(argc, argv, i));
        else if (a == "--threads")
            threads = bench::intArg(a, bench::valueOf(argc, argv, i));
        else if (a == "--pbrt")
            pbrt = bench::valueOf(argc, argv, i);
        else if (a == "--pbrt-scene")
            pbrt_scene = bench::valueOf(argc, argv, i);
        else if (a == "--pbrt-spp")
            pbrt_spp = bench::intArg(a, bench::valueOf(argc, argv, i));
        else if (a == "--repeat")
            repeats = bench::intArg(a, bench::valueOf(argc, argv, i));
        else if (a == "--spp")
            spps = bench::intListArg(a, bench::valueOf(argc, argv, i));
        else
            bench::badArgument(
                a, "unknown option (see the usage at the top of bench_equal_error.cpp)");
    }
    if (std::adjacent_find(spps.begin(), spps.end(), std::not_equal_to<>()) == spps.end())
        bench::badArgument("--spp",
                           "needs at least two different spp (the error's power law is fitted)");
    const LoadedScene s = loadScene(CANDELA_DATA_DIR "/scenes/cornell.json");
    const std::string stem = argv[0];

    const std::vector<float> ref = cachedReference(
        stem + "_cornell_reference_" + std::to_string(reference_spp) + "_seed" +
            std::to_string(kReferenceSeed) + ".lum",
        [&] {
            std::printf("rendering the %d-spp reference (Sobol) ...\n", reference_spp);
            std::fflush(stdout);
            const Image r = render(s, SamplerKind::Sobol, reference_spp, threads, kReferenceSeed);
            std::printf("reference: %.1f s\n", r.seconds);
            return r.luminance;
        });
    const std::vector<bool> away = awayFromLight(ref);

    std::vector<float> pbrt_ref;
    std::vector<bool> pbrt_away;
    if (!pbrt.empty()) {
        pbrt_ref = cachedReference(
            // Named after the pbrt scene, so that another --pbrt-scene never reuses this one's.
            stem + "_pbrt_" + std::filesystem::path(pbrt_scene).stem().string() + "_reference_" +
                std::to_string(reference_spp) + ".lum",
            [&] {
                std::printf("rendering pbrt-v4's %d-spp reference (zsobol) ...\n", reference_spp);
                std::fflush(stdout);
                const PbrtImage r = renderPbrt(pbrt, pbrt_scene, "zsobol", reference_spp, threads,
                                               stem + "_pbrt_reference");
                std::printf("pbrt reference: %.1f s\n", r.seconds);
                return r.luminance;
            });
        pbrt_away = awayFromLight(pbrt_ref);
    }

    std::printf("\nCornell box %dx%d, depth %d, %d threads; error = relative RMSE of luminance\n",
                kSide, kSide, kMaxDepth, threads);
    std::vector<std::string> summary;
    for (int round = 1; round <= repeats; ++round) {
        if (repeats > 1) std::printf("\n-- round %d of %d --\n", round, repeats);
        std::printf("%-20s %6s %8s %8s %10s %10s %14s\n", "sampler", "spp", "wall s", "cpu s",
                    "err all", "err away", "wall x err^2");
        // pbrt-v4's figures: measured in this run with --pbrt, else the issue's.
        double target_err = 0.030, pbrt_zsobol = 33.0 * 0.030 * 0.030, pbrt_independent = 0;
        double target_err_away = 0.043, pbrt_zsobol_away = 33.0 * 0.043 * 0.043;
        double pbrt_zsobol_cpu = 0;  // pbrt zsobol's process CPU s x err^2 (all pixels)
        if (!pbrt.empty()) {
            for (const char* sampler_name : {"zsobol", "independent"}) {
                const PbrtImage im = renderPbrt(pbrt, pbrt_scene, sampler_name, pbrt_spp, threads,
                                                stem + "_pbrt_" + sampler_name);
                const double e_all = relativeRmse(im.luminance, pbrt_ref, nullptr);
                const double e_away = relativeRmse(im.luminance, pbrt_ref, &pbrt_away);
                const std::string name = std::string("pbrt ") + sampler_name;
                std::printf(
                    "%-20s %6d %8.2f %8.2f %10.4f %10.4f %14.5f   (pbrt process wall %.2f s)\n",
                    name.c_str(), pbrt_spp, im.seconds, im.cpu_seconds, e_all, e_away,
                    im.seconds * e_all * e_all, im.wall_seconds);
                std::fflush(stdout);
                if (std::string(sampler_name) == "zsobol") {
                    target_err = e_all;
                    pbrt_zsobol = im.seconds * e_all * e_all;
                    target_err_away = e_away;
                    pbrt_zsobol_away = im.seconds * e_away * e_away;
                    pbrt_zsobol_cpu = im.cpu_seconds * e_all * e_all;
                } else {
                    pbrt_independent = im.seconds * e_all * e_all;
                }
            }
        }
        for (SamplerKind kind : {SamplerKind::Independent, SamplerKind::Sobol}) {
            const char* name = kind == SamplerKind::Sobol ? "candela sobol" : "candela independent";
            std::vector<double> log_spp, log_err, log_err_away, secs_per_spp, cpu_per_spp;
            for (int spp : spps) {
                const Image im = render(s, kind, spp, threads);
                const double e_all = relativeRmse(im.luminance, ref, nullptr);
                const double e_away = relativeRmse(im.luminance, ref, &away);
                std::printf("%-20s %6d %8.2f %8.2f %10.4f %10.4f %14.5f\n", name, spp, im.seconds,
                            im.cpu_seconds, e_all, e_away, im.seconds * e_all * e_all);
                std::fflush(stdout);
                log_spp.push_back(std::log(spp)), log_err.push_back(std::log(e_all));
                log_err_away.push_back(std::log(e_away));
                secs_per_spp.push_back(im.seconds / spp);
                cpu_per_spp.push_back(im.cpu_seconds / spp);
            }
            // Spp and time for pbrt zsobol's error on the fitted line, at the mean s/spp.
            const PowerLaw fit = fitPowerLaw(log_spp, log_err);
            const double spp_at = fit.sppAt(target_err);
            double sec_per_spp = 0;
            for (double t : secs_per_spp) sec_per_spp += t / secs_per_spp.size();
            const double t_at = spp_at * sec_per_spp;
            const double product = t_at * target_err * target_err;
            std::printf(
                "%-20s error ~ spp^%.2f; pbrt-v4 zsobol's %.4f at %.0f spp, %.1f s: "
                "wall x err^2 = %.4f s vs pbrt-v4 zsobol %.4f s (ratio %.2f)",
                name, fit.b, target_err, spp_at, t_at, product, pbrt_zsobol, product / pbrt_zsobol);
            if (pbrt_independent > 0)
                std::printf(", vs pbrt-v4 independent %.4f s (ratio %.2f)", pbrt_independent,
                            product / pbrt_independent);
            // The same away from the light's edge, against pbrt zsobol's error there.
            const PowerLaw fit_away = fitPowerLaw(log_spp, log_err_away);
            const double t_away = fit_away.sppAt(target_err_away) * sec_per_spp;
            const double product_away = t_away * target_err_away * target_err_away;
            std::printf(
                "\n%-20s away from the light's edge: error ~ spp^%.2f; pbrt-v4 zsobol's "
                "%.4f at %.0f spp, %.1f s: wall x err^2 = %.4f s vs pbrt-v4 zsobol "
                "%.4f s (ratio %.2f)\n\n",
                name, fit_away.b, target_err_away, fit_away.sppAt(target_err_away), t_away,
                product_away, pbrt_zsobol_away, product_away / pbrt_zsobol_away);
            // By CPU time instead of wall time (pbrt's CPU includes its start-up and parsing).
            double cpu_spp = 0;
            for (double t : cpu_per_spp) cpu_spp += t / cpu_per_spp.size();
            const double cpu_ratio =
                pbrt_zsobol_cpu > 0 ? spp_at * cpu_spp * target_err * target_err / pbrt_zsobol_cpu
                                    : NAN;
            char line[320];
            std::snprintf(line, sizeof line,
                          "round %d: %-20s ratio to pbrt-v4 zsobol %.2f all pixels, %.2f away "
                          "from the light's edge, %.2f all pixels by CPU time (%s)",
                          round, name, product / pbrt_zsobol, product_away / pbrt_zsobol_away,
                          cpu_ratio,
                          pbrt.empty() ? "issue 9's quoted figures" : "measured in this run");
            summary.push_back(line);
        }
    }
    if (repeats > 1)
        for (const std::string& l : summary) std::printf("%s\n", l.c_str());
    return 0;
}

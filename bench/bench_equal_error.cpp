// Equal-error benchmark: speed and noise judged together. The Cornell box (data/scenes/
// cornell.json) at 256 x 256, max depth 5, is rendered with each sampler at several spp; the
// error of each image is the relative RMSE of its luminance against a high-spp reference,
//   error = sqrt(mean_p (Y_p - Y_ref,p)^2) / mean_p Y_ref,p,
// over all pixels and over the pixels away from the light's edge (more than 2 pixels from any
// pixel that sees the emitter, i.e. reference luminance above half the maximum). Time to reach
// an error e goes as wall x error^2, so wall x error^2 (s) is the figure of merit; the time to
// reach pbrt-v4's 64-spp error is interpolated on the measured error(spp) (log-log).
// pbrt-v4's figures are those measured on the same scene on this machine when the issue was
// filed (issue 9): zsobol (its default) 33 s at error 0.030 over all pixels (0.043 away from the
// edge); independent 20 s at 0.085 (0.063).
//
//   build/bench/bench_equal_error [--reference-spp 2048] [--threads 2] [--spp 16,32,64,128]
//
// The reference is cached next to the binary (cornell_reference_<spp>.lum) and reused.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "app/scene_run.h"
#include "scene_io/scene_loader.h"
#include "transport/renderer.h"

using namespace candela;
using Clock = std::chrono::steady_clock;

namespace {

constexpr int kSide = 256;
constexpr int kMaxDepth = 5;

struct Image {
    std::vector<float> luminance;
    double seconds = 0;
};

Image render(const LoadedScene& s, SamplerKind kind, int spp, int threads) {
    const CameraSpec& c = *s.camera;
    const PerspectiveCamera camera(c.from, c.to, c.up, c.fov_deg, kSide, kSide);
    const SpectralEstimator estimator(s.spectral.min_nm, s.spectral.max_nm, 10);
    Film film(kSide, kSide, estimator);
    PathSettings path = pathSettings(s);
    path.max_depth = kMaxDepth;
    path.sampler = kind;
    const auto t0 = Clock::now();
    renderCamera(*s.scene, camera, path, spp, 1, threads, film);
    Image im;
    im.seconds = std::chrono::duration<double>(Clock::now() - t0).count();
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
                    if (xx >= 0 && yy >= 0 && xx < kSide && yy < kSide) away[yy * kSide + xx] = false;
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

}  // namespace

int main(int argc, char** argv) {
    int reference_spp = 2048, threads = 2;
    std::vector<int> spps = {16, 32, 64, 128};
    for (int i = 1; i + 1 < argc; i += 2) {
        const std::string a = argv[i], v = argv[i + 1];
        if (a == "--reference-spp") reference_spp = std::atoi(v.c_str());
        if (a == "--threads") threads = std::atoi(v.c_str());
        if (a == "--spp") {
            spps.clear();
            std::stringstream ss(v);
            for (std::string t; std::getline(ss, t, ',');) spps.push_back(std::atoi(t.c_str()));
        }
    }
    const LoadedScene s = loadScene(CANDELA_DATA_DIR "/scenes/cornell.json");

    const std::string cache = std::string(argv[0]) + "_cornell_reference_" +
                              std::to_string(reference_spp) + ".lum";
    std::vector<float> ref(kSide * kSide);
    if (std::ifstream in(cache, std::ios::binary);
        in && in.read(reinterpret_cast<char*>(ref.data()), ref.size() * sizeof(float))) {
        std::printf("reference: %s (cached)\n", cache.c_str());
    } else {
        std::printf("rendering the %d-spp reference (Sobol) ...\n", reference_spp);
        std::fflush(stdout);
        const Image r = render(s, SamplerKind::Sobol, reference_spp, threads);
        ref = r.luminance;
        std::ofstream(cache, std::ios::binary)
            .write(reinterpret_cast<const char*>(ref.data()), ref.size() * sizeof(float));
        std::printf("reference: %.1f s\n", r.seconds);
    }
    const std::vector<bool> away = awayFromLight(ref);

    const double pbrt_zsobol = 33.0 * 0.030 * 0.030;  // wall x error^2, all pixels
    std::printf("\nCornell box %dx%d, depth %d, %d threads; error = relative RMSE of luminance\n",
                kSide, kSide, kMaxDepth, threads);
    std::printf("%-12s %6s %8s %10s %10s %14s\n", "sampler", "spp", "wall s", "err all",
                "err away", "wall x err^2");
    for (SamplerKind kind : {SamplerKind::Independent, SamplerKind::Sobol}) {
        const char* name = kind == SamplerKind::Sobol ? "sobol" : "independent";
        std::vector<double> log_spp, log_err, secs_per_spp;
        for (int spp : spps) {
            const Image im = render(s, kind, spp, threads);
            const double e_all = relativeRmse(im.luminance, ref, nullptr);
            const double e_away = relativeRmse(im.luminance, ref, &away);
            std::printf("%-12s %6d %8.2f %10.4f %10.4f %14.5f\n", name, spp, im.seconds, e_all,
                        e_away, im.seconds * e_all * e_all);
            std::fflush(stdout);
            log_spp.push_back(std::log(spp)), log_err.push_back(std::log(e_all));
            secs_per_spp.push_back(im.seconds / spp);
        }
        // Least-squares line log err = a + b log spp; spp and time for error 0.030.
        const size_t n = log_spp.size();
        double mx = 0, my = 0;
        for (size_t i = 0; i < n; ++i) mx += log_spp[i] / n, my += log_err[i] / n;
        double sxy = 0, sxx = 0;
        for (size_t i = 0; i < n; ++i)
            sxy += (log_spp[i] - mx) * (log_err[i] - my), sxx += (log_spp[i] - mx) * (log_spp[i] - mx);
        const double b = sxy / sxx, a = my - b * mx;
        const double spp_at = std::exp((std::log(0.030) - a) / b);
        double sec_per_spp = 0;
        for (double t : secs_per_spp) sec_per_spp += t / n;
        const double t_at = spp_at * sec_per_spp;
        std::printf("%-12s error ~ spp^%.2f; pbrt-v4 zsobol's 0.030 at %.0f spp, %.1f s: "
                    "wall x err^2 = %.4f s vs pbrt-v4 zsobol %.4f s (ratio %.2f)\n\n",
                    name, b, spp_at, t_at, t_at * 0.030 * 0.030, pbrt_zsobol,
                    t_at * 0.030 * 0.030 / pbrt_zsobol);
    }
    return 0;
}

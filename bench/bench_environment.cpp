// What an image environment light costs (transport/environment_light.h,
// scene_io/scene_environment.h): the RGB illuminant table fitted once per process, loading a
// latlong HDRI of 4096 x 2048 float pixels (read, validate, sampling distribution; with
// `illuminance` also the upper-hemisphere integral), and the per-call cost of radiance lookups
// and light samples. Never asserted anywhere.
//
//   build/bench/bench_environment [--width N]   (height N / 2; default 4096)
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <string>
#include <utility>

#include "bench_args.h"
#include "picture_io/spectral_exr.h"
#include "scene_io/scene_environment.h"
#include "scene_io/scene_loader.h"
#include "spectral/rgb_illuminant_table.h"
#include "spectral/wavelength_sampler.h"

using namespace candela;
using Clock = std::chrono::steady_clock;
namespace fs = std::filesystem;

namespace {

double seconds(Clock::time_point a) {
    return std::chrono::duration<double>(Clock::now() - a).count();
}

uint64_t g_state = 0x9E3779B97F4A7C15ull;
double uniform() {
    uint64_t z = (g_state += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return static_cast<double>((z ^ (z >> 31)) >> 11) * 0x1.0p-53;
}

// A Radiance RGBE file (run-length scanlines, literal runs only) of the same pixels: the other
// common HDRI format.
void writeRgbe(const std::string& path, int w, int h, const std::vector<ImagePlane>& planes) {
    std::FILE* f = std::fopen(path.c_str(), "wb");
    std::fprintf(f, "#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n-Y %d +X %d\n", h, w);
    std::vector<unsigned char> comp(static_cast<size_t>(w) * 4);
    for (int y = 0; y < h; ++y) {
        for (int x = 0; x < w; ++x) {
            const size_t i = static_cast<size_t>(y) * w + x;
            const float rgb[3] = {planes[0].values[i], planes[1].values[i], planes[2].values[i]};
            const float m = std::max({rgb[0], rgb[1], rgb[2]});
            unsigned char e[4] = {0, 0, 0, 0};
            if (m > 1e-32f) {
                int ex;
                const double scale = std::frexp(m, &ex) * 256.0 / m;
                for (int c = 0; c < 3; ++c) e[c] = static_cast<unsigned char>(rgb[c] * scale);
                e[3] = static_cast<unsigned char>(ex + 128);
            }
            for (int c = 0; c < 4; ++c) comp[c * w + x] = e[c];
        }
        const unsigned char head[4] = {2, 2, static_cast<unsigned char>(w >> 8),
                                       static_cast<unsigned char>(w & 255)};
        std::fwrite(head, 1, 4, f);
        for (int c = 0; c < 4; ++c)
            for (int x = 0; x < w; x += 128) {
                const unsigned char n = static_cast<unsigned char>(std::min(128, w - x));
                std::fputc(n, f);
                std::fwrite(&comp[c * w + x], 1, n, f);
            }
    }
    std::fclose(f);
}

}  // namespace

int main(int argc, char** argv) {
    int width = 4096;
    for (int i = 1; i < argc; ++i) {
        if (std::strcmp(argv[i], "--width") == 0)
            width = bench::intArg(argv[i], bench::valueOf(argc, argv, i), 2);
        else
            bench::badArgument(argv[i], "unknown option (bench_environment [--width N])");
    }
    const int height = width / 2;

    auto t = Clock::now();
    const RgbIlluminantTable& table = RgbIlluminantTable::instance();
    std::printf("RGB illuminant table: %d fits in %.3f s\n", table.nodeCount(), seconds(t));

    // A sky of every colour (noise on a gradient) with a sun: millions of distinct colours.
    const fs::path dir = fs::temp_directory_path() / "candela-bench-environment";
    fs::create_directories(dir);
    const std::string exr = (dir / "sky.exr").string();
    {
        std::vector<ImagePlane> planes = {{"R", "", {}}, {"G", "", {}}, {"B", "", {}}};
        for (auto& p : planes) p.values.resize(static_cast<size_t>(width) * height);
        for (int y = 0; y < height; ++y)
            for (int x = 0; x < width; ++x) {
                const size_t i = static_cast<size_t>(y) * width + x;
                const double sky = y < height / 2 ? 1.0 + 0.5 * uniform() : 0.2 * uniform();
                const bool sun = std::abs(x - width / 3) < 3 && std::abs(y - height / 5) < 3;
                planes[0].values[i] = static_cast<float>(sun ? 5e4 : 0.6 * sky * uniform());
                planes[1].values[i] = static_cast<float>(sun ? 4.6e4 : 0.8 * sky * uniform());
                planes[2].values[i] = static_cast<float>(sun ? 4e4 : sky * uniform());
            }
        writePlanesExr(exr, width, height, planes, {}, true);
        writeRgbe((dir / "sky.hdr").string(), width, height, planes);
    }
    const std::string hdr = (dir / "sky.hdr").string();
    std::printf("map: %d x %d, float RGB OpenEXR %.1f MB, Radiance RGBE %.1f MB\n", width, height,
                fs::file_size(exr) / 1e6, fs::file_size(hdr) / 1e6);
    t = Clock::now();
    readEnvironmentImage(hdr);
    std::printf("  read RGBE (OpenImageIO):            %.3f s\n", seconds(t));
    t = Clock::now();
    EnvironmentImage image = readEnvironmentImage(exr);
    std::printf("  read OpenEXR (OpenImageIO):         %.3f s\n", seconds(t));
    t = Clock::now();
    const EnvironmentIlluminance e =
        environmentUpperIlluminance(image, EnvironmentMapping::LatLong, 360, 830);
    std::printf("  upper-hemisphere illuminance:       %.3f s (%.4g lx per unit)\n", seconds(t),
                e.photometric_lx);
    t = Clock::now();
    const EnvironmentLight light(std::move(image), EnvironmentMapping::LatLong,
                                 environmentFrameFromUp({0, 1, 0}, 0), 1.0, 360, 830);
    std::printf("  light (checks + sampling tables):   %.3f s\n", seconds(t));

    for (const std::string& file : {exr, hdr})
        for (const auto& [quantity, amount] :
             {std::pair<const char*, const char*>{
                  "radiance", R"("radiance": {"value": 1000, "unit": "cd/m2"})"},
              {"illuminance", R"("illuminance": {"value": 20000, "unit": "lx"})"}}) {
            const std::string text =
                R"({"format": "candela/1", "lights": [{"type": "environment", "file": ")" + file +
                "\", " + amount + "}]}";
            t = Clock::now();
            const LoadedScene s = loadSceneFromText(text, "bench.json", dir.string());
            std::printf("whole scene load, %s, %s: %.3f s\n", fs::path(file).extension().c_str(),
                        quantity, seconds(t));
        }

    const WavelengthSampler ws(360, 830, 4);
    const SampledWavelengths wl = ws.sample(0.37);
    const int n = 2000000;
    double sink = 0;
    t = Clock::now();
    for (int i = 0; i < n; ++i) {
        const double z = 2 * uniform() - 1, phi = 2 * M_PI * uniform(), r = std::sqrt(1 - z * z);
        sink += light.radiance({r * std::cos(phi), z, r * std::sin(phi)}, wl)[0];
    }
    std::printf("radiance lookup (4 wavelengths):      %.0f ns\n", seconds(t) / n * 1e9);
    t = Clock::now();
    for (int i = 0; i < n; ++i)
        sink +=
            light.sample({0, 0, 0}, {0, 1, 0}, wl, uniform(), uniform(), LightSampling::SolidAngle)
                .pdf;
    std::printf("light sample (pixel, direction, pdf): %.0f ns\n", seconds(t) / n * 1e9);
    std::printf("(checksum %g)\n", sink);
    fs::remove_all(dir);
    return 0;
}

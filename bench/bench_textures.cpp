// What image textures cost (scene_io/image_texture.h): the sigmoid fit made once per distinct
// texel colour at load time, the load of an N x N texture (512 by default) with few distinct
// colours, like a photograph and with nearly every texel its own colour, level 0 only
// ("bilinear", as before MIP maps) and with the MIP pyramid ("trilinear"), and the per-lookup
// cost of the filtered spectral lookups against a constant albedo. Never asserted anywhere.
//
//   build/bench/bench_textures [--size N] [--noise-size N] [--keep]
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "bench_args.h"
#include "picture_io/png_writer.h"
#include "scene_io/image_texture.h"
#include "spectral/rgb_to_spectrum.h"
#include "spectral/wavelength_sampler.h"

using namespace candela;
using Clock = std::chrono::steady_clock;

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

// Bands: 16 colours. Photo: like a photograph, a smooth colour field (a few slow waves per
// channel) with sensor-like noise of about 2 code values. Noise: nearly every texel its own colour.
enum class Kind { Bands, Photo, Noise };
const char* nameOf(Kind kind) {
    return kind == Kind::Bands ? "bands" : kind == Kind::Photo ? "photo" : "noise";
}

std::string writeTexture(int size, Kind kind) {
    Rgb8Image img;
    img.width = img.height = size;
    img.rgb.resize(static_cast<size_t>(size) * size * 3);
    for (int y = 0; y < size; ++y)
        for (int x = 0; x < size; ++x)
            for (int k = 0; k < 3; ++k) {
                double v = 0;
                if (kind == Kind::Bands) {
                    v = ((x / (size / 4)) * 4 + y / (size / 4)) / 16.0 + 0.01 * k;
                } else if (kind == Kind::Noise) {
                    v = uniform();
                } else {
                    const double u = static_cast<double>(x) / size,
                                 w = static_cast<double>(y) / size;
                    v = 0.45 + 0.2 * std::sin(6.1 * u + 2.0 * k) * std::cos(4.3 * w - k) +
                        0.15 * std::sin(17.0 * (u + w) + 1.3 * k) +
                        (uniform() + uniform() + uniform() - 1.5) * 4.0 / 255;
                }
                img.rgb[(static_cast<size_t>(y) * size + x) * 3 + k] =
                    static_cast<std::uint8_t>(std::clamp(v * 255, 0.0, 255.0));
            }
    const std::string path = (std::filesystem::temp_directory_path() /
                              (std::string("candela-bench-texture-") + nameOf(kind) + ".png"))
                                 .string();
    writePng(path, img, true);
    return path;
}

}  // namespace

int main(int argc, char** argv) {
    int size = 512, noise_size = 0;  // noise_size 0: the same as size
    bool keep = false;               // --keep: leave the texture files in the temp folder
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        if (a == "--keep")
            keep = true;
        else if (a == "--size")
            size = bench::intArg(a, bench::valueOf(argc, argv, i));
        else if (a == "--noise-size")
            noise_size = bench::intArg(a, bench::valueOf(argc, argv, i), 0);
        else
            bench::badArgument(
                a, "unknown option (bench_textures [--size N] [--noise-size N] [--keep])");
    }
    if (noise_size <= 0) noise_size = size;

    // 1. One sigmoid fit per distinct colour (the first also builds the start table).
    auto t0 = Clock::now();
    double sink = fitSigmoidToRgb(0.2, 0.5, 0.7).coefficients.c2;
    std::printf("first fit (with the start table):  %.3f s\n", seconds(t0));
    const int fits = 20000;
    t0 = Clock::now();
    for (int i = 0; i < fits; ++i)
        sink += fitSigmoidToRgb(uniform(), uniform(), uniform()).coefficients.c2;
    const double fit_us = seconds(t0) / fits * 1e6;
    std::printf("sigmoid fit (random rgb):          %.1f us per colour\n", fit_us);

    // 2. Loading textures.
    for (Kind kind : {Kind::Bands, Kind::Photo, Kind::Noise}) {
        const bool noise = kind == Kind::Noise;
        const std::string path = writeTexture(noise ? noise_size : size, kind);
        SpectrumTextureRef tex;
        for (TextureFilter filter : {TextureFilter::Bilinear, TextureFilter::Trilinear}) {
            t0 = Clock::now();
            tex = loadImageTexture(path, TextureEncoding::Srgb, {1, 1, 1}, filter);
            const double load_s = seconds(t0);
            const ImageTextureStats st = lastImageTextureStats();
            std::printf(
                "load %dx%d %-6s texture, %-9s: %.3f s, %d levels, %zu texels, %zu distinct "
                "colours fitted\n",
                st.width, st.height, nameOf(kind),
                filter == TextureFilter::Bilinear ? "bilinear" : "trilinear", load_s, st.levels,
                st.texels, st.distinct_colours);
        }
        if (keep)
            std::printf("  kept %s\n", path.c_str());
        else
            std::filesystem::remove(path);

        // 3. Lookups at random (u, v), 4 wavelengths each.
        const WavelengthSampler wls(360, 830, 4);
        const SampledWavelengths wl = wls.sample(0.37);
        const int lookups = 2000000;
        t0 = Clock::now();
        for (int i = 0; i < lookups; ++i) {
            ShadingPoint at;
            at.u = uniform(), at.v = uniform();
            sink += tex->evaluate(at, wl)[0];
        }
        const double tex_ns = seconds(t0) / lookups * 1e9;
        // Trilinear between two levels (a footprint of 1.5 level-0 texels: level 0.58).
        t0 = Clock::now();
        for (int i = 0; i < lookups; ++i) {
            ShadingPoint at;
            at.u = uniform(), at.v = uniform(), at.uv_width = 1.5 / (noise ? noise_size : size);
            sink += tex->evaluate(at, wl)[0];
        }
        const double tri_ns = seconds(t0) / lookups * 1e9;
        // Coherent: neighbouring lookups along a row of texels, as rays of one pixel row find them.
        t0 = Clock::now();
        for (int i = 0; i < lookups; ++i) {
            ShadingPoint at;
            at.u = (i % 4096) / 4096.0, at.v = (i / 4096) / 1024.0;
            sink += tex->evaluate(at, wl)[0];
        }
        const double coherent_ns = seconds(t0) / lookups * 1e9;
        const SpectrumTextureRef flat = constantTexture(rgbToReflectance(0.5, 0.3, 0.2), 360, 830);
        t0 = Clock::now();
        for (int i = 0; i < lookups; ++i) {
            ShadingPoint at;
            at.u = uniform(), at.v = uniform();
            sink += flat->evaluate(at, wl)[0];
        }
        const double flat_ns = seconds(t0) / lookups * 1e9;
        std::printf(
            "  lookup (4 lambdas):    level 0 %.1f ns at random (u, v), %.1f ns coherent; "
            "trilinear %.1f ns at random; constant albedo %.1f ns (incl. rng)\n",
            tex_ns, coherent_ns, tri_ns, flat_ns);
    }
    std::printf("(checksum %g)\n", sink);
}

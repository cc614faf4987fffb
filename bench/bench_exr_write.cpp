// Writing speed and size of a large spectral EXR (picture_io/spectral_exr.h) for each lossless
// compression OpenEXR offers, scanlines and tiles, on a synthetic image shaped like a render:
// 1920x1080 pixels, 1 nm bins over 360-830 nm (470 bins, SpectralBinning's count), the eight
// planes a render adds. Never asserted anywhere; the writer's default was chosen from this table.
//
//   build/bench/bench_exr_write [--width 1920] [--height 1080] [--bin-nm 1] [--spp 16]
//       [--threads 0] [--dir /tmp] [--only none,rle,zips,zip,piz] [--zip-levels 1,4]
//       [--tile 0,64] [--verify] [--input RENDER.exr]
//
// --input writes a rendered image (read back from an EXR) instead of a synthetic one.
// --spp N (> 0) fills the bins as an N-spp render with 4 wavelengths per sample does: each pixel
// gets 4N wavelength samples (one uniform, three rotated by a quarter of the range), each bin the
// mean of its samples and the bins without one (most of them at 1 nm) interpolated linearly
// between their sampled neighbours, as transport/film.h does. --spp 0 fills every
// bin with a smooth spectrum times 1 + 2% Gaussian noise (a converged render). Spectra vary
// smoothly across the image (a colour temperature ramp, a shading gradient). --verify reads each
// file back and checks every value is bit-identical. "MB/s" is uncompressed pixel data over the
// wall time; "peak MB" is the process's VmHWM after the write (the image itself is most of it:
// a writer that copied the image would raise it by the image's size).

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "bench_args.h"
#include "bench_clock.h"
#include "picture_io/spectral_exr.h"
#include "picture_io/spectral_image.h"
#include "transport/spectral_estimator.h"

using namespace candela;
using Clock = std::chrono::steady_clock;
namespace fs = std::filesystem;

namespace {

struct SplitMix {  // a small deterministic generator, one per row
    uint64_t s;
    uint64_t next() {
        uint64_t z = (s += 0x9E3779B97F4A7C15ull);
        z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
        z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
        return z ^ (z >> 31);
    }
    double uniform() { return (next() >> 11) * 0x1.0p-53; }
    double gauss() {  // Irwin-Hall: (sum of 4 uniforms - 2) * sqrt(3), unit variance
        return (uniform() + uniform() + uniform() + uniform() - 2.0) * 1.7320508075688772;
    }
};

// A smooth spectral radiance, W/m2/sr/nm: Planck's shape at temperature_K normalised to 1 at
// 560 nm, times a broad reflectance bump, times the pixel's shading.
double smoothRadiance(double lambda_nm, double temperature_K, double shade) {
    const double c2_nm_K = 1.438777e7;  // second radiation constant hc/k in nm K
    auto planck = [&](double l) {
        return 1.0 / (std::pow(l, 5) * std::expm1(c2_nm_K / (l * temperature_K)));
    };
    const double bump = 0.4 + 0.5 * std::exp(-0.5 * std::pow((lambda_nm - 600.0) / 80.0, 2));
    return 0.05 * shade * bump * planck(lambda_nm) / planck(560.0);
}

SpectralImage syntheticImage(int width, int height, double bin_nm, int spp, int threads) {
    const double min_nm = 360.0, max_nm = 830.0, step_nm = 0.1;
    const SpectralBinning binning(min_nm, max_nm, bin_nm);
    SpectralImage img(width, height, SpectralBins::uniform(min_nm, max_nm, binning.width_nm()),
                      SpectralKind::Emissive);
    const std::size_t n = img.binCount();
    const char* const plane_names[] = {"radiance", "luminance", "X", "Y", "Z", "R", "G", "B"};
    for (const char* name : plane_names) img.addPlane(name, "");
    std::vector<ImagePlane*> planes;
    for (const char* name : plane_names) planes.push_back(img.findPlane(name));
    // The spectrum of column x (its colour temperature) every 0.1 nm, shade 1.
    const std::size_t steps = static_cast<std::size_t>((max_nm - min_nm) / step_nm) + 1;
    std::vector<float> column(static_cast<std::size_t>(width) * steps);
    for (int x = 0; x < width; ++x)
        for (std::size_t i = 0; i < steps; ++i)
            column[x * steps + i] = static_cast<float>(
                smoothRadiance(min_nm + i * step_nm, 2700.0 + 4000.0 * x / width, 1.0));
    auto at = [&](int x, double lambda_nm) {
        return column[x * steps + static_cast<std::size_t>((lambda_nm - min_nm) / step_nm + 0.5)];
    };
    auto rows = [&](int y0, int y1) {
        std::vector<int> count(n, 0);
        for (int y = y0; y < y1; ++y) {
            SplitMix rng{0x1234567ull + static_cast<uint64_t>(y) * 7919};
            const double shade = 0.2 + 0.8 * std::pow(std::sin(3.0 * y / height + 0.5), 2);
            for (int x = 0; x < width; ++x) {
                float* v = img.pixel(static_cast<std::size_t>(y) * width + x);
                if (spp <= 0) {
                    for (std::size_t b = 0; b < n; ++b)
                        v[b] = static_cast<float>(shade * at(x, img.bins().centre_nm[b]) *
                                                  (1.0 + 0.02 * rng.gauss()));
                } else {
                    // As transport/film.h: each bin holds the mean of its samples' values, a bin
                    // without a sample is interpolated linearly between its nearest sampled
                    // neighbours (held flat beyond the first and last).
                    const double range = max_nm - min_nm;
                    for (int s = 0; s < spp; ++s) {
                        const double u = rng.uniform();
                        const double path = 1.0 + 0.3 * rng.gauss();  // the path's throughput
                        for (int k = 0; k < 4; ++k) {
                            const double l = min_nm + std::fmod(u + 0.25 * k, 1.0) * range;
                            const int b = binning.binOf(l);
                            v[b] += static_cast<float>(shade * path * at(x, l));
                            count[b] += 1;
                        }
                    }
                    const int bins = static_cast<int>(n);
                    int previous = -1;
                    for (int b = 0; b < bins; ++b) {
                        if (count[b] == 0) continue;
                        v[b] /= static_cast<float>(count[b]);
                        for (int e = previous + 1; e < b; ++e)
                            v[e] = previous < 0
                                       ? v[b]
                                       : v[previous] + (v[b] - v[previous]) * float(e - previous) /
                                                           float(b - previous);
                        previous = b;
                    }
                    for (int e = previous + 1; e < bins; ++e)
                        v[e] = previous < 0 ? 0.0f : v[previous];
                    std::fill(count.begin(), count.end(), 0);
                }
                double sum = 0;
                for (std::size_t b = 0; b < n; ++b) sum += v[b];
                const std::size_t p = static_cast<std::size_t>(y) * width + x;
                for (ImagePlane* plane : planes)
                    plane->values[p] = static_cast<float>(sum * (1.0 + 0.1 * rng.uniform()));
            }
        }
    };
    std::vector<std::thread> pool;
    const int t = std::max(1, threads);
    for (int i = 0; i < t; ++i) pool.emplace_back(rows, height * i / t, height * (i + 1) / t);
    for (auto& th : pool) th.join();
    return img;
}

double peakResident_MB() {
    std::ifstream in("/proc/self/status");
    std::string line;
    while (std::getline(in, line))
        if (line.rfind("VmHWM:", 0) == 0) return std::atof(line.c_str() + 6) / 1024.0;
    return 0;
}

std::vector<std::string> split(const std::string& s) {
    std::vector<std::string> out;
    std::stringstream in(s);
    for (std::string item; std::getline(in, item, ',');) out.push_back(item);
    return out;
}

}  // namespace

int main(int argc, char** argv) {
    int width = 1920, height = 1080, spp = 16, threads = 0;
    double bin_nm = 1.0;
    std::string dir = fs::temp_directory_path().string();
    std::string only = "none,rle,zips,zip,piz", zip_levels = "1,4", tiles = "0", input;
    bool verify = false;
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        auto value = [&] { return bench::valueOf(argc, argv, i); };
        if (a == "--width")
            width = bench::intArg(a, value());
        else if (a == "--height")
            height = bench::intArg(a, value());
        else if (a == "--bin-nm")
            bin_nm = bench::positiveArg(a, value());
        else if (a == "--spp")
            spp = bench::intArg(a, value(), 0);
        else if (a == "--threads")
            threads = bench::intArg(a, value(), 0);
        else if (a == "--dir")
            dir = value();
        else if (a == "--only")
            only = value();
        else if (a == "--zip-levels")
            zip_levels = value();
        else if (a == "--tile")
            tiles = value();
        else if (a == "--verify")
            verify = true;
        else if (a == "--input")
            input = value();
        else
            bench::badArgument(a,
                               "unknown option (see the usage at the top of bench_exr_write.cpp)");
    }
    // Every list checked before the image is made and anything written.
    const std::vector<int> zip_level_list = bench::intListArg("--zip-levels", zip_levels, 1);
    for (int level : zip_level_list)
        if (level > 9) bench::badArgument("--zip-levels", "zlib levels are 1 .. 9");
    const std::vector<int> tile_list = bench::intListArg("--tile", tiles, 0);
    const std::pair<const char*, ExrCompression> all[] = {{"none", ExrCompression::None},
                                                          {"rle", ExrCompression::Rle},
                                                          {"zips", ExrCompression::Zips},
                                                          {"zip", ExrCompression::Zip},
                                                          {"piz", ExrCompression::Piz}};
    std::vector<std::pair<std::string, ExrCompression>> compressions;
    if (only.empty() || only.back() == ',')
        bench::badArgument("--only", "'" + only + "' is not a list of compressions");
    for (const std::string& name : split(only)) {
        const auto known = std::find_if(std::begin(all), std::end(all),
                                        [&](const auto& entry) { return name == entry.first; });
        if (known == std::end(all))
            bench::badArgument(
                "--only", "unknown compression '" + name + "' (known: none, rle, zips, zip, piz)");
        compressions.push_back({name, known->second});
    }
    const int workers =
        threads > 0 ? threads : static_cast<int>(std::thread::hardware_concurrency());
    const auto t0 = Clock::now();
    const SpectralImage img = input.empty() ? syntheticImage(width, height, bin_nm, spp, workers)
                                            : readSpectralExr(input);
    width = img.width(), height = img.height();
    const double raw_MB =
        (img.spectralData().size() + img.planes().size() * img.pixelCount()) * 4.0 / 1e6;
    std::printf(
        "%dx%d, %zu bins of %.3g nm, %s, %zu planes: %.0f MB of float pixels "
        "(made in %.1f s), %d threads, peak resident %.0f MB\n",
        width, height, img.binCount(), img.bins().width_nm[0],
        !input.empty() ? input.c_str()
        : spp > 0      ? (std::to_string(spp) + " spp render-like").c_str()
                       : "dense",
        img.planes().size(), raw_MB, std::chrono::duration<double>(Clock::now() - t0).count(),
        workers, peakResident_MB());
    std::printf("%-6s %-5s %-6s %9s %9s %9s %9s %9s %s\n", "comp", "level", "layout", "seconds",
                "cpu s", "MB", "MB/s", "peak MB", verify ? "bit-exact" : "");

    const fs::path path = fs::path(dir) / "bench_exr_write.exr";
    for (const auto& [name, compression] : compressions) {
        const bool zip = compression == ExrCompression::Zip || compression == ExrCompression::Zips;
        for (const int level : zip ? zip_level_list : std::vector<int>{0})
            for (const int tile : tile_list) {
                SpectralExrWriteOptions o;
                o.compression = compression;
                o.zip_level = zip ? level : 1;
                o.threads = threads;
                o.tile_size = tile;
                const auto start = Clock::now();
                const double cpu0 = bench::processCpu_s();
                writeSpectralExr(path.string(), img, o);
                const double s = std::chrono::duration<double>(Clock::now() - start).count();
                const double cpu = bench::processCpu_s() - cpu0;
                const double MB = fs::file_size(path) / 1e6;
                const double peak_MB = peakResident_MB();  // before reading back
                std::string exact;
                if (verify) {
                    const SpectralImage back = readSpectralExr(path.string());
                    bool same = back.spectralData().size() == img.spectralData().size() &&
                                std::memcmp(back.spectralData().data(), img.spectralData().data(),
                                            img.spectralData().size() * 4) == 0;
                    for (const auto& p : img.planes()) {
                        const ImagePlane* q = back.findPlane(p.name);
                        same = same && q &&
                               std::memcmp(q->values.data(), p.values.data(),
                                           p.values.size() * 4) == 0;
                    }
                    exact = same ? "yes" : "NO";
                }
                char level_text[16] = "-", layout[16] = "scan";
                if (zip) std::snprintf(level_text, sizeof level_text, "%d", level);
                if (tile > 0) std::snprintf(layout, sizeof layout, "t%d", tile);
                std::printf("%-6s %-5s %-6s %9.2f %9.2f %9.0f %9.0f %9.0f %s\n", name.c_str(),
                            level_text, layout, s, cpu, MB, raw_MB / s, peak_MB, exact.c_str());
                std::fflush(stdout);
                fs::remove(path);
            }
    }
    return 0;
}

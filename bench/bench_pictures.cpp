// Time to build and write the PNGs `candela render` writes for the shipped Cornell box: the
// display picture, the false-colour map with its legend and the floor's lux map, and the display
// picture scaled up to 1920 x 1080 (nearest pixel) to show how writing grows with size.
// Never asserted anywhere.
//
//   build/candela render data/scenes/cornell.json   (in a scratch folder: cornell.exr, ...)
//   build/bench/bench_pictures FOLDER [--repeat N]
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

#include "bench_args.h"
#include "picture_io/display_picture.h"
#include "picture_io/falsecolor.h"
#include "picture_io/lux_map.h"
#include "picture_io/png_writer.h"
#include "picture_io/spectral_exr.h"

using namespace candela;
using Clock = std::chrono::steady_clock;

namespace {

// Median wall time of `repeat` calls, in ms.
double medianMs(int repeat, const std::function<void()>& f) {
    std::vector<double> ms;
    for (int i = 0; i < repeat; ++i) {
        const auto t0 = Clock::now();
        f();
        ms.push_back(std::chrono::duration<double, std::milli>(Clock::now() - t0).count());
    }
    std::sort(ms.begin(), ms.end());
    return ms[ms.size() / 2];
}

Rgb8Image scaledNearest(const Rgb8Image& in, int width, int height) {
    Rgb8Image out{width, height,
                  std::vector<std::uint8_t>(static_cast<size_t>(width) * height * 3)};
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) {
            const int sx = x * in.width / width, sy = y * in.height / height;
            std::copy_n(&in.rgb[(static_cast<size_t>(sy) * in.width + sx) * 3], 3,
                        &out.rgb[(static_cast<size_t>(y) * width + x) * 3]);
        }
    return out;
}

}  // namespace

int main(int argc, char** argv) {
    if (argc < 2) {
        std::fprintf(stderr, "usage: bench_pictures FOLDER [--repeat N]\n");
        return 2;
    }
    const std::filesystem::path dir = argv[1];
    int repeat = 50;
    for (int i = 2; i < argc; ++i) {
        if (std::string(argv[i]) == "--repeat")
            repeat = bench::intArg(argv[i], bench::valueOf(argc, argv, i));
        else
            bench::badArgument(argv[i], "unknown option (bench_pictures FOLDER [--repeat N])");
    }

    SpectralImage image;
    nlohmann::json sensors;
    try {
        image = readSpectralExr((dir / "cornell.exr").string());
        const std::filesystem::path sensors_path = dir / "cornell.sensors.json";
        std::ifstream sensors_in(sensors_path);
        if (!sensors_in) throw std::runtime_error(sensors_path.string() + ": cannot open");
        sensors = nlohmann::json::parse(sensors_in);
    } catch (const std::exception& e) {
        std::fprintf(stderr, "bench_pictures: %s (render data/scenes/cornell.json first)\n",
                     e.what());
        return 2;
    }

    Rgb8Image picture, falsecolor, luxmap;
    const double picture_ms = medianMs(repeat, [&] {
        picture = displayPicture(image, autoExposure_EV(image.findPlane("Y")->values));
    });
    FalseColorOptions fo;
    fo.unit = "cd/m2";
    const double falsecolor_ms = medianMs(repeat, [&] {
        falsecolor = renderFalseColor(image.findPlane("luminance")->values, image.width(),
                                      image.height(), fo);
    });
    FalseColorOptions lo;
    lo.unit = "lx";
    lo.scale = FalseColorScale::Linear;
    const GridValues grid = gridFromSensorJson(sensors, "floor", "illuminance_lx", "sensors");
    const double luxmap_ms = medianMs(repeat, [&] { luxmap = renderLuxMap(grid, lo); });
    const Rgb8Image large = scaledNearest(picture, 1920, 1080);

    const std::filesystem::path out = std::filesystem::temp_directory_path() / "bench_pictures";
    std::filesystem::create_directories(out);
    struct Item {
        const char* name;
        const Rgb8Image* img;
        double build_ms;
    };
    const Item items[] = {{"cornell.png", &picture, picture_ms},
                          {"cornell.falsecolor.png", &falsecolor, falsecolor_ms},
                          {"cornell.floor.lux.png", &luxmap, luxmap_ms},
                          {"cornell_1920x1080.png", &large, 0}};
    std::printf("%-24s %11s %9s %9s %9s\n", "picture", "size", "build ms", "write ms", "bytes");
    for (const Item& it : items) {
        const std::string path = (out / it.name).string();
        const double write_ms = medianMs(repeat, [&] { writePng(path, *it.img); });
        char size[32];
        std::snprintf(size, sizeof size, "%dx%d", it.img->width, it.img->height);
        std::printf("%-24s %11s %9.3f %9.3f %9ju\n", it.name, size, it.build_ms, write_ms,
                    static_cast<std::uintmax_t>(std::filesystem::file_size(path)));
    }
    std::printf("(median of %d; files in %s)\n", repeat, out.string().c_str());
    return 0;
}

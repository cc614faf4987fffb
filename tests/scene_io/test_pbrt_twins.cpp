// Twin renders: pbrt-v4 scenes imported and rendered by Candela against the mean luminance that
// pbrt-v4's own numbers imply (its source read by hand, derivations in each test), and against
// the mean of a picture pbrt-v4 rendered (tests/data/scene_io/pbrt/README.md).
//
// Units (scene_io/pbrt_scene.h): pbrt-v4's int ybar L dl is Candela's luminance in cd/m2, so a
// pbrt-v4 film value Y (sensor cie1931, iso 100, exposure 1: PixelSensor::ToSensorRGB averages
// ybar(l) L(l) / pdf(l), with no 1 / int ybar) is the expected Candela luminance directly.
#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <string>

#include "picture_io/image_file.h"
#include "scene_io/pbrt_scene.h"
#include "scene_io/scene_loader.h"
#include "transport/renderer.h"

using namespace candela;
namespace fs = std::filesystem;

namespace {

const fs::path kDir = fs::path(CANDELA_TEST_DATA_DIR) / "scene_io" / "pbrt";

struct MeanLuminance {
    double mean = 0, standard_error = 0;
};

// Mean over the picture of the per-pixel luminance (cd/m2), and its standard error from the
// pixel-to-pixel scatter (an upper bound on the Monte Carlo error of the mean: the picture's own
// structure adds to the scatter).
MeanLuminance renderMean(const LoadedScene& s, int spp, uint64_t seed = 1) {
    const CameraSpec& c = *s.camera;
    const PerspectiveCamera camera(c.from, c.to, c.up, c.fov_deg, c.width, c.height);
    const SpectralEstimator estimator(s.spectral.min_nm, s.spectral.max_nm, 10);
    Film film(c.width, c.height, estimator);
    PathSettings path;
    path.max_depth = s.max_depth;
    path.sampler = s.sampler;
    renderCamera(*s.scene, camera, path, spp, seed, 0, film);
    double sum = 0, sum2 = 0;
    const int n = c.width * c.height;
    for (int y = 0; y < c.height; ++y)
        for (int x = 0; x < c.width; ++x) {
            const double v = film.value(x, y, SpectralEstimator::kPhotometric);
            sum += v, sum2 += v * v;
        }
    MeanLuminance m;
    m.mean = sum / n;
    m.standard_error = std::sqrt(std::max(0.0, sum2 / n - m.mean * m.mean) / (n - 1));
    return m;
}

LoadedScene loadText(const std::string& text) {
    const PbrtImport imported = importPbrtText(text, "twin.pbrt", kDir.string());
    return loadSceneFromDocument(imported.document(), kDir.string());
}

}  // namespace

TEST_CASE("pbrt twin: the pbrt-v4 Cornell fixture renders to the mean of pbrt-v4's own EXR",
          "[pbrt][twin]") {
    // pbrt-v4 wrote R, G, B (linear sRGB primaries: Y = 0.2126 R + 0.7152 G + 0.0722 B exactly,
    // the sRGB luminance row) from its cie1931 sensor, i.e. Y = int ybar L dl per pixel; that is
    // the expected luminance in cd/m2 (16 spp, so its mean has a Monte Carlo error of its own).
    const ImageFile pbrt = readImageFile((kDir / "pbrt-v4_cornell_spectral.exr").string());
    REQUIRE(pbrt.width == 48);
    REQUIRE(pbrt.height == 32);
    double sum = 0, sum2 = 0;
    const int n = pbrt.width * pbrt.height;
    for (int y = 0; y < pbrt.height; ++y)
        for (int x = 0; x < pbrt.width; ++x) {
            const float* p = pbrt.at(x, y);
            const double Y = 0.2126 * p[0] + 0.7152 * p[1] + 0.0722 * p[2];
            sum += Y, sum2 += Y * Y;
        }
    const double pbrt_mean = sum / n;
    const double pbrt_se = std::sqrt((sum2 / n - pbrt_mean * pbrt_mean) / (n - 1));

    const LoadedScene s = loadScene((kDir / "pbrt-v4_cornell_spectral.pbrt").string());
    const MeanLuminance ours = renderMean(s, 256);
    const double sigma = std::hypot(pbrt_se, ours.standard_error);
    INFO("pbrt-v4 " << pbrt_mean << " +- " << pbrt_se << " cd/m2, Candela " << ours.mean << " +- "
                    << ours.standard_error);
    CHECK(std::abs(ours.mean - pbrt_mean) < std::max(0.02 * pbrt_mean, 3 * sigma));
}

// MIP-mapped image textures and ray-cone footprints (scene_io/image_texture.h,
// transport/ray_cone.h), pinned to numbers worked out by hand:
//   - a one-colour texture reads the same spectrum at every level;
//   - a level's texel is the box mean of the 2 x 2 below it (a 4 x 4 grey image);
//   - a quad of known size seen head-on at a known distance through a known camera picks the
//     level log2(texels per pixel), read off as the trilinear blend of a checkerboard texel and
//     the checkerboard's mean;
//   - seen from far, a 1-texel checkerboard renders its mean reflectance, with per-pixel noise far
//     below that of the bilinear (level 0 only) lookup, whose pixel mean is checked against its
//     own standard error;
//   - seen from near, the trilinear lookup is the bilinear one of level 0.
// Scenes: the unit quad textured_quad.obj (u along +x, v along +y, so (u, v) per metre = 1) under
// a dome of 1 W/m2/sr/nm, Lambertian: each camera ray returns the reflectance of its lookup,
// L = rho (the bounce escapes to the dome with weight rho, nothing else in the scene).
#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include "picture_io/png_writer.h"
#include "scene_io/image_texture.h"
#include "scene_io/scene_loader.h"
#include "spectral/constants.h"
#include "spectral/error.h"
#include "spectral/rgb_to_spectrum.h"
#include "support/scratch_dir.h"
#include "transport/renderer.h"

using namespace candela;
namespace fs = std::filesystem;

namespace {

// IEC 61966-2-1: the sRGB code value c / 255 to linear.
double srgbToLinear(int code) {
    const double v = code / 255.0;
    return v <= 0.04045 ? v / 12.92 : std::pow((v + 0.055) / 1.055, 2.4);
}

// Writes an 8-bit PNG (no colour tag) of codes(x, y, channel) into the temporary folder.
template <class Codes>
std::string writeTexture(const std::string& name, int w, int h, Codes codes) {
    Rgb8Image img;
    img.width = w, img.height = h;
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
            for (int k = 0; k < 3; ++k)
                img.rgb.push_back(static_cast<std::uint8_t>(codes(x, y, k)));
    const fs::path& dir = test::processScratchDir("candela-test-mip");
    const std::string path = (dir / name).string();
    writePng(path, img, false);
    return path;
}

LoadedScene quadUnderDome(const std::string& texture_json) {
    const std::string text = R"({"format": "candela/1",
  "materials": {"tex": {"type": "diffuse", "albedo": )" +
                             texture_json + R"(}},
  "shapes": [{"type": "mesh", "file": "textured_quad.obj", "material": "tex"}],
  "lights": [{"type": "dome", "spectrum": "E", "radiance": {"value": 1, "unit": "W/m2/sr/nm"}}]})";
    return loadSceneFromText(text, "mip.json", CANDELA_TEST_DATA_DIR "/scene_io");
}

// The radiance at 550 nm seen by the centre pixel of a 128 x 128 camera with a 90 degree field of
// view at height D above the point (u, v) of the quad, looking straight down, with the camera's
// ray cone: one pixel spans 2 tan(45 deg) D / 128 = D / 64 m there.
double centrePixel(const Scene& scene, double u, double v, double distance_m) {
    const PerspectiveCamera camera({u, v, distance_m}, {u, v, 0}, {0, 1, 0}, 90, 128, 128);
    PathSettings settings;
    settings.max_depth = 4;
    const PathTracer tracer(scene, settings);
    const SampledWavelengths wl = SampledWavelengths::fixed(550);
    auto sampler = Sampler::independent(3, 1, 0);
    return tracer.radiance(camera.generateRay(64, 64), wl, sampler,
                           RayCone{0, camera.pixelSpreadAngle_rad()})[0];
}

}  // namespace

TEST_CASE("MIP: a one-colour texture reads the same spectrum at every level", "[analytic][io]") {
    const std::string path = writeTexture("constant.png", 16, 16, [](int, int, int k) {
        return k == 0 ? 200 : k == 1 ? 40 : 30;
    });
    const SpectrumTextureRef tex = loadImageTexture(path, TextureEncoding::Srgb);
    CHECK(lastImageTextureStats().levels == 5);  // 16, 8, 4, 2, 1
    const Spectrum rho = rgbToReflectance(srgbToLinear(200), srgbToLinear(40), srgbToLinear(30));
    // Footprints from a point through every level (1/16 of the texture is one level-0 texel) to
    // far beyond the coarsest.
    for (double uv_width : {0.0, 0.04, 1.0 / 16, 0.1, 0.25, 0.7, 1.0, 50.0}) {
        ShadingPoint at;
        at.u = 0.3, at.v = 0.7, at.uv_width = uv_width;
        for (double l : {400.0, 480.0, 550.0, 620.0, 700.0}) {
            INFO("uv_width " << uv_width << ", " << l << " nm");
            CHECK(tex->evaluate(at, l) == Approx(rho(l)).margin(2e-6));
        }
    }
}

TEST_CASE("MIP: a level's texel is the box mean of the four below it", "[analytic][io]") {
    // 4 x 4 grey codes 17 k for k = 0 .. 15 row by row, read as linear: rho = k / 15 (flat: the
    // uplift of a grey is the constant spectrum). Level 1's top-left texel is the mean of
    // k = 0, 1, 4, 5: 2.5 / 15 = 1/6; its bottom-right of k = 10, 11, 14, 15: 12.5 / 15 = 5/6;
    // level 2 (1 x 1) the mean of all: 7.5 / 15 = 1/2.
    const std::string path =
        writeTexture("ramp4.png", 4, 4, [](int x, int y, int) { return 17 * (4 * y + x); });
    const SpectrumTextureRef tex = loadImageTexture(path, TextureEncoding::Linear);
    CHECK(lastImageTextureStats().levels == 3);
    CHECK(lastImageTextureStats().texels == 16 + 4 + 1);
    auto read = [&](double u, double v, double uv_width) {
        ShadingPoint at;
        at.u = u, at.v = v, at.uv_width = uv_width;
        return tex->evaluate(at, 550.0);
    };
    // uv_width 1/2 spans two level-0 texels: level log2(0.5 * 4) = 1 exactly, read at the level-1
    // texel centres (u, v) = (1/4, 3/4) (top left) and (3/4, 1/4) (bottom right).
    CHECK(read(0.25, 0.75, 0.5) == Approx(1.0 / 6).margin(1e-6));
    CHECK(read(0.75, 0.25, 0.5) == Approx(5.0 / 6).margin(1e-6));
    CHECK(read(0.25, 0.75, 1.0) == Approx(0.5).margin(1e-6));  // level 2
    // Level 0 at a texel centre: k = 4 y + x for column 1, row 2 from the top: 9 / 15.
    CHECK(read(1.5 / 4, 1 - 2.5 / 4, 0.0) == Approx(9.0 / 15).margin(1e-6));
    // Half way between levels 1 and 2 (uv_width = 2^1.5 / 4) at level 1's top-left texel centre:
    // the blend (1/6 + 1/2) / 2 = 1/3.
    CHECK(read(0.25, 0.75, std::pow(2.0, 1.5) / 4) == Approx(1.0 / 3).margin(1e-6));
}

TEST_CASE("MIP: the level of a head-on quad is log2 of the texels per pixel", "[analytic][io]") {
    // checker64.png: 64 x 64 texels, sRGB greys 50 and 200 by (column + row) parity, on the 1 m
    // quad: 64 texels per metre. From the camera of centrePixel() at distance D a pixel spans
    // D / 64 m = D texels, so the level is log2(D). Level 0 at the centre of texel column 32, row
    // 31 (odd parity: code 200) reads rho_200; every coarser level reads the mean m of the two
    // greys (each of their texels averages 2 + 2 squares); trilinear: L = rho_200 - (rho_200 - m)
    // log2(D) for 1 <= D <= 2. The cone's width is the pixel's angle times D, atan(1/64) D
    // rather than D / 64: log2 of the ratio is -1.2e-4, 3e-5 in L.
    const LoadedScene s = quadUnderDome(R"({"texture": "checker64.png", "encoding": "sRGB"})");
    const double rho200 = srgbToLinear(200), m = 0.5 * (srgbToLinear(50) + srgbToLinear(200));
    const double u = 32.5 / 64, v = 1 - 31.5 / 64;
    for (double level : {0.25, 0.5, 0.75}) {
        const double d = std::pow(2.0, level);
        INFO("D = " << d << " m, level " << level);
        CHECK(centrePixel(*s.scene, u, v, d) == Approx(rho200 - (rho200 - m) * level).margin(1e-4));
    }
    // Beyond 2 m (level 1, less the 1.2e-4 above), up to beyond the whole texture (D = 64 spans
    // it in one pixel), it reads m.
    for (double d : {2.1, 8.0, 100.0})
        CHECK(centrePixel(*s.scene, u, v, d) == Approx(m).margin(1e-5));
}

TEST_CASE("MIP: near views read level 0 bilinearly, as the bilinear filter does",
          "[analytic][io]") {
    // Closer than 1 m a pixel spans less than a texel (level < 0, clamped to 0). At (wx, wy) =
    // (0.25, 0.1) texels right of and below the centre of texel column 32, row 31 (code 200),
    // the bilinear mix of it, its right and lower neighbours (code 50) and the diagonal one
    // (200): rho_200 ((1 - wx)(1 - wy) + wx wy) + rho_50 (wx (1 - wy) + (1 - wx) wy).
    const LoadedScene tri = quadUnderDome(R"({"texture": "checker64.png", "encoding": "sRGB"})");
    const LoadedScene bil =
        quadUnderDome(R"({"texture": "checker64.png", "encoding": "sRGB", "filter": "bilinear"})");
    const double wx = 0.25, wy = 0.1;
    const double expected = srgbToLinear(200) * ((1 - wx) * (1 - wy) + wx * wy) +
                            srgbToLinear(50) * (wx * (1 - wy) + (1 - wx) * wy);
    const double u = (32.5 + wx) / 64, v = 1 - (31.5 + wy) / 64;
    for (double d : {0.05, 0.5, 0.99}) {
        INFO("D = " << d << " m");
        CHECK(centrePixel(*tri.scene, u, v, d) == Approx(expected).margin(2e-5));
        CHECK(centrePixel(*bil.scene, u, v, d) == Approx(expected).margin(2e-5));
    }
    // The bilinear filter ignores the footprint: from far it still reads level 0.
    CHECK(centrePixel(*bil.scene, u, v, 50.0) == Approx(expected).margin(2e-5));
}

TEST_CASE("MIP: a 1-texel checkerboard seen from far renders its mean, nearly without noise",
          "[statistical][io]") {
    // The 8 x 8 camera 10 m above the quad's centre sees 0.8 m of it (tan(fov / 2) = 0.04): a
    // pixel spans 0.1 m = 6.4 texels (level 2.68, whose texels all hold the mean m). 16 samples
    // a pixel, fixed seed. With trilinear MIP mapping every lookup is m: every pixel reads m to
    // float rounding. With the bilinear filter a lookup at a uniform point of the checkerboard is
    // m +- (rho_200 - rho_50) / 2 (1 - 2 wx)(1 - 2 wy), standard deviation
    // (rho_200 - rho_50) / 2 / 3 = 0.091 per sample; the image mean must still be m within 4
    // standard errors, and the spread of its pixels is far above the MIP-mapped one's.
    const double m = 0.5 * (srgbToLinear(50) + srgbToLinear(200));
    auto render = [&](const std::string& filter) {
        const LoadedScene s = quadUnderDome(
            R"({"texture": "checker64.png", "encoding": "sRGB", "filter": ")" + filter + R"("})");
        const double fov_deg = 2 * std::atan(0.04) / kRadiansPerDegree;
        const PerspectiveCamera camera({0.5, 0.5, 10}, {0.5, 0.5, 0}, {0, 1, 0}, fov_deg, 8, 8);
        const SpectralEstimator estimator(s.spectral.min_nm, s.spectral.max_nm, 10);
        Film film(8, 8, estimator);
        PathSettings settings;
        settings.max_depth = 4;
        renderCamera(*s.scene, camera, settings, 16, 11, 1, film);
        // Each pixel: the mean of its spectral bins (flat spectra read rho in every bin).
        std::vector<double> pixels;
        for (int y = 0; y < 8; ++y)
            for (int x = 0; x < 8; ++x) {
                double sum = 0;
                for (int b = 0; b < film.binning().count(); ++b) sum += film.spectral(x, y)[b];
                pixels.push_back(sum / film.binning().count());
            }
        return pixels;
    };
    auto stats = [](const std::vector<double>& p, double* mean, double* spread) {
        double s = 0, s2 = 0;
        for (double x : p) s += x, s2 += x * x;
        *mean = s / p.size();
        *spread =
            std::sqrt(std::max(0.0, s2 / p.size() - *mean * *mean) * p.size() / (p.size() - 1));
    };
    double mip_mean, mip_spread, bil_mean, bil_spread;
    stats(render("trilinear"), &mip_mean, &mip_spread);
    stats(render("bilinear"), &bil_mean, &bil_spread);
    INFO("m = " << m << "; trilinear: mean " << mip_mean << ", pixel spread " << mip_spread
                << "; bilinear: mean " << bil_mean << ", pixel spread " << bil_spread);
    CHECK(mip_mean == Approx(m).margin(1e-5));
    CHECK(mip_spread < 1e-5);
    CHECK(std::abs(bil_mean - m) <= 4 * bil_spread / std::sqrt(64.0));
    CHECK(bil_spread > 100 * std::max(mip_spread, 1e-6));
}

TEST_CASE("MIP: an unknown texture filter names the key", "[io]") {
    try {
        quadUnderDome(R"({"texture": "checker64.png", "encoding": "sRGB", "filter": "ewa2"})");
        FAIL("no InputError");
    } catch (const InputError& e) {
        CHECK_THAT(e.what(), Catch::Contains("filter"));
        CHECK_THAT(e.what(), Catch::Contains("ewa2"));
    }
}

TEST_CASE("every distinct colour of a texture is fitted once and read back at its texel",
          "[analytic][io]") {
    // 256 x 256 texels, codes (x, y, 77): 65 536 distinct colours, enough to make the table of
    // distinct colours (scene_io/image_texture.cpp) grow twice past its first 65 536 slots, and
    // every one must come back as its own colour. Level 0 only (bilinear): the count is exact.
    const std::string path = writeTexture("gradient256.png", 256, 256, [](int x, int y, int k) {
        return k == 0 ? x : k == 1 ? y : 77;
    });
    const SpectrumTextureRef tex =
        loadImageTexture(path, TextureEncoding::Srgb, {1, 1, 1}, TextureFilter::Bilinear);
    CHECK(lastImageTextureStats().texels == 65536);
    CHECK(lastImageTextureStats().distinct_colours == 65536);
    // At a texel centre the bilinear weights are (1, 0, 0, 0): the texel's own uplift, that of
    // the IEC 61966-2-1 decoded codes, here compared at 450, 550 and 650 nm.
    for (int x : {0, 1, 100, 254, 255})
        for (int y : {0, 37, 128, 255}) {
            ShadingPoint at;
            at.u = (x + 0.5) / 256, at.v = 1 - (y + 0.5) / 256;
            const Spectrum expected =
                rgbToReflectance(srgbToLinear(x), srgbToLinear(y), srgbToLinear(77));
            for (double nm : {450.0, 550.0, 650.0}) {
                INFO("texel (" << x << ", " << y << ") at " << nm << " nm");
                CHECK(tex->evaluate(at, nm) == Approx(expected(nm)).margin(2e-5));
            }
        }
    // The same image with its pyramid: 9 levels, 87 381 texels; the coarser levels' means are new
    // colours except where a level repeats one (the 1 x 1 mean is not among the codes).
    const SpectrumTextureRef mip = loadImageTexture(path, TextureEncoding::Srgb);
    CHECK(lastImageTextureStats().levels == 9);
    CHECK(lastImageTextureStats().texels == 87381);
    CHECK(lastImageTextureStats().distinct_colours > 65536);
    CHECK(lastImageTextureStats().distinct_colours <= 87381);
    // And repeats are fitted once: 4 colours in 64 x 64 texels (2 x 2 blocks of 32 x 32).
    const std::string four = writeTexture("four.png", 64, 64, [](int x, int y, int k) {
        return 40 * (k + 1) + 60 * (x / 32) + 30 * (y / 32);
    });
    loadImageTexture(four, TextureEncoding::Srgb, {1, 1, 1}, TextureFilter::Bilinear);
    CHECK(lastImageTextureStats().distinct_colours == 4);
}

TEST_CASE("MIP: after a mirror the cone goes on widening over the whole path", "[analytic][io]") {
    // The checkerboard quad of the test above seen through a flat mirror: the camera looks along
    // +x at a small mirror (2 cm, n = 1, k = 1000: R = 1 - 4e-6 at 45 deg) tilted 45 deg at height
    // H = 0.6 m above the quad point (u, v), which sends the centre ray straight down onto it.
    // The cone reaches the mirror D1 from the camera and goes on with its spread unchanged (a flat
    // mirror neither focuses nor spreads), so it meets the quad head-on with the width of a path
    // of D1 + H: level log2(D1 + H), read as above, L = rho_200 - (rho_200 - m) log2(D1 + H).
    // Restarting the cone at the mirror would read level log2(0.6) -> 0 (rho_200), a difference
    // of 0.27 per level. The mirror hides 2.5e-4 of the quad point's cosine-weighted dome and
    // shows it the dome again by reflection.
    const double rho200 = srgbToLinear(200), m = 0.5 * (srgbToLinear(50) + srgbToLinear(200));
    const double u = 32.5 / 64, v = 1 - 31.5 / 64, h = 0.6, s = 0.02;
    const double a = s / std::sqrt(2.0);
    // edge_u x edge_v = (0, s, 0) x (a, 0, -a) = -s a (1, 0, 1): the mirror faces -x and down.
    std::ostringstream mirror;
    mirror.precision(17);
    mirror << R"({"type": "rectangle", "material": "mirror", "origin": [)" << u - 0.5 * a << ", "
           << v - 0.5 * s << ", " << h + 0.5 * a << R"(], "edge_u": [0, )" << s
           << R"(, 0], "edge_v": [)" << a << ", 0, " << -a << "]}";
    const std::string text = R"({"format": "candela/1",
  "materials": {"tex": {"type": "diffuse", "albedo": {"texture": "checker64.png", "encoding": "sRGB"}},
                "mirror": {"type": "conductor", "eta": 1, "k": 1000}},
  "shapes": [{"type": "mesh", "file": "textured_quad.obj", "material": "tex"}, )" +
                             mirror.str() + R"(],
  "lights": [{"type": "dome", "spectrum": "E", "radiance": {"value": 1, "unit": "W/m2/sr/nm"}}]})";
    const LoadedScene scene =
        loadSceneFromText(text, "mirror.json", CANDELA_TEST_DATA_DIR "/scene_io");
    PathSettings settings;
    settings.max_depth = 4;
    const PathTracer tracer(*scene.scene, settings);
    const SampledWavelengths wl = SampledWavelengths::fixed(550);
    for (double level : {0.25, 0.5, 0.75}) {
        const double d1 = std::pow(2.0, level) - h;
        const PerspectiveCamera camera({u - d1, v, h}, {u, v, h}, {0, 0, 1}, 90, 128, 128);
        auto sampler = Sampler::independent(3, 1, 0);
        const double got = tracer.radiance(camera.generateRay(64, 64), wl, sampler,
                                           RayCone{0, camera.pixelSpreadAngle_rad()})[0];
        INFO("D1 = " << d1 << " m, H = " << h << " m, level " << level);
        CHECK(got == Approx(rho200 - (rho200 - m) * level).margin(2e-4));
    }
}

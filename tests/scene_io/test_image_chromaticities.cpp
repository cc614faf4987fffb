// Environment maps and reflectance textures from files that declare their own primaries (the
// OpenEXR `chromaticities` attribute; picture_io/image_primaries.h): each pixel's linear RGB is
// taken to linear Rec.709 (Bradford to D65) before the uplift. Files written here with OpenEXR's
// own attribute (tests/support/exr_test_writer.h). Expected numbers from published matrices only
// (scripts/chromaticities_expected.py prints them):
//   AP1 -> XYZ            Academy S-2014-004 (ACEScg; the AP1 primaries of TB-2014-004)
//   Bradford              Lam (1985), ACES white (0.32168, 0.33767) -> D65 (0.3127, 0.3290)
//   Rec.709 RGB -> XYZ    IEC 61966-2-1 (4 decimals), XYZ -> RGB its published inverse
//   BT.2020 -> BT.709     ITU-R BT.2087-0 (4 decimals)
// ACEScg (0.6, 0.4, 0.25) -> XYZ (D65) (0.4851325, 0.4448363, 0.2705862);
// ACEScg (0.2, 0.5, 0.8)  -> XYZ (D65) (0.3305514, 0.4370947, 0.8740646), outside Rec.709 (R < 0);
// ACEScg (0.1, 0.8, 0.1)  -> XYZ (D65) (0.1848109, 0.5720380, 0.1098641), outside Rec.709;
// BT.2020 (0.5, 0.4, 0.3) -> BT.709 (0.57337, 0.38837, 0.28627).
#include <array>
#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <string>

#include "scene_io/image_texture.h"
#include "scene_io/scene_environment.h"
#include "scene_io/scene_loader.h"
#include "spectral/colorimetry.h"
#include "spectral/error.h"
#include "spectral/named_spectra.h"
#include "spectral/rgb_illuminant_table.h"
#include "support/exr_test_writer.h"
#include "support/published_chromaticities.h"
#include "support/scratch_dir.h"

using namespace candela;
using Catch::Contains;
namespace fs = std::filesystem;
using namespace candela::test;

namespace {

const fs::path& tmpDir() { return test::processScratchDir("candela-test-chromaticities"); }

// A w x h float OpenEXR of one colour with the given chromaticities (none when empty); returns
// its file name in tmpDir().
std::string writeConstant(const std::string& name, std::array<float, 3> rgb,
                          const std::vector<float>& chromaticities, int w = 8, int h = 4) {
    ExrTestPart part;
    part.width = w, part.height = h;
    const size_t n = static_cast<size_t>(w) * h;
    part.channels = {{"R", std::vector<float>(n, rgb[0])},
                     {"G", std::vector<float>(n, rgb[1])},
                     {"B", std::vector<float>(n, rgb[2])}};
    if (!chromaticities.empty()) part.float_attributes["chromaticities"] = chromaticities;
    writeTestExr((tmpDir() / name).string(), {part});
    return name;
}

std::string pathOf(const std::string& name) { return (tmpDir() / name).string(); }

// XYZ (white Y = 1) of a linear Rec.709 rgb by IEC 61966-2-1's published matrix.
std::array<double, 3> xyzIec709(const float* rgb) {
    const double m[3][3] = {
        {0.4124, 0.3576, 0.1805}, {0.2126, 0.7152, 0.0722}, {0.0193, 0.1192, 0.9505}};
    std::array<double, 3> xyz{};
    for (int i = 0; i < 3; ++i) xyz[i] = m[i][0] * rgb[0] + m[i][1] * rgb[1] + m[i][2] * rgb[2];
    return xyz;
}

// A spectrum from a function of wavelength.
template <class F>
Spectrum spectrumOf(F f) {
    struct Fn final : SpectrumFunction {
        explicit Fn(F g) : g_(g) {}
        double value(double l) const override { return g_(l); }
        F g_;
    };
    return Spectrum(std::make_shared<Fn>(f));
}

// The colour (XYZ, D65 white Y = 1) of a reflectance spectrum under D65, as Candela defines an
// uplift's colour (rgb_illuminant_table.h, rgb_to_spectrum.h).
XYZ colourUnderD65(const Spectrum& reflectance) {
    const XYZ xyz = reflectiveXYZ(reflectance, namedSpectrum("D65"));
    return {xyz.X / 100, xyz.Y / 100, xyz.Z / 100};
}

void requireSceneError(const std::string& text, std::initializer_list<std::string> parts) {
    try {
        loadSceneFromText(text, "chroma.json", tmpDir().string());
        FAIL("no InputError");
    } catch (const InputError& e) {
        INFO(e.what());
        for (const auto& p : parts) CHECK_THAT(e.what(), Contains(p));
    }
}

std::string environmentScene(const std::string& file, const std::string& extra = "") {
    return R"({"format": "candela/1",
"lights": [
{"type": "environment", "file": ")" +
           file + R"(", )" + extra + R"("radiance": {"value": 1, "unit": "cd/m2"}}]})";
}

std::string textureScene(const std::string& file) {
    return R"({"format": "candela/1",
"materials": {"tex": {"type": "diffuse",
  "albedo": {"texture": ")" +
           file + R"(", "encoding": "linear"}}},
"shapes": [{"type": "mesh", "file": ")" +
           std::string(CANDELA_TEST_DATA_DIR) +
           R"(/scene_io/textured_quad.obj", "material": "tex"}]})";
}

}  // namespace

TEST_CASE("environment map tagged ACEScg: pixels Bradford-adapted to Rec.709", "[analytic][io]") {
    const std::string f = writeConstant("acescg.exr", {0.6f, 0.4f, 0.25f}, kAp1);
    std::string converted_from;
    const EnvironmentImage im = readEnvironmentImage(pathOf(f), &converted_from);
    CHECK_THAT(converted_from, Contains("0.713") && Contains("0.32168"));
    // Every pixel, through IEC's Rec.709 -> XYZ, is Bradford x AP1->XYZ x rgb.
    const double expected[3] = {0.4851325, 0.4448363, 0.2705862};
    for (int p = 0; p < im.width * im.height; ++p) {
        const std::array<double, 3> xyz = xyzIec709(&im.rgb[3 * p]);
        for (int i = 0; i < 3; ++i) CHECK(xyz[i] == Approx(expected[i]).margin(1.5e-4));
    }
    // Read as Rec.709 (the old behaviour) it would be far off: the test tells them apart.
    const float as_stored[3] = {0.6f, 0.4f, 0.25f};
    CHECK(std::abs(xyzIec709(as_stored)[0] - expected[0]) > 0.02);

    // The uplifted emission spectrum (the light's s / D65) has that colour, to the table's fit.
    const RgbIlluminantTable& table = RgbIlluminantTable::instance();
    const RgbIlluminantBlend b = table.blend(im.rgb[0], im.rgb[1], im.rgb[2]);
    const XYZ colour =
        colourUnderD65(spectrumOf([&](double l) { return table.reflectanceFactor(b, l); }));
    CHECK(colour.X == Approx(expected[0]).margin(6e-4));
    CHECK(colour.Y == Approx(expected[1]).margin(6e-4));
    CHECK(colour.Z == Approx(expected[2]).margin(6e-4));

    // The map's luminance, sensor-free: its upper-hemisphere illuminance against a white map's
    // (rgb (1, 1, 1) is D65 either way) is Y = 0.4448363.
    const EnvironmentImage white =
        readEnvironmentImage(pathOf(writeConstant("white.exr", {1, 1, 1}, {})));
    const double e =
        environmentUpperIlluminance(im, EnvironmentMapping::LatLong, 360, 830).photometric_lx;
    const double e_white =
        environmentUpperIlluminance(white, EnvironmentMapping::LatLong, 360, 830).photometric_lx;
    CHECK(e / e_white == Approx(expected[1]).epsilon(1e-3));
    // ACEScg white is D65 white: (1, 1, 1) -> (1, 1, 1).
    const EnvironmentImage aces_white =
        readEnvironmentImage(pathOf(writeConstant("acescg-white.exr", {1, 1, 1}, kAp1)));
    for (float v : aces_white.rgb) CHECK(v == Approx(1).margin(1e-6));
}

TEST_CASE("environment map tagged BT.2020: the BT.2087 matrix", "[analytic][io]") {
    const EnvironmentImage im =
        readEnvironmentImage(pathOf(writeConstant("bt2020.exr", {0.5f, 0.4f, 0.3f}, kBt2020)));
    const double expected[3] = {0.57337, 0.38837, 0.28627};
    for (int c = 0; c < 3; ++c) CHECK(im.rgb[c] == Approx(expected[c]).margin(1e-4));
}

TEST_CASE("environment map untagged or tagged Rec.709 reads exactly as stored", "[io]") {
    // Values no conversion would leave alone (negative, above 1, tiny).
    const std::array<float, 3> rgb = {3.25f, -0.125f, 1e-5f};
    const EnvironmentImage plain =
        readEnvironmentImage(pathOf(writeConstant("plain.exr", rgb, {})));
    const EnvironmentImage rec =
        readEnvironmentImage(pathOf(writeConstant("rec709.exr", rgb, kRec709)));
    std::string converted_from = "not cleared";
    readEnvironmentImage(pathOf("rec709.exr"), &converted_from);
    CHECK(converted_from.empty());
    REQUIRE(plain.rgb.size() == rec.rgb.size());
    for (size_t i = 0; i < plain.rgb.size(); ++i) {
        CHECK(plain.rgb[i] == rgb[i % 3]);
        CHECK(rec.rgb[i] == rgb[i % 3]);
    }
}

TEST_CASE("environment map outside Rec.709 after conversion follows clamp_negative", "[io]") {
    // ACEScg (0.2, 0.5, 0.8) is XYZ (0.3305514, 0.4370947, 0.8740646): IEC's XYZ -> Rec.709 row R
    // (3.2406, -1.5372, -0.4986) gives R = -0.03653, so the loader's rule for negative pixels
    // applies: an error naming the pixel and the file's primaries, or 0 with clamp_negative.
    const std::string f = writeConstant("acescg-blue.exr", {0.2f, 0.5f, 0.8f}, kAp1);
    const EnvironmentImage im = readEnvironmentImage(pathOf(f));
    CHECK(im.rgb[0] ==
          Approx(3.2406 * 0.3305514 - 1.5372 * 0.4370947 - 0.4986 * 0.8740646).margin(3e-4));
    requireSceneError(
        environmentScene(f),
        {"chroma.json:3", "lights[0].file", "acescg-blue.exr", "pixel (0, 0) has R = -0.03",
         "converted from the file's primaries R (0.713, 0.293)", "clamp_negative"});
    CHECK_NOTHROW(loadSceneFromText(environmentScene(f, R"("clamp_negative": true, )"),
                                    "chroma.json", tmpDir().string()));
}

TEST_CASE("environment map with a malformed chromaticities attribute names file and key", "[io]") {
    const std::string six =
        writeConstant("six.exr", {1, 1, 1}, {0.7f, 0.3f, 0.2f, 0.7f, 0.1f, 0.1f});
    requireSceneError(environmentScene(six), {"chroma.json:3", "lights[0].file", "six.exr",
                                              "\"chromaticities\" attribute", "has 6 numbers"});
    std::vector<float> nan = kAp1;
    nan[6] = NAN;
    const std::string bad_white = writeConstant("nan-white.exr", {1, 1, 1}, nan);
    requireSceneError(
        environmentScene(bad_white),
        {"lights[0].file", "nan-white.exr", "\"chromaticities\" attribute", "white x = nan"});
}

TEST_CASE("texture tagged ACEScg: each texel's reflectance has the adapted colour",
          "[analytic][io]") {
    const std::string f = writeConstant("acescg-texture.exr", {0.6f, 0.4f, 0.25f}, kAp1, 2, 2);
    const SpectrumTextureRef tex = loadImageTexture(pathOf(f), TextureEncoding::Linear);
    ShadingPoint at;
    at.u = 0.25, at.v = 0.75;
    const XYZ colour = colourUnderD65(spectrumOf([&](double l) { return tex->evaluate(at, l); }));
    // The fit is exact (1e-10); IEC's 4-decimal matrix sets the margin.
    CHECK(colour.X == Approx(0.4851325).margin(1.5e-4));
    CHECK(colour.Y == Approx(0.4448363).margin(1.5e-4));
    CHECK(colour.Z == Approx(0.2705862).margin(1.5e-4));

    // BT.2020 (0.5, 0.4, 0.3): the uplift of BT.2087's Rec.709 colour.
    const SpectrumTextureRef t2020 = loadImageTexture(
        pathOf(writeConstant("bt2020-texture.exr", {0.5f, 0.4f, 0.3f}, kBt2020, 2, 2)),
        TextureEncoding::Linear);
    const XYZ c2020 = colourUnderD65(spectrumOf([&](double l) { return t2020->evaluate(at, l); }));
    const float rgb_2087[3] = {0.57337f, 0.38837f, 0.28627f};
    const std::array<double, 3> xyz_2087 = xyzIec709(rgb_2087);
    CHECK(c2020.X == Approx(xyz_2087[0]).margin(2e-4));
    CHECK(c2020.Y == Approx(xyz_2087[1]).margin(2e-4));
    CHECK(c2020.Z == Approx(xyz_2087[2]).margin(2e-4));
}

TEST_CASE("texture untagged or tagged Rec.709 is unchanged", "[io]") {
    const SpectrumTextureRef plain =
        loadImageTexture(pathOf(writeConstant("plain-texture.exr", {0.6f, 0.4f, 0.25f}, {}, 2, 2)),
                         TextureEncoding::Linear);
    const SpectrumTextureRef rec = loadImageTexture(
        pathOf(writeConstant("rec709-texture.exr", {0.6f, 0.4f, 0.25f}, kRec709, 2, 2)),
        TextureEncoding::Linear);
    ShadingPoint at;
    at.u = 0.25, at.v = 0.75;
    for (double l : {400.0, 500.0, 600.0, 700.0})
        CHECK(plain->evaluate(at, l) == rec->evaluate(at, l));
    // As stored: the colour is Rec.709 (0.6, 0.4, 0.25) itself.
    const float stored[3] = {0.6f, 0.4f, 0.25f};
    const std::array<double, 3> xyz = xyzIec709(stored);
    const XYZ colour = colourUnderD65(spectrumOf([&](double l) { return plain->evaluate(at, l); }));
    CHECK(colour.X == Approx(xyz[0]).margin(1.5e-4));
    CHECK(colour.Y == Approx(xyz[1]).margin(1.5e-4));
    CHECK(colour.Z == Approx(xyz[2]).margin(1.5e-4));
}

TEST_CASE("texture outside Rec.709 after conversion is an InputError naming its primaries",
          "[io]") {
    // ACEScg (0.1, 0.8, 0.1): XYZ (0.1848109, 0.5720380, 0.1098641), R = -0.335 in Rec.709.
    const std::string f = writeConstant("acescg-green.exr", {0.1f, 0.8f, 0.1f}, kAp1, 2, 2);
    requireSceneError(textureScene(f),
                      {"chroma.json", "materials.tex.albedo.texture", "acescg-green.exr",
                       "texel (0, 0)", "Rec.709 RGB channel R = -0.33",
                       "came from the file's primaries R (0.713, 0.293)", "outside [0, 1]"});
    const std::string six = writeConstant("six-texture.exr", {0.5f, 0.5f, 0.5f},
                                          {0.7f, 0.3f, 0.2f, 0.7f, 0.1f, 0.1f}, 2, 2);
    requireSceneError(textureScene(six), {"materials.tex.albedo.texture", "six-texture.exr",
                                          "\"chromaticities\" attribute", "has 6 numbers"});
}

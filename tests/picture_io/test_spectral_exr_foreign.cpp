// Spectral OpenEXR files as other programs write them: pbrt-v4's spectral film (RGB plus
// "S0.<%.3f>nm" buckets, half float, a crop data window, maybe no emissiveUnits) and the
// reference implementation of Fichet, Pacanowski and Wilkie (JCGT 10(3), 2021; "spectral-exr":
// std::to_string wavelengths "S0.550,000000nm", T.* reflective, S1..S3 polarised, EV and
// polarisationHandedness strings, bispectral "T.<l>nm.<l>nm"). Fixtures are written here with
// tests/support/exr_test_writer.h, so every value read back is known.
#include <unistd.h>

#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "picture_io/spectral_exr.h"
#include "spectral/error.h"
#include "support/exr_test_writer.h"
#include "support/scratch_dir.h"

using namespace candela;
namespace fs = std::filesystem;

namespace {

fs::path scratch(const std::string& name) {
    return test::processScratchDir("candela-test-io-foreign") / name;
}

// "%.3f" with ',' as pbrt-v4 prints its bucket centres; "%f" (std::to_string) as spectral-exr.
std::string name(const char* layer, double nm, const char* format) {
    char buf[64];
    std::snprintf(buf, sizeof buf, format, nm);
    std::string v(buf);
    for (char& c : v)
        if (c == '.') c = ',';
    return std::string(layer) + "." + v + "nm";
}

// A value that identifies channel k at pixel p and is exact in half: (k + 1) / 4 + p.
float tag(std::size_t k, std::size_t p) { return 0.25f * (k + 1) + static_cast<float>(p); }

ExrTestChannel channel(const std::string& n, std::size_t k, std::size_t pixels, bool half) {
    ExrTestChannel c{n, std::vector<float>(pixels), half};
    for (std::size_t p = 0; p < pixels; ++p) c.values[p] = tag(k, p);
    return c;
}

}  // namespace

TEST_CASE("pbrt-v4 spectral film: RGB first, half buckets, crop window, no emissiveUnits", "[io]") {
    // pbrt-v4 SpectralFilm::GetImage: channels R, G, B then S0.<bucket centre %.3f>nm for
    // buckets spanning [lambdaMin, lambdaMax] = [360, 830] nm, here 16 buckets; the image
    // covers the crop window's pixel bounds, so the data window starts at (12, 7).
    ExrTestPart part;
    part.width = 5, part.height = 3, part.x0 = 12, part.y0 = 7;
    const std::size_t pixels = 15;
    for (const char* c : {"R", "G", "B"})
        part.channels.push_back({c, std::vector<float>(pixels, 0.5f), true});
    const int buckets = 16;
    std::vector<double> centres;
    for (int i = 0; i < buckets; ++i) {
        centres.push_back(360.0 + (i + 0.5) / buckets * 470.0);
        part.channels.push_back(channel(name("S0", centres.back(), "%.3f"), i, pixels, true));
    }
    const fs::path path = scratch("pbrt_film.exr");
    writeTestExr(path.string(), {part});

    const SpectralImage img = readSpectralExr(path.string());
    REQUIRE(img.width() == 5);
    REQUIRE(img.height() == 3);
    CHECK(img.kind() == SpectralKind::Emissive);
    REQUIRE(img.binCount() == buckets);
    for (int i = 0; i < buckets; ++i) {
        CHECK(img.bins().centre_nm[i] == Approx(centres[i]).margin(5e-4));      // printed to 1e-3
        CHECK(img.bins().width_nm[i] == Approx(470.0 / buckets).margin(2e-3));  // two roundings
    }
    // The buckets tile [360, 830]: the end bins reach the film's range.
    CHECK(img.bins().lowerEdge_nm(0) == Approx(360.0).margin(1e-3));
    CHECK(img.bins().upperEdge_nm(buckets - 1) == Approx(830.0).margin(1e-3));
    for (std::size_t p = 0; p < pixels; ++p)
        for (int k = 0; k < buckets; ++k) CHECK(img.pixel(p)[k] == tag(k, p));
    // No emissiveUnits in the file: the layout's default, W.m^-2.sr^-1 per nm, unscaled.
    CHECK(img.attributes().at("emissiveUnits") == "W.m^-2.sr^-1");
    CHECK(img.attributes().count("emissiveUnitsInFile") == 0);
    REQUIRE(img.findPlane("G") != nullptr);
    CHECK(img.findPlane("G")->values[14] == 0.5f);
}

TEST_CASE("reference-library file: mW units rescaled, polarised and bispectral channels skipped",
          "[io]") {
    ExrTestPart part;
    part.width = 2, part.height = 2;
    const std::vector<double> nm = {380.0, 500.0, 620.0, 780.0};
    for (std::size_t k = 0; k < nm.size(); ++k) {
        part.channels.push_back(channel(name("S0", nm[k], "%f"), k, 4, false));
        for (const char* s : {"S1", "S2", "S3"})
            part.channels.push_back({name(s, nm[k], "%f"), std::vector<float>(4, -7.0f)});
    }
    part.channels.push_back({"R", std::vector<float>(4, 1.0f)});
    part.attributes = {{"spectralLayoutVersion", "1.0"},
                       {"emissiveUnits", "mW.m^-2.sr^-1"},
                       {"polarisationHandedness", "right"},
                       {"EV", "0.000000"}};
    const fs::path path = scratch("sexr_mw.exr");
    writeTestExr(path.string(), {part});

    const SpectralImage img = readSpectralExr(path.string());
    REQUIRE(img.binCount() == 4);
    for (std::size_t p = 0; p < 4; ++p)
        for (std::size_t k = 0; k < 4; ++k)
            CHECK(img.pixel(p)[k] == Approx(1e-3 * tag(k, p)).epsilon(1e-7));  // mW -> W
    CHECK(img.attributes().at("emissiveUnits") == "W.m^-2.sr^-1");
    CHECK(img.attributes().at("emissiveUnitsInFile") == "mW.m^-2.sr^-1");
    CHECK(img.attributes().at("polarisationHandedness") == "right");
    REQUIRE(img.planes().size() == 1);  // R only: S1..S3 are neither data nor planes
    CHECK(img.planes()[0].name == "R");

    // Reflective with reradiation (bispectral) channels: only the T diagonal is read.
    ExrTestPart refl;
    refl.width = 1, refl.height = 1;
    refl.channels = {{name("T", 450.0, "%f"), {0.25f}},
                     {name("T", 550.0, "%f"), {0.5f}},
                     {name("T", 450.0, "%f") + "." + name("T", 550.0, "%f").substr(2), {0.125f}}};
    refl.attributes = {{"spectralLayoutVersion", "1.0"}};
    const fs::path rpath = scratch("sexr_bispectral.exr");
    writeTestExr(rpath.string(), {refl});
    const SpectralImage r = readSpectralExr(rpath.string());
    CHECK(r.kind() == SpectralKind::Reflective);
    REQUIRE(r.binCount() == 2);
    CHECK(r.pixel(0)[0] == 0.25f);
    CHECK(r.pixel(0)[1] == 0.5f);
    CHECK(r.planes().empty());
    CHECK(r.attributes().count("emissiveUnits") == 0);
}

TEST_CASE("emissiveUnits: prefixes on W and on the wavelength, and units we refuse", "[io]") {
    double k = 0;
    REQUIRE(emissiveUnitsScale("W.m^-2.sr^-1", k));
    CHECK(k == 1.0);
    REQUIRE(emissiveUnitsScale("mW.m^-2.sr^-1", k));
    CHECK(k == Approx(1e-3));
    REQUIRE(emissiveUnitsScale("kW.m^-2.sr^-1", k));
    CHECK(k == Approx(1e3));
    REQUIRE(emissiveUnitsScale("W.m^-2.sr^-1.nm^-1", k));  // tinyexr's spelling
    CHECK(k == Approx(1.0));
    REQUIRE(emissiveUnitsScale("W.m^-2.sr^-1.m^-1", k));  // per metre of wavelength (pbrt-v4's
    CHECK(k == Approx(1e-9));                             // Blackbody unit)
    REQUIRE(emissiveUnitsScale("W/m^2/sr/nm", k));
    CHECK(k == Approx(1.0));
    REQUIRE(emissiveUnitsScale("uW.cm^-2.sr^-1", k));  // 1 uW/cm2 = 1e-6 * 1e4 W/m2
    CHECK(k == Approx(1e-2));
    REQUIRE(emissiveUnitsScale("W.sr^-1.m^-2", k));
    CHECK(k == 1.0);
    for (const char* bad : {"radiance", "W.m^-2", "lm.m^-2.sr^-1", "W.m^-2.sr^-1.s^-1", ""})
        CHECK_FALSE(emissiveUnitsScale(bad, k));

    ExrTestPart part;
    part.channels = {{"S0.500nm", {1.0f}}};
    part.attributes = {{"emissiveUnits", "photons.s^-1"}};
    const fs::path path = scratch("bad_units.exr");
    writeTestExr(path.string(), {part});
    CHECK_THROWS_WITH(readSpectralExr(path.string()), Catch::Contains(path.string()) &&
                                                          Catch::Contains("emissiveUnits") &&
                                                          Catch::Contains("photons.s^-1"));
}

TEST_CASE("channels sort by wavelength, not by name - uneven spacing - one channel", "[io]") {
    // EXR stores channels alphabetically: S0.1000,0nm < S0.400,0nm < S0.550,0nm < S0.700,0nm.
    ExrTestPart part;
    part.width = 2, part.height = 1;
    part.channels = {{"S0.700,0nm", {3.0f, 30.0f}},
                     {"S0.1000,0nm", {4.0f, 40.0f}},
                     {"S0.400,0nm", {1.0f, 10.0f}},
                     {"S0.550,0nm", {2.0f, 20.0f}}};
    const fs::path path = scratch("unsorted.exr");
    writeTestExr(path.string(), {part});
    const SpectralImage img = readSpectralExr(path.string());
    REQUIRE(img.binCount() == 4);
    const std::vector<double> expected_nm = {400, 550, 700, 1000};
    for (std::size_t k = 0; k < 4; ++k) {
        CHECK(img.bins().centre_nm[k] == Approx(expected_nm[k]).epsilon(1e-12));
        CHECK(img.pixel(0)[k] == static_cast<float>(k + 1));
        CHECK(img.pixel(1)[k] == static_cast<float>(10 * (k + 1)));
    }
    // Bins reach halfway to the neighbours: 150, 150, 225 (= 75 + 150), 300 nm.
    CHECK(img.bins().width_nm[0] == Approx(150.0));
    CHECK(img.bins().width_nm[2] == Approx(225.0));
    CHECK(img.bins().width_nm[3] == Approx(300.0));

    ExrTestPart one;
    one.channels = {{"S0.555,000000nm", {2.0f}}};
    const fs::path lone = scratch("one_channel.exr");
    writeTestExr(lone.string(), {one});
    const SpectralImage single = readSpectralExr(lone.string());
    REQUIRE(single.binCount() == 1);
    CHECK(single.bins().centre_nm[0] == Approx(555.0).epsilon(1e-12));
    CHECK(single.bins().width_nm[0] == 1.0);  // a lone channel is a 1 nm bin (spectral_image.h)
    CHECK(single.pixel(0)[0] == 2.0f);
}

TEST_CASE("471 channels at 1 nm in a tiled file with an offset data window", "[io]") {
    ExrTestPart part;
    part.width = 37, part.height = 19, part.x0 = -3, part.y0 = 5;  // tiles straddle the edges
    part.tiled = true;
    part.tile = 16;
    const std::size_t pixels = 37 * 19;
    for (int k = 0; k <= 470; ++k)
        part.channels.push_back(channel(name("S0", 360.0 + k, "%f"), k, pixels, false));
    part.attributes = {{"spectralLayoutVersion", "1.0"}, {"emissiveUnits", "W.m^-2.sr^-1"}};
    const fs::path path = scratch("tiled_471.exr");
    writeTestExr(path.string(), {part});

    const SpectralImage img = readSpectralExr(path.string());
    REQUIRE(img.width() == 37);
    REQUIRE(img.height() == 19);
    REQUIRE(img.binCount() == 471);
    CHECK(img.bins().centre_nm.front() == Approx(360.0).epsilon(1e-12));
    CHECK(img.bins().centre_nm.back() == Approx(830.0).epsilon(1e-12));
    for (std::size_t p : {std::size_t{0}, std::size_t{16}, std::size_t{36}, pixels - 1})
        for (std::size_t k : {0, 1, 200, 470}) CHECK(img.pixel(p)[k] == tag(k, p));
}

TEST_CASE("multi-part: the first part with spectral channels is read", "[io]") {
    ExrTestPart rgb;
    rgb.width = 2, rgb.height = 2, rgb.name = "rgba";
    for (const char* c : {"R", "G", "B"}) rgb.channels.push_back({c, std::vector<float>(4, 9.0f)});
    ExrTestPart spectral;
    spectral.width = 3, spectral.height = 1, spectral.x0 = 4, spectral.tiled = true;
    spectral.tile = 2;
    spectral.name = "spectral";
    for (std::size_t k = 0; k < 3; ++k)
        spectral.channels.push_back(channel(name("T", 450.0 + 100 * k, "%f"), k, 3, true));
    const fs::path path = scratch("multipart.exr");
    writeTestExr(path.string(), {rgb, spectral});
    const SpectralImage img = readSpectralExr(path.string());
    CHECK(img.kind() == SpectralKind::Reflective);
    REQUIRE(img.width() == 3);
    REQUIRE(img.binCount() == 3);
    for (std::size_t p = 0; p < 3; ++p)
        for (std::size_t k = 0; k < 3; ++k) CHECK(img.pixel(p)[k] == tag(k, p));

    const fs::path none = scratch("multipart_rgb.exr");
    ExrTestPart rgb2 = rgb;
    rgb2.name = "rgba2";
    writeTestExr(none.string(), {rgb, rgb2});
    CHECK_THROWS_WITH(readSpectralExr(none.string()),
                      Catch::Contains("no spectral channels") && Catch::Contains("2 parts"));
}

TEST_CASE("the early reference-library layout: M00 reads as reflective, other Mij skipped",
          "[io]") {
    ExrTestPart part;
    part.channels = {{"M00.500,000000nm", {0.5f}},
                     {"M00.600,000000nm", {0.75f}},
                     {"M01.500,000000nm", {9.0f}},
                     {"M01.600,000000nm", {9.0f}}};
    const fs::path path = scratch("mueller.exr");
    writeTestExr(path.string(), {part});
    const SpectralImage img = readSpectralExr(path.string());
    CHECK(img.kind() == SpectralKind::Reflective);
    REQUIRE(img.binCount() == 2);
    CHECK(img.pixel(0)[0] == 0.5f);
    CHECK(img.pixel(0)[1] == 0.75f);
    CHECK(img.planes().empty());
}

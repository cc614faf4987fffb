// Spectral OpenEXR read/write (Fichet, Pacanowski and Wilkie, JCGT 10(3), 2021).
#include <unistd.h>

#include <catch2/catch.hpp>
#include <filesystem>

#include "picture_io/spectral_exr.h"
#include "spectral/error.h"
#include "support/scratch_dir.h"

using namespace candela;
namespace fs = std::filesystem;

namespace {

fs::path scratch(const std::string& name) {
    return test::processScratchDir("candela-test-io") / name;
}

SpectralImage smallImage(SpectralKind kind = SpectralKind::Emissive) {
    SpectralImage img(3, 2, SpectralBins::uniform(400.0, 700.0, 100.0), kind);
    for (std::size_t p = 0; p < img.pixelCount(); ++p)
        for (std::size_t b = 0; b < img.binCount(); ++b)
            img.pixel(p)[b] = 0.125f * (p + 1) + 10.0f * b;
    return img;
}

bool noTemporaries(const fs::path& dir) {
    for (const auto& e : fs::directory_iterator(dir))
        if (e.path().extension() == ".tmp") return false;
    return true;
}

}  // namespace

TEST_CASE("spectral channel names follow the layout: six decimals, comma separator", "[io]") {
    CHECK(spectralChannelName(SpectralKind::Emissive, 555.0) == "S0.555,000000nm");
    CHECK(spectralChannelName(SpectralKind::Reflective, 374.6875) == "T.374,687500nm");
}

TEST_CASE("channel names: decimals, separators, SI prefixes and Hz are converted to nm", "[io]") {
    int stokes = 9;
    double nm = 0;
    REQUIRE(parseSpectralChannelName("S0.555,000000nm", stokes, nm));
    CHECK(stokes == 0);
    CHECK(nm == Approx(555.0));
    REQUIRE(parseSpectralChannelName("S0.374,688nm", stokes, nm));  // pbrt-v4
    CHECK(nm == Approx(374.688));
    REQUIRE(parseSpectralChannelName("T.555.5nm", stokes, nm));  // '.' accepted too
    CHECK(stokes == -1);
    CHECK(nm == Approx(555.5));
    REQUIRE(parseSpectralChannelName("S0.0,5um", stokes, nm));
    CHECK(nm == Approx(500.0));
    REQUIRE(parseSpectralChannelName("S0.0,5\xCE\xBCm", stokes, nm));  // Greek mu
    CHECK(nm == Approx(500.0));
    REQUIRE(parseSpectralChannelName("S0.5,5e-7m", stokes, nm));  // no prefix, exponent
    CHECK(nm == Approx(550.0));
    REQUIRE(parseSpectralChannelName("S0.5,5dam", stokes, nm));  // deca: 55 m
    CHECK(nm == Approx(55e9));
    // 545 THz: lambda = c / f = 299792458 / 545e12 m = 550.078 nm.
    REQUIRE(parseSpectralChannelName("S0.545THz", stokes, nm));
    CHECK(nm == Approx(299792458.0 / 545e12 * 1e9));
    REQUIRE(parseSpectralChannelName("S3.500nm", stokes, nm));
    CHECK(stokes == 3);
    for (const char* not_spectral :
         {"R", "S0.nm", "S4.500nm", "S0.500", "S0.5,0,0nm", "T.-5nm", "S0.500xm"})
        CHECK_FALSE(parseSpectralChannelName(not_spectral, stokes, nm));
}

TEST_CASE("EXR round trip keeps channels, planes, units, attributes and values", "[io]") {
    SpectralImage img = smallImage();
    auto& lum = img.addPlane("luminance", "cd.m^-2");
    for (std::size_t p = 0; p < img.pixelCount(); ++p) lum.values[p] = 100.0f + p;
    img.attributes()["spp"] = "64";
    img.attributes()["seed"] = "7";
    img.attributes()["wavelengthRange_nm"] = "400 700";
    img.rec709Chromaticities = true;
    const fs::path path = scratch("roundtrip.exr");
    writeSpectralExr(path.string(), img);
    CHECK(noTemporaries(path.parent_path()));

    const SpectralImage back = readSpectralExr(path.string());
    REQUIRE(back.width() == 3);
    REQUIRE(back.height() == 2);
    CHECK(back.kind() == SpectralKind::Emissive);
    REQUIRE(back.binCount() == 3);
    for (std::size_t b = 0; b < 3; ++b) {
        CHECK(back.bins().centre_nm[b] == Approx(img.bins().centre_nm[b]));
        CHECK(back.bins().width_nm[b] == Approx(100.0));
    }
    CHECK(back.spectralData() == img.spectralData());
    REQUIRE(back.planes().size() == 1);
    CHECK(back.planes()[0].name == "luminance");
    CHECK(back.planes()[0].unit == "cd.m^-2");
    CHECK(back.planes()[0].values == lum.values);
    CHECK(back.attributes().at("spp") == "64");
    CHECK(back.attributes().at("seed") == "7");
    CHECK(back.attributes().at("wavelengthRange_nm") == "400 700");
    CHECK(back.attributes().at("spectralLayoutVersion") == "1.0");
    CHECK(back.attributes().at("emissiveUnits") == "W.m^-2.sr^-1");
    CHECK(back.rec709Chromaticities);
}

TEST_CASE("reflective images round trip as T channels without emissiveUnits", "[io]") {
    const SpectralImage img = smallImage(SpectralKind::Reflective);
    const fs::path path = scratch("reflective.exr");
    writeSpectralExr(path.string(), img);
    const SpectralImage back = readSpectralExr(path.string());
    CHECK(back.kind() == SpectralKind::Reflective);
    CHECK(back.attributes().count("emissiveUnits") == 0);
    CHECK(back.spectralData() == img.spectralData());
}

TEST_CASE("a pbrt-v4-style half-float file reads - S1 is ignored, RGB are kept as planes", "[io]") {
    const SpectralImage img = readSpectralExr(CANDELA_TEST_DATA_DIR "/io/pbrt_style_half.exr");
    REQUIRE(img.width() == 3);
    REQUIRE(img.height() == 2);
    REQUIRE(img.binCount() == 4);
    CHECK(img.bins().centre_nm[0] == Approx(374.688));
    CHECK(img.bins().centre_nm[3] == Approx(700.5));
    // See make_pbrt_style_fixture.cpp: channel k (file order S0.374.., S0.450.., ...) at (x, y)
    // holds 0.25 (k + 1) + x + 4 y.
    for (int y = 0; y < 2; ++y)
        for (int x = 0; x < 3; ++x)
            for (int k = 0; k < 4; ++k)
                CHECK(img.value(x, y, k) == Approx(0.25 * (k + 1) + x + 4 * y));
    CHECK(img.findPlane("R") != nullptr);
    CHECK(img.findPlane("Albedo.R") != nullptr);
    CHECK(img.findPlane("S1.374,688nm") == nullptr);
}

TEST_CASE("bad spectral EXR files are InputError naming the file", "[io]") {
    SECTION("missing") {
        CHECK_THROWS_AS(readSpectralExr(scratch("nope.exr").string()), InputError);
    }
    SECTION("not an EXR") {
        const fs::path p = scratch("text.exr");
        {
            std::FILE* f = std::fopen(p.c_str(), "w");
            std::fputs("hello", f);
            std::fclose(f);
        }
        CHECK_THROWS_WITH(readSpectralExr(p.string()),
                          Catch::Contains(p.string()) && Catch::Contains("not an OpenEXR"));
    }
    SECTION("truncated") {
        const fs::path p = scratch("truncated.exr");
        writeSpectralExr(p.string(), smallImage());
        fs::resize_file(p, fs::file_size(p) - 40);
        CHECK_THROWS_AS(readSpectralExr(p.string()), InputError);
    }
    SECTION("no spectral channels") {
        const fs::path p = scratch("plain.exr");
        writePlanesExr(p.string(), 2, 1, {{"Y", "", {1.0f, 2.0f}}});
        CHECK_THROWS_WITH(readSpectralExr(p.string()), Catch::Contains("no spectral channels"));
    }
    SECTION("S0 and T at different wavelengths") {
        SpectralImage img = smallImage();
        img.addPlane("T.450,000000nm", "");
        const fs::path p = scratch("mixed.exr");
        writeSpectralExr(p.string(), img);
        CHECK_THROWS_WITH(readSpectralExr(p.string()), Catch::Contains("inconsistent wavelengths"));
    }
    SECTION("a wavelength twice") {
        SpectralImage img = smallImage();
        img.addPlane("S0.450nm", "");  // the same as S0.450,000000nm
        const fs::path p = scratch("dup.exr");
        writeSpectralExr(p.string(), img);
        CHECK_THROWS_WITH(readSpectralExr(p.string()), Catch::Contains("same wavelength"));
    }
    SECTION("S0 and T at the same wavelengths need a choice") {
        SpectralImage img = smallImage();
        for (double nm : img.bins().centre_nm)
            img.addPlane(spectralChannelName(SpectralKind::Reflective, nm), "");
        const fs::path p = scratch("both.exr");
        writeSpectralExr(p.string(), img);
        CHECK_THROWS_WITH(readSpectralExr(p.string()), Catch::Contains("both emissive"));
        CHECK(readSpectralExr(p.string(), {SpectralKind::Reflective}).kind() ==
              SpectralKind::Reflective);
    }
}

TEST_CASE("a failed write leaves neither the file nor a temporary", "[io]") {
    SpectralImage img = smallImage();
    auto& bad = img.addPlane("bad", "");
    bad.values.resize(1);  // wrong pixel count: the writer refuses
    const fs::path p = scratch("failed.exr");
    CHECK_THROWS_AS(writeSpectralExr(p.string(), img), IoError);
    CHECK_FALSE(fs::exists(p));
    CHECK(noTemporaries(p.parent_path()));
}

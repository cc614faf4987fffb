// `candela convert --to rgb` through an OCIO config that is not the shipped one, named by
// `--ocio-config` and by $OCIO: tests/data/io/ocio_alternative.ocio, whose scene reference is
// CIE XYZ (D65), so each colour space is a closed form of the XYZ that `convert --to xyz` writes:
// scene_linear "Linear Rec.2020" is the BT.2020 matrix, "Gain 4 gamma 2.2" is (4 XYZ)^(1/2.2).
// The input is pbrt-v4's spectral render (tests/data/io/pbrt-v4_cornell_spectral.exr).
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdlib>
#include <optional>
#include <string>

#include "app/cli_harness.h"
#include "picture_io/spectral_exr.h"
#include "support/environment_variable.h"

using namespace candela;
using namespace candela::test;

namespace {

const fs::path kInput = fs::path(CANDELA_TEST_DATA_DIR) / "io" / "pbrt-v4_cornell_spectral.exr";
const fs::path kConfig = fs::path(CANDELA_TEST_DATA_DIR) / "io" / "ocio_alternative.ocio";

// XYZ -> linear BT.2020 RGB: the inverse of the normalised primary matrix of ITU-R BT.2020-2's
// primaries and the D65 white (SMPTE RP 177), printed to 10 significant digits as in the config;
// tests/picture_io/test_ocio_config.cpp derives it from the primaries and checks the config against it.
constexpr double kXyzToBt2020[3][3] = {{1.716651188, -0.3556707838, -0.2533662814},
                                       {-0.6666843518, 1.616481237, 0.01576854581},
                                       {0.01763985745, -0.04277061326, 0.9421031212}};

using candela::test::EnvironmentVariable;  // tests/support/environment_variable.h

struct Rgb {
    ExrPlanes planes;
    const std::vector<float>& channel(const char* c) const {
        const ImagePlane* p = planes.find(c);
        REQUIRE(p != nullptr);
        return p->values;
    }
};

Rgb readRgb(const TempDir& dir, const std::string& name) {
    return {readExrPlanes((dir.work / name).string())};
}

// The input's XYZ, from `convert --to xyz` (whose numbers tests/app/test_cli_convert.cpp and
// test_cli_convert_pbrt.cpp check).
Rgb xyzOfInput(const TempDir& dir) {
    const EnvironmentVariable no_ocio("OCIO", nullptr);
    REQUIRE(cli("convert " + quote(kInput) + " --to xyz -o xyz.exr", dir).exit_code == 0);
    return readRgb(dir, "xyz.exr");
}

// Every pixel of `rgb` is f(X, Y, Z) of the same pixel of `xyz`, channel by channel, within
// float rounding: 2e-6 of the value plus 1e-6 of |X| + |Y| + |Z| (a matrix row can cancel).
template <class F>
void checkPixels(const Rgb& rgb, const Rgb& xyz, F f) {
    const char* names[3] = {"R", "G", "B"};
    const char* xyz_names[3] = {"X", "Y", "Z"};
    const std::size_t n = xyz.channel("X").size();
    REQUIRE(n == 48 * 32);
    REQUIRE(rgb.channel("R").size() == n);
    int failures = 0;
    for (std::size_t p = 0; p < n && failures < 10; ++p) {
        double v[3];
        for (int c = 0; c < 3; ++c) v[c] = xyz.channel(xyz_names[c])[p];
        for (int c = 0; c < 3; ++c) {
            const double expected = f(v, c), got = rgb.channel(names[c])[p];
            const double tolerance = 2e-6 * std::abs(expected) +
                                     1e-6 * (std::abs(v[0]) + std::abs(v[1]) + std::abs(v[2]));
            INFO("pixel " << p << " channel " << names[c] << " XYZ " << v[0] << " " << v[1] << " "
                          << v[2] << ": " << got << " expected " << expected);
            CHECK(std::abs(got - expected) <= tolerance);
            failures += std::abs(got - expected) > tolerance;
        }
    }
}

double bt2020(const double xyz[3], int c) {
    return kXyzToBt2020[c][0] * xyz[0] + kXyzToBt2020[c][1] * xyz[1] + kXyzToBt2020[c][2] * xyz[2];
}

// The shipped config would never make these numbers: (4 v)^(1/2.2), 0 for v <= 0.
double gain4gamma22(const double xyz[3], int c) {
    return xyz[c] > 0 ? std::pow(4 * xyz[c], 1 / 2.2) : 0.0;
}

}  // namespace

TEST_CASE("convert --ocio-config: scene_linear of another config and a gamma colour space",
          "[io]") {
    TempDir dir("candela-test-ocio-config");
    const Rgb xyz = xyzOfInput(dir);
    const EnvironmentVariable no_ocio("OCIO", nullptr);

    // No --colorspace: the config's scene_linear role, here Linear Rec.2020 (the shipped
    // config's is Linear Rec.709), recorded with the config's path and BT.2020 chromaticities.
    REQUIRE(cli("convert " + quote(kInput) + " --to rgb -o lin.exr --ocio-config " + quote(kConfig),
                dir)
                .exit_code == 0);
    const Rgb lin = readRgb(dir, "lin.exr");
    CHECK(lin.planes.attributes.at("colorSpace") == "Linear Rec.2020");
    CHECK(lin.planes.attributes.at("ocioConfig") == kConfig.string());
    REQUIRE(lin.planes.chromaticities);
    CHECK((*lin.planes.chromaticities)[0].x == Approx(0.708).margin(1e-6));
    CHECK((*lin.planes.chromaticities)[2].y == Approx(0.046).margin(1e-6));
    checkPixels(lin, xyz, bt2020);

    REQUIRE(cli("convert " + quote(kInput) +
                    " --to rgb -o gamma.exr --colorspace 'Gain 4 gamma 2.2'" + " --ocio-config " +
                    quote(kConfig),
                dir)
                .exit_code == 0);
    const Rgb gamma = readRgb(dir, "gamma.exr");
    CHECK(gamma.planes.attributes.at("colorSpace") == "Gain 4 gamma 2.2");
    CHECK_FALSE(gamma.planes.chromaticities);  // not a scene-linear space Candela knows
    checkPixels(gamma, xyz, gain4gamma22);

    // --exposure +1 doubles the linear light first: (8 XYZ)^(1/2.2).
    REQUIRE(cli("convert " + quote(kInput) +
                    " --to rgb -o gamma1.exr --exposure 1 --colorspace 'Gain 4 gamma 2.2'" +
                    " --ocio-config " + quote(kConfig),
                dir)
                .exit_code == 0);
    checkPixels(readRgb(dir, "gamma1.exr"), xyz, [](const double v[3], int c) {
        return v[c] > 0 ? std::pow(8 * v[c], 1 / 2.2) : 0.0;
    });

    // A colour space of the shipped config that this one lacks: exit 2 naming this config.
    const Run bad = cli("convert " + quote(kInput) + " --to rgb -o bad.exr --colorspace ACEScg" +
                            " --ocio-config " + quote(kConfig),
                        dir);
    CHECK(bad.exit_code == 2);
    CHECK(bad.err.find("ACEScg") != std::string::npos);
    CHECK(bad.err.find("Gain 4 gamma 2.2") != std::string::npos);
    CHECK_FALSE(fs::exists(dir.work / "bad.exr"));
}

TEST_CASE("convert with $OCIO: the pictures of --ocio-config, and the flag wins over $OCIO",
          "[io]") {
    TempDir dir("candela-test-ocio-env");
    const Rgb xyz = xyzOfInput(dir);
    {
        const EnvironmentVariable ocio("OCIO", kConfig.c_str());
        REQUIRE(cli("convert " + quote(kInput) + " --to rgb -o env_lin.exr", dir).exit_code == 0);
        REQUIRE(cli("convert " + quote(kInput) +
                        " --to rgb -o env_gamma.exr --colorspace 'Gain 4 gamma 2.2'",
                    dir)
                    .exit_code == 0);
    }
    const Rgb lin = readRgb(dir, "env_lin.exr");
    CHECK(lin.planes.attributes.at("ocioConfig") == kConfig.string());
    CHECK(lin.planes.attributes.at("colorSpace") == "Linear Rec.2020");
    checkPixels(lin, xyz, bt2020);
    checkPixels(readRgb(dir, "env_gamma.exr"), xyz, gain4gamma22);

    {
        // $OCIO naming a missing file: exit 2, the message names the file and where it came from.
        const EnvironmentVariable ocio("OCIO", "/nonexistent/studio/config.ocio");
        const Run bad = cli("convert " + quote(kInput) + " --to rgb -o bad.exr", dir);
        CHECK(bad.exit_code == 2);
        CHECK(bad.err.find("/nonexistent/studio/config.ocio") != std::string::npos);
        CHECK(bad.err.find("$OCIO") != std::string::npos);
        CHECK_FALSE(fs::exists(dir.work / "bad.exr"));
        // --ocio-config wins over $OCIO.
        REQUIRE(cli("convert " + quote(kInput) + " --to rgb -o flag.exr --ocio-config " +
                        quote(kConfig),
                    dir)
                    .exit_code == 0);
        CHECK(readRgb(dir, "flag.exr").planes.attributes.at("ocioConfig") == kConfig.string());
    }
    {
        // $OCIO naming the alternative, --ocio-config the shipped one: the shipped one's
        // scene_linear, Linear Rec.709.
        const EnvironmentVariable ocio("OCIO", kConfig.c_str());
        const fs::path shipped = fs::path(CANDELA_SOURCE_DIR) / "data" / "ocio" / "config.ocio";
        REQUIRE(cli("convert " + quote(kInput) + " --to rgb -o shipped.exr --ocio-config " +
                        quote(shipped),
                    dir)
                    .exit_code == 0);
        CHECK(readRgb(dir, "shipped.exr").planes.attributes.at("colorSpace") ==
              "Linear Rec.709 (sRGB)");
    }
}

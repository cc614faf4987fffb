// What OcioConfig tells of a config's spaces and views, and its inverses back to XYZ (D65), as
// `candela pipeline-check` uses them: the shipped config (aces_interchange: Bradford in and out)
// and tests/data/io/ocio_alternative.ocio (cie_xyz_d65_interchange only).
#include <catch2/catch.hpp>
#include <string>
#include <vector>

#include "picture_io/ocio_config.h"
#include "spectral/error.h"

using namespace candela;

namespace {

const std::string kAlternative = std::string(CANDELA_TEST_DATA_DIR) + "/io/ocio_alternative.ocio";

const OcioConfig& shipped() {
    static const OcioConfig c = OcioConfig::load(OcioConfig::shippedConfigPath());
    return c;
}

// forward then inverse gives the XYZ back (float processing: 1e-6 of the value).
void checkRoundTrip(const OcioProcessor& forward, const OcioProcessor& inverse) {
    const float xyz[3] = {0.20f, 0.30f, 0.25f};
    float v[3] = {xyz[0], xyz[1], xyz[2]};
    forward.apply(v);
    CHECK((v[0] != xyz[0] || v[1] != xyz[1]));  // it did something
    inverse.apply(v);
    for (int i = 0; i < 3; ++i) CHECK(v[i] == Approx(xyz[i]).margin(2e-6));
}

}  // namespace

TEST_CASE("colour space names: the canonical name first, then its aliases", "[io]") {
    CHECK(shipped().colorSpaceNames("lin_ap1") == std::vector<std::string>{"ACEScg", "lin_ap1"});
    CHECK(shipped().colorSpaceNames("ACES2065-1") ==
          std::vector<std::string>{"ACES2065-1", "aces2065_1", "lin_ap0"});
    CHECK_THROWS_AS(shipped().colorSpaceNames("nope"), InputError);
}

TEST_CASE("views: the colour space they end in and their view transform", "[io]") {
    CHECK(shipped().viewColorSpace("sRGB", "Un-tone-mapped") == "sRGB - Display");
    CHECK(shipped().viewTransform("sRGB", "ACES 1.0 - SDR Video") == "ACES 1.0 - SDR Video");
    CHECK(shipped().viewTransformDescription("sRGB", "ACES 1.0 - SDR Video").find("ACES 1.0") !=
          std::string::npos);
    // A view without a view transform names a colour space directly.
    CHECK(shipped().viewColorSpace("sRGB", "Raw") == "Raw");
    CHECK(shipped().viewTransform("sRGB", "Raw").empty());
    CHECK(shipped().viewTransformDescription("sRGB", "Raw").empty());
    try {
        shipped().viewColorSpace("sRGB", "Tonemapped");
        FAIL("no InputError");
    } catch (const InputError& e) {
        CHECK(std::string(e.what()).find("\"ACES 1.0 - SDR Video\"") != std::string::npos);
    }
}

TEST_CASE("the config's own inverses undo the way in", "[io]") {
    const OcioConfig& c = shipped();
    checkRoundTrip(c.xyzD65ToColorSpace("ACEScg"), c.colorSpaceToXyzD65("ACEScg"));
    checkRoundTrip(c.xyzD65ToColorSpace("sRGB - Texture"), c.colorSpaceToXyzD65("sRGB - Texture"));
    checkRoundTrip(c.xyzD65ToDisplay("Display P3", "Un-tone-mapped"),
                   c.displayToXyzD65("Display P3", "Un-tone-mapped"));
    const OcioConfig alt = OcioConfig::load(kAlternative);
    checkRoundTrip(alt.xyzD65ToColorSpace("Gain 4 gamma 2.2"),
                   alt.colorSpaceToXyzD65("Gain 4 gamma 2.2"));
    checkRoundTrip(alt.xyzD65ToDisplay("Square root", "Gain 2"),
                   alt.displayToXyzD65("Square root", "Gain 2"));
}

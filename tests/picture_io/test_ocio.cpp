// The shipped OCIO config and the OCIO wrapper.
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "picture_io/ocio_config.h"
#include "spectral/error.h"

using namespace candela;

namespace {
const OcioConfig& shipped() {
    static const OcioConfig c = OcioConfig::load(OcioConfig::shippedConfigPath());
    return c;
}
}  // namespace

TEST_CASE("18% grey through the sRGB display's un-tone-mapped view is 0.461356", "[io]") {
    // IEC 61966-2-1: 1.055 * 0.18^(1/2.4) - 0.055 = 0.4613561.
    const auto p = shipped().colorSpaceToDisplay("Linear Rec.709 (sRGB)", "sRGB", "Un-tone-mapped");
    float rgb[3] = {0.18f, 0.18f, 0.18f};
    p.apply(rgb);
    for (float v : rgb) CHECK(v == Approx(0.461356).margin(1e-5));
}

TEST_CASE("ACEScg red in linear Rec.709 is (1.705051, -0.130256, -0.024003)", "[io]") {
    // The first column of the Bradford-adapted AP1 -> Rec.709 matrix (ACES white to D65), as
    // OCIO's "UTILITY - ACES-AP1_to_LINEAR-REC709_BFD" and the ACES reference configs have it.
    const auto p = shipped().colorSpaceToColorSpace("ACEScg", "Linear Rec.709 (sRGB)");
    float rgb[3] = {1.0f, 0.0f, 0.0f};
    p.apply(rgb);
    CHECK(rgb[0] == Approx(1.705051).margin(1e-5));
    CHECK(rgb[1] == Approx(-0.130256).margin(1e-5));
    CHECK(rgb[2] == Approx(-0.024003).margin(1e-5));
}

TEST_CASE("XYZ of the D65 white enters through aces_interchange and leaves as Rec.709 white",
          "[io]") {
    // D65 white, Y = 1: (0.3127 / 0.3290, 1, 0.3583 / 0.3290). The Bradford round trip through
    // ACES2065-1 must not tint it.
    const auto p = shipped().xyzD65ToColorSpace("Linear Rec.709 (sRGB)");
    float rgb[3] = {static_cast<float>(0.3127 / 0.3290), 1.0f, static_cast<float>(0.3583 / 0.3290)};
    p.apply(rgb);
    for (float v : rgb) CHECK(v == Approx(1.0).margin(2e-5));
}

TEST_CASE("the shipped config's defaults", "[io]") {
    CHECK(shipped().sceneLinearColorSpace() == "Linear Rec.709 (sRGB)");
    CHECK(shipped().defaultDisplay() == "sRGB");
    CHECK(shipped().defaultView("sRGB") == "Un-tone-mapped");
}

TEST_CASE("the ACES SDR view maps 18% grey to the ACES 1.0 reference's 0.355954", "[io]") {
    // No published table of this number was found; it follows from the constants of the ACES 1.0
    // reference CTL (aces-dev v1.0.3), independently of OCIO. Neutral 0.18 in linear Rec.709 is
    // ACES2065-1 (0.18, 0.18, 0.18) (the Bradford adaptation keeps neutrals neutral). The RRT's
    // segmented spline (RRT.a1.0.3.ctl, midPoint {0.18, 4.8}) maps it to 4.8 cd/m2 and the 48 nit
    // ODT spline (ODT_48nits midPoint {4.8, 4.8}) keeps it there; Y_2_linCV with cinema white
    // 48 and black 0.02 cd/m2 gives (4.8 - 0.02) / (48 - 0.02) = 0.0996248; the dim-surround
    // compensation (DIM_SURROUND_GAMMA 0.9811, on Y) 0.0996248^0.9811 = 0.1040635; neutrals are
    // unchanged by ODT_SAT_FACTOR and the D60 -> D65 adaptation; and the sRGB encoding
    // (IEC 61966-2-1) 1.055 Y^(1/2.4) - 0.055 = 0.355954. The un-tone-mapped view gives 0.461356.
    const auto p =
        shipped().colorSpaceToDisplay("Linear Rec.709 (sRGB)", "sRGB", "ACES 1.0 - SDR Video");
    const double linear_cv = (4.8 - 0.02) / (48.0 - 0.02);
    const double expected = 1.055 * std::pow(std::pow(linear_cv, 0.9811), 1 / 2.4) - 0.055;
    CHECK(expected == Approx(0.355954).margin(1e-6));
    float rgb[3] = {0.18f, 0.18f, 0.18f};
    p.apply(rgb);
    for (float v : rgb) CHECK(v == Approx(expected).margin(1e-4));
}

TEST_CASE("unknown colour space, display or view: InputError with the valid names", "[io]") {
    CHECK_THROWS_WITH(shipped().colorSpaceToColorSpace("ACEScgg", "Raw"),
                      Catch::Contains("\"ACEScgg\"") && Catch::Contains("\"ACEScg\""));
    CHECK_THROWS_WITH(shipped().xyzD65ToDisplay("sRGBB", "Raw"),
                      Catch::Contains("\"sRGBB\"") && Catch::Contains("\"sRGB\""));
    CHECK_THROWS_WITH(shipped().xyzD65ToDisplay("sRGB", "Filmic"),
                      Catch::Contains("\"Filmic\"") && Catch::Contains("\"Un-tone-mapped\""));
    CHECK_THROWS_AS(OcioConfig::load("/nonexistent/config.ocio"), InputError);
}

TEST_CASE("ociocheck passes on the shipped config", "[io]") {
    // scripts/install-deps.sh installs opencolorio-tools: a missing ociocheck is a failed set-up.
    REQUIRE(std::filesystem::exists("/usr/bin/ociocheck"));
    const std::string cmd =
        "/usr/bin/ociocheck --iconfig '" + OcioConfig::shippedConfigPath() + "' 2>&1";
    std::FILE* pipe = ::popen(cmd.c_str(), "r");
    REQUIRE(pipe);
    std::string out;
    char buf[512];
    while (std::fgets(buf, sizeof buf, pipe)) out += buf;
    const int rc = ::pclose(pipe);
    INFO(out);
    CHECK(rc == 0);
    CHECK(out.find("ERROR") == std::string::npos);
    CHECK(out.find("WARNING") == std::string::npos);
    CHECK(out.find("passed") != std::string::npos);
}

TEST_CASE("one processor shared by threads gives the same pixels as one at a time", "[io]") {
    const auto p = shipped().xyzD65ToDisplay("sRGB", "ACES 1.0 - SDR Video");
    std::vector<float> many(3 * 50000);
    for (std::size_t i = 0; i < many.size(); ++i) many[i] = 0.001f * static_cast<float>(i % 997);
    std::vector<float> single(many.begin(), many.begin() + 3 * 7);
    p.apply(many.data(), many.size() / 3);
    for (std::size_t k = 0; k < 7; ++k) p.apply(&single[3 * k]);
    for (std::size_t i = 0; i < single.size(); ++i) CHECK(many[i] == single[i]);
}

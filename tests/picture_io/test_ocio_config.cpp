// OCIO through a config that is not the shipped one: tests/data/io/ocio_alternative.ocio (its
// header says what it holds). Its scene reference is CIE XYZ (D65), entered through the
// cie_xyz_d65_interchange role, so every colour space and view has a closed form in XYZ that is
// computed here: BT.2020 and BT.709 matrices from their primaries, (4 XYZ)^(1/2.2), sqrt(2 XYZ).
#include <array>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "picture_io/ocio_config.h"
#include "spectral/error.h"
#include "support/environment_variable.h"

using namespace candela;

namespace {

const std::string kAlternative = std::string(CANDELA_TEST_DATA_DIR) + "/io/ocio_alternative.ocio";

const OcioConfig& alternative() {
    static const OcioConfig c = OcioConfig::load(kAlternative);
    return c;
}

using M3 = std::array<std::array<double, 3>, 3>;

M3 inverse(const M3& m) {
    const double a = m[0][0], b = m[0][1], c = m[0][2], d = m[1][0], e = m[1][1], f = m[1][2],
                 g = m[2][0], h = m[2][1], i = m[2][2];
    const double det = a * (e * i - f * h) - b * (d * i - f * g) + c * (d * h - e * g);
    return {{{(e * i - f * h) / det, (c * h - b * i) / det, (b * f - c * e) / det},
             {(f * g - d * i) / det, (a * i - c * g) / det, (c * d - a * f) / det},
             {(d * h - e * g) / det, (b * g - a * h) / det, (a * e - b * d) / det}}};
}

std::array<double, 3> times(const M3& m, const std::array<double, 3>& v) {
    std::array<double, 3> r{};
    for (int i = 0; i < 3; ++i) r[i] = m[i][0] * v[0] + m[i][1] * v[1] + m[i][2] * v[2];
    return r;
}

// XYZ -> linear RGB for primaries (xr, yr), (xg, yg), (xb, yb) and white (xw, yw): the inverse of
// the normalised primary matrix (SMPTE RP 177-1993 section 3.3).
M3 xyzToRgb(const double primaries[3][2], double xw, double yw) {
    M3 p;
    for (int c = 0; c < 3; ++c) {
        const double x = primaries[c][0], y = primaries[c][1];
        p[0][c] = x / y, p[1][c] = 1.0, p[2][c] = (1 - x - y) / y;
    }
    const std::array<double, 3> s = times(inverse(p), {xw / yw, 1.0, (1 - xw - yw) / yw});
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) p[r][c] *= s[c];
    return inverse(p);
}

// ITU-R BT.2020-2 and BT.709-6 primaries; D65 white x 0.3127, y 0.3290.
constexpr double kBt2020[3][2] = {{0.708, 0.292}, {0.170, 0.797}, {0.131, 0.046}};
constexpr double kBt709[3][2] = {{0.64, 0.33}, {0.30, 0.60}, {0.15, 0.06}};

// XYZ triples: a saturated green (outside Rec.709, inside Rec.2020), the D65 white of xy (0.3127,
// 0.3290) with Y = 1, a dark red, zero.
const std::vector<std::array<double, 3>> kSamples = {
    {0.25, 0.6, 0.1},
    {0.3127 / 0.3290, 1.0, (1 - 0.3127 - 0.3290) / 0.3290},
    {0.04, 0.02, 0.001},
    {0.0, 0.0, 0.0}};

std::array<double, 3> apply(const OcioProcessor& p, const std::array<double, 3>& v) {
    float rgb[3] = {static_cast<float>(v[0]), static_cast<float>(v[1]), static_cast<float>(v[2])};
    p.apply(rgb);
    return {rgb[0], rgb[1], rgb[2]};
}

using candela::test::EnvironmentVariable;  // tests/support/environment_variable.h

}  // namespace

TEST_CASE("ociocheck passes on the alternative config, warning only of no aces_interchange",
          "[io]") {
    REQUIRE(std::filesystem::exists("/usr/bin/ociocheck"));
    const std::string cmd = "/usr/bin/ociocheck --iconfig '" + kAlternative + "' 2>&1";
    std::FILE* pipe = ::popen(cmd.c_str(), "r");
    REQUIRE(pipe);
    std::string out;
    char buf[512];
    int warnings = 0;
    while (std::fgets(buf, sizeof buf, pipe)) {
        const std::string line = buf;
        out += line;
        if (line.find("WARNING") != std::string::npos) {
            ++warnings;
            CHECK(line.find("aces_interchange") != std::string::npos);  // left out on purpose
        }
    }
    const int rc = ::pclose(pipe);
    INFO(out);
    CHECK(rc == 0);
    CHECK(warnings == 1);
    CHECK(out.find("ERROR") == std::string::npos);
    CHECK(out.find("passed") != std::string::npos);
}

TEST_CASE("the alternative config's roles, displays and views are not the shipped ones", "[io]") {
    const OcioConfig& c = alternative();
    CHECK(c.path() == kAlternative);
    CHECK(c.sceneLinearColorSpace() == "Linear Rec.2020");
    CHECK(OcioConfig::load(OcioConfig::shippedConfigPath()).sceneLinearColorSpace() ==
          "Linear Rec.709 (sRGB)");
    CHECK(c.displays() == std::vector<std::string>{"Square root"});
    CHECK(c.defaultDisplay() == "Square root");
    CHECK(c.defaultView("Square root") == "Gain 2");
    CHECK(c.views("Square root") == std::vector<std::string>{"Gain 2", "Raw"});
    // A name of the shipped config is unknown here, and the message lists this config's names.
    CHECK_THROWS_AS(c.xyzD65ToColorSpace("ACEScg"), InputError);
    CHECK_THROWS_WITH(c.xyzD65ToColorSpace("ACEScg"), Catch::Contains("\"Gain 4 gamma 2.2\""));
    CHECK_THROWS_WITH(c.xyzD65ToDisplay("sRGB", "Un-tone-mapped"),
                      Catch::Contains("\"Square root\""));
}

TEST_CASE("alternative config: XYZ enters through cie_xyz_d65_interchange unchanged", "[io]") {
    // No aces_interchange role: no XYZ -> ACES2065-1 step, the reference space is XYZ itself.
    const OcioProcessor p = alternative().xyzD65ToColorSpace("CIE-XYZ-D65");
    for (const auto& xyz : kSamples) {
        const auto out = apply(p, xyz);
        for (int i = 0; i < 3; ++i) CHECK(out[i] == Approx(xyz[i]).margin(1e-7));
    }
}

TEST_CASE("alternative config: scene_linear is BT.2020, Rec.709 as in the shipped config", "[io]") {
    const M3 to2020 = xyzToRgb(kBt2020, 0.3127, 0.3290), to709 = xyzToRgb(kBt709, 0.3127, 0.3290);
    const OcioConfig shipped = OcioConfig::load(OcioConfig::shippedConfigPath());
    const OcioProcessor lin2020 = alternative().xyzD65ToColorSpace("Linear Rec.2020");
    const OcioProcessor lin709 = alternative().xyzD65ToColorSpace("Linear Rec.709 (sRGB)");
    const OcioProcessor shipped709 = shipped.xyzD65ToColorSpace("Linear Rec.709 (sRGB)");
    const OcioProcessor shipped2020 = shipped.xyzD65ToColorSpace("Linear Rec.2020");
    for (const auto& xyz : kSamples) {
        INFO("XYZ " << xyz[0] << " " << xyz[1] << " " << xyz[2]);
        const auto e2020 = times(to2020, xyz), e709 = times(to709, xyz);
        const auto a2020 = apply(lin2020, xyz), a709 = apply(lin709, xyz);
        const auto s709 = apply(shipped709, xyz), s2020 = apply(shipped2020, xyz);
        for (int i = 0; i < 3; ++i) {
            CHECK(a2020[i] == Approx(e2020[i]).margin(2e-6));
            CHECK(a709[i] == Approx(e709[i]).margin(2e-6));
            // The shipped config reaches the same spaces through ACES2065-1 and back (Bradford
            // there and back again): the same numbers to float rounding.
            CHECK(s709[i] == Approx(a709[i]).margin(2e-5));
            CHECK(s2020[i] == Approx(a2020[i]).margin(2e-5));
        }
    }
    // The D65 white is R = G = B = 1 in both (both have the D65 white).
    const auto white = apply(lin2020, kSamples[1]);
    for (double v : white) CHECK(v == Approx(1.0).margin(2e-5));
    // The saturated green lies outside Rec.709 (R < 0) and inside Rec.2020 (R > 0).
    CHECK(apply(lin709, kSamples[0])[0] < -0.1);
    CHECK(apply(lin2020, kSamples[0])[0] > 0.1);
}

TEST_CASE("alternative config: Gain 4 gamma 2.2 and the Square root display's Gain 2 view",
          "[io]") {
    const OcioProcessor gamma = alternative().xyzD65ToColorSpace("Gain 4 gamma 2.2");
    const OcioProcessor view = alternative().xyzD65ToDisplay("Square root", "Gain 2");
    const OcioProcessor view_plus1 = alternative().xyzD65ToDisplay("Square root", "Gain 2", 1.0);
    const OcioProcessor raw = alternative().xyzD65ToDisplay("Square root", "Raw");
    for (const auto& xyz : kSamples) {
        INFO("XYZ " << xyz[0] << " " << xyz[1] << " " << xyz[2]);
        const auto g = apply(gamma, xyz), v = apply(view, xyz), v1 = apply(view_plus1, xyz),
                   r = apply(raw, xyz);
        for (int i = 0; i < 3; ++i) {
            CHECK(g[i] == Approx(std::pow(4 * xyz[i], 1 / 2.2)).margin(2e-6));
            CHECK(v[i] == Approx(std::sqrt(2 * xyz[i])).margin(2e-6));
            // +1 EV doubles XYZ before the view: sqrt(2 x 2 XYZ).
            CHECK(v1[i] == Approx(std::sqrt(4 * xyz[i])).margin(2e-6));
            CHECK(r[i] == Approx(xyz[i]).margin(1e-7));  // Raw: XYZ as data
        }
    }
    // Numbers: 18% grey in Y, (4 x 0.18)^(1/2.2) = 0.861; sqrt(2 x 0.18) = 0.6.
    CHECK(apply(gamma, {0.18, 0.18, 0.18})[1] == Approx(0.861).margin(5e-4));
    CHECK(apply(view, {0.18, 0.18, 0.18})[1] == Approx(0.6).margin(1e-6));
    // The exponent clamps negative input to 0 (OCIO's default negative style for exponents).
    CHECK(apply(gamma, {-0.5, 0.25, 0.0})[0] == 0.0);
    CHECK(apply(gamma, {-0.5, 0.25, 0.0})[1] == Approx(1.0).margin(1e-6));
}

TEST_CASE("$OCIO names the config when no path is given, and an explicit path wins", "[io]") {
    {
        const EnvironmentVariable ocio("OCIO", kAlternative.c_str());
        const OcioConfig c = OcioConfig::load();
        CHECK(c.path() == kAlternative);
        CHECK(c.sceneLinearColorSpace() == "Linear Rec.2020");
        CHECK(OcioConfig::load(OcioConfig::shippedConfigPath()).path() ==
              OcioConfig::shippedConfigPath());
    }
    {
        const EnvironmentVariable ocio("OCIO", "/nonexistent/studio.ocio");
        CHECK_THROWS_WITH(OcioConfig::load(),
                          Catch::Contains("/nonexistent/studio.ocio") && Catch::Contains("$OCIO"));
        CHECK(OcioConfig::load(kAlternative).path() == kAlternative);
    }
    {
        const EnvironmentVariable ocio("OCIO", nullptr);
        CHECK(OcioConfig::load().path() == OcioConfig::shippedConfigPath());
    }
}

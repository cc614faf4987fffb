// IES LM-63 files: parsing, the intensity they give (candela x multiplier x ballast factor), bad
// input, and the scene loader's `"distribution": {"ies": ...}`. Closed forms:
//   I = 1000 cos(theta) cd: flux = 1000 pi lm;  I = I0 cos^3(theta): flux = 2 pi I0 / 4;
//   an irradiance sensor d below a point light facing it: E = I(0) / d^2.
#include <catch2/catch.hpp>
#include <cmath>
#include <string>

#include "scene_io/ies_file.h"
#include "scene_io/scene_loader.h"
#include "spectral/constants.h"
#include "spectral/error.h"
#include "spectral/photometry.h"
#include "transport/sensor.h"

using namespace candela;
using Catch::Contains;

namespace {

const std::string kFixtures = CANDELA_TEST_DATA_DIR "/ies/";
const std::string kExamples = CANDELA_SOURCE_DIR "/data/ies/";
constexpr double kDeg = kPi / 180.0;

LoadedScene loadIesScene(const std::string& light_json) {
    const std::string text =
        "{\n\"format\": \"candela/1\",\n\"lights\": [" + light_json + "],\n\"sensors\": [\n" +
        R"({"name": "below", "type": "irradiance", "normal": [0, 1, 0], "points": [[0, -2, 0]]}])" +
        "\n}";
    return loadSceneFromText(text, "test.json", CANDELA_TEST_DATA_DIR "/ies");
}

double illuminanceBelow(const LoadedScene& s) {
    SensorSettings settings;
    settings.spp = 4;
    return evaluateSensors(*s.scene, s.sensors, settings).at(0).photometric.at(0);
}

}  // namespace

TEST_CASE("IES files parse: header, keywords, angles and candela values", "[io]") {
    const IesFile f = readIesFile(kFixtures + "cosine_c0.ies");
    CHECK(f.version == "LM-63-2002");
    CHECK(f.keywords.at("TEST") == "SYNTHETIC-COSINE-C0");
    CHECK(f.keywords.at("LUMINAIRE") ==
          "cosine-c0\nI = 1000 cos(theta) cd below, 0 above");  // [MORE] continues
    CHECK(f.type == PhotometricType::C);
    CHECK(f.lumens_per_lamp == -1);
    CHECK(f.vertical_deg.size() == 19);
    CHECK(f.vertical_deg.back() == 90);
    CHECK(f.horizontal_deg == std::vector<double>{0});
    CHECK(f.candela.front() == 1000);
    CHECK(f.candela.at(12) == 500);  // cos 60
    CHECK(f.input_watts == 25);

    // Comma-separated, wrapped seven to a line.
    const IesFile c = readIesFile(kFixtures + "quad_h360.ies");
    CHECK(c.horizontal_deg.size() == 17);
    CHECK(c.candela.size() == 17 * 19);
    CHECK(c.candela.at(0) == 1500);
}

TEST_CASE("the shipped IES examples load with the fluxes of their closed forms", "[io][analytic]") {
    SECTION("rotationally symmetric downlight, LM-63-1995: 2400 cos^3 -> 2 pi 2400 / 4 lm") {
        const IesFile f = readIesFile(kExamples + "downlight_c_rotational.ies");
        CHECK(f.version == "LM-63-1995");
        const auto d = loadIesDistribution(kExamples + "downlight_c_rotational.ies", {0, -1, 0});
        CHECK(d->peakIntensity_cd() == 2400);
        CHECK(d->totalFlux_lm() == Approx(2 * kPi * 2400 / 4).epsilon(1e-3));
    }
    SECTION("quadrant-symmetric troffer: 900 cos (0.85 + 0.15 cos 2phi) x 1.2 x 0.95") {
        const IesFile f = readIesFile(kExamples + "troffer_c_quadrant.ies");
        CHECK(f.intensityFactor() == Approx(1.14));
        CHECK(f.lumens_per_lamp == 1800);
        const auto d = loadIesDistribution(kExamples + "troffer_c_quadrant.ies", {0, -1, 0});
        CHECK(d->peakIntensity_cd() == Approx(900 * 1.14));
        CHECK(d->totalFlux_lm() == Approx(1.14 * 900 * 0.85 * kPi).epsilon(2e-3));
    }
    SECTION("asymmetric wall washer 0-360 x 0-180: 700 pi down + 60 pi up") {
        const auto d = loadIesDistribution(kExamples + "wallwasher_c_full.ies", {0, -1, 0});
        CHECK(d->peakIntensity_cd() == Approx(1120));
        CHECK(d->intensity_cd({0, 1, 0}) == Approx(60));  // zenith, the uplight
        // 15-degree steps and the kink at 90 degrees, where the monotone cubic puts a zero slope
        // (a local minimum): 1.1 % below the closed form, against 1e-4 for the 5-degree cosine.
        CHECK(d->totalFlux_lm() == Approx(760 * kPi).epsilon(2e-2));
    }
    SECTION("type B floodlight: peak on the axis, mirrored horizontally") {
        const IesFile f = readIesFile(kExamples + "floodlight_b.ies");
        CHECK(f.type == PhotometricType::B);
        const auto d = loadIesDistribution(kExamples + "floodlight_b.ies", {0, 0, 1});
        CHECK(d->intensity_cd({0, 0, 1}) == 12000);
        const Vec3 l = normalize(Vec3(0.3, 0, 1)), r = normalize(Vec3(-0.3, 0, 1));
        CHECK(d->intensity_cd(l) == Approx(d->intensity_cd(r)));
        CHECK(d->intensity_cd({0, 0, -1}) == 0);
        // int 12000 exp(-(H/25)^2 - (V/15)^2) cos H dH dV ~ 12000 pi 25 15 (pi/180)^2 (cos H ~ 1).
        CHECK(d->totalFlux_lm() == Approx(12000 * kPi * 25 * 15 * kDeg * kDeg).epsilon(0.05));
    }
    SECTION("type A, 1986 style without a version line") {
        const IesFile f = readIesFile(kExamples + "automotive_a_1986.ies");
        CHECK(f.version == "LM-63-1986");
        CHECK(f.type == PhotometricType::A);
        CHECK(f.label_lines.size() == 3);
        const auto d = loadIesDistribution(kExamples + "automotive_a_1986.ies", {0, 0, 1});
        CHECK(d->intensity_cd({0, 0, 1}) ==
              Approx(300 + 100 * std::pow(std::cos(10 * kDeg), 8)).epsilon(1e-4));
        CHECK(d->totalFlux_lm() > 300 * kPi);
    }
}

TEST_CASE(
    "IES cosine file: exact at measured angles, flux 1000 pi, multiplier and ballast honoured",
    "[io][analytic]") {
    const auto d = loadIesDistribution(kFixtures + "cosine_c0.ies", {0, -1, 0});
    const auto m = loadIesDistribution(kFixtures + "cosine_mult_ballast.ies", {0, -1, 0});
    CHECK(readIesFile(kFixtures + "cosine_mult_ballast.ies").intensityFactor() ==
          Approx(2.0));  // 2.5 x 0.8
    for (double v = 0; v <= 90; v += 5) {
        INFO("theta " << v);
        // The file rounds to 4 decimals.
        CHECK(d->intensityAtAngles_cd(v, 0) == Approx(1000 * std::cos(v * kDeg)).margin(5e-5));
        CHECK(m->intensityAtAngles_cd(v, 40) == Approx(1000 * std::cos(v * kDeg)).margin(1e-4));
    }
    CHECK(d->totalFlux_lm() == Approx(1000 * kPi).epsilon(1e-4));
    CHECK(m->totalFlux_lm() == Approx(1000 * kPi).epsilon(1e-4));
    CHECK(m->peakIntensity_cd() == Approx(1000));
}

TEST_CASE("IES files with horizontal ranges 0-90, 0-180, 90-270, 0-360 agree", "[io][analytic]") {
    const auto q360 = loadIesDistribution(kFixtures + "quad_h360.ies", {0, -1, 0});
    for (const char* name : {"quad_h90.ies", "quad_h180.ies", "quad_h90_270.ies"}) {
        INFO(name);
        const auto d = loadIesDistribution(kFixtures + name, {0, -1, 0});
        for (const Vec3& dir : {Vec3(0.3, -1, 0.2), Vec3(-0.7, -0.4, 0.1), Vec3(0.2, -0.5, -0.9),
                                Vec3(-0.1, -1, -0.6)})
            CHECK(d->intensity_cd(dir) == Approx(q360->intensity_cd(dir)).epsilon(1e-9));
        CHECK(d->totalFlux_lm() == Approx(1000 * kPi).epsilon(1e-4));
    }
}

TEST_CASE("bad IES input is an InputError naming the file and the problem", "[io]") {
    struct Case {
        const char* file;
        const char* problem;
    };
    const Case cases[] = {
        {"no_such_file.ies", "no such IES file"},
        {"bad_truncated.ies", "truncated numeric block"},
        {"bad_truncated_header.ies", "expected 13 values"},
        {"bad_wrong_count.ies", "wrong count of values"},
        {"bad_tilt_include.ies", "TILT=INCLUDE is not supported"},
        {"bad_tilt_file.ies", "TILT=lamp.tlt (a tilt file) is not supported"},
        {"bad_nonincreasing.ies", "vertical angles must increase: 10 then 5"},
        {"bad_negative.ies", "negative candela value -1000"},
        {"bad_version.ies", "unknown format version"},
        {"bad_no_tilt.ies", "no TILT= line"},
        {"bad_not_number.ies", "expected a number (vertical angles), got \"ten\""},
        {"bad_horizontal_range.ies", "horizontal angles 0 .. 120"},
    };
    for (const Case& c : cases) {
        INFO(c.file);
        try {
            loadIesDistribution(kFixtures + c.file, {0, -1, 0});
            FAIL("no error");
        } catch (const InputError& e) {
            const std::string msg = e.what();
            INFO(msg);
            CHECK_THAT(msg, Contains(std::string(c.file) + ": "));
            CHECK_THAT(msg, Contains(c.problem));
        }
    }
    CHECK_THROWS_WITH(loadIesDistribution(kFixtures + "bad_negative.ies", {0, -1, 0}),
                      Contains("line 14:"));
}

TEST_CASE("a point light with an IES file gets the file's candela", "[io][analytic]") {
    SECTION("no amount key: I(nadir) = 1000 cd, E 2 m below = 1000 / 4 lx") {
        const LoadedScene s =
            loadIesScene(R"({"type": "point", "position": [0, 0, 0], "spectrum": "A",
                                               "distribution": {"ies": "cosine_c0.ies"}})");
        const Light& light = *s.scene->lights().at(0);
        CHECK(candelasFromSpectralIntensity(*light.deltaSpectrum()) == Approx(1000).epsilon(1e-9));
        Vec3 wi;
        double dist = 0;
        CHECK(light.deltaFactor({0, -2, 0}, &wi, &dist) * dist * dist ==
              Approx(1.0));  // shape at nadir
        // The sensor integrates the spectrum at 1 nm, the amount with the V table: 1.5e-6 apart.
        CHECK(illuminanceBelow(s) == Approx(250).epsilon(1e-5));
    }
    SECTION("a custom axis turns the nadir: axis [1, 0, 0] leaves nothing straight down") {
        const LoadedScene s =
            loadIesScene(R"({"type": "point", "position": [0, 0, 0], "spectrum": "A",
                                               "axis": [1, 0, 0], "distribution": {"ies": "cosine_c0.ies"}})");
        CHECK(illuminanceBelow(s) == Approx(0).margin(1e-9));
    }
    SECTION("flux rescales: 500 lm -> I0 = 500 / pi cd") {
        const LoadedScene s =
            loadIesScene(R"({"type": "point", "position": [0, 0, 0], "spectrum": "D65",
                                               "distribution": {"ies": "cosine_c0.ies"},
                                               "flux": {"value": 500, "unit": "lm"}})");
        CHECK(candelasFromSpectralIntensity(*s.scene->lights().at(0)->deltaSpectrum()) ==
              Approx(500 / kPi).epsilon(1e-4));
        CHECK(illuminanceBelow(s) == Approx(500 / kPi / 4).epsilon(1e-4));
    }
    SECTION("intensity rescales the peak") {
        const LoadedScene s =
            loadIesScene(R"({"type": "point", "position": [0, 0, 0], "spectrum": "E",
                                               "distribution": {"ies": "quad_h90.ies"},
                                               "intensity": {"value": 3000, "unit": "cd"}})");
        CHECK(candelasFromSpectralIntensity(*s.scene->lights().at(0)->deltaSpectrum()) ==
              Approx(3000).epsilon(1e-9));
        CHECK(illuminanceBelow(s) ==
              Approx(3000 / 4.0).epsilon(1e-5));  // nadir is a peak of quad_h90
    }
    SECTION("multiplier and ballast factor reach the scene") {
        const LoadedScene s =
            loadIesScene(R"({"type": "point", "position": [0, 0, 0], "spectrum": "A",
                                               "distribution": {"ies": "cosine_mult_ballast.ies"}})");
        CHECK(illuminanceBelow(s) == Approx(250).epsilon(1e-5));
    }
}

TEST_CASE("bad IES distributions in a scene name lights[i].distribution", "[io]") {
    const auto fails = [](const std::string& light, const std::string& key,
                          const std::string& problem) {
        INFO(light);
        try {
            loadIesScene(light);
            FAIL("no error");
        } catch (const InputError& e) {
            const std::string msg = e.what();
            INFO(msg);
            CHECK(msg.rfind("test.json:", 0) == 0);
            CHECK_THAT(msg, Contains(": " + key + ": ") && Contains(problem));
        }
    };
    fails(
        R"({"type": "point", "position": [0, 0, 0], "spectrum": "A", "distribution": {"ies": "missing.ies"}})",
        "lights[0].distribution.ies", "missing.ies: no such IES file");
    fails(
        R"({"type": "point", "position": [0, 0, 0], "spectrum": "A", "distribution": {"ies": "bad_tilt_include.ies"}})",
        "lights[0].distribution.ies", "TILT=INCLUDE");
    fails(R"({"type": "point", "position": [0, 0, 0], "spectrum": "A",
              "distribution": {"ies": "cosine_c0.ies", "scale": 2}})",
          "lights[0].distribution.scale", "unknown key");
    fails(R"({"type": "point", "position": [0, 0, 0], "spectrum": "A", "distribution": {}})",
          "lights[0].distribution.ies", "missing required key");
    fails(
        R"({"type": "point", "position": [0, 0, 0], "spectrum": "A", "distribution": {"ies": 3}})",
        "lights[0].distribution.ies", "");
    fails(
        R"({"type": "point", "position": [0, 0, 0], "spectrum": "A", "distribution": {"ies": "cosine_c0.ies"},
              "intensity": {"value": 1, "unit": "cd"}, "flux": {"value": 1, "unit": "lm"}})",
        "lights[0].flux", "exactly one");
}

TEST_CASE("the ballast-lamp photometric factor of 1986 and 1991 files multiplies, later not",
          "[io]") {
    // The field after the ballast factor: LM-63-1986 and -1991's ballast-lamp photometric factor
    // (IES definition: the ratio of the luminaire's lumens with the given ballast and lamp to
    // those photometered), "future use" from LM-63-1995 on. Candela ignored it in every version.
    auto file = [](const std::string& version_line) {
        return version_line + "TILT=NONE\n1 -1 2.0 1 1 1 2 0 0 0\n0.8 0.9 30\n0\n0\n100\n";
    };
    const IesFile old_1986 = parseIesText(file(""), "a.ies");
    CHECK(old_1986.version == "LM-63-1986");
    CHECK(old_1986.intensityFactor() == Approx(2.0 * 0.8 * 0.9));
    CHECK(parseIesText(file("IESNA91\n"), "b.ies").intensityFactor() == Approx(2.0 * 0.8 * 0.9));
    CHECK(parseIesText(file("IESNA:LM-63-1995\n"), "c.ies").intensityFactor() == Approx(2.0 * 0.8));
    CHECK(parseIesText(file("IESNA:LM-63-2002\n"), "d.ies").intensityFactor() == Approx(2.0 * 0.8));
    // 0 (what writers that did not know the field put there) reads as no factor, not as a black
    // lamp.
    const std::string zero = "TILT=NONE\n1 -1 2.0 1 1 1 2 0 0 0\n0.8 0 30\n0\n0\n100\n";
    CHECK(parseIesText(zero, "z.ies").intensityFactor() == Approx(2.0 * 0.8));
}

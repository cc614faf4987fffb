// `candela measure` end to end (SPEC.md sections 2, 3 and 5): runs the built binary
// (CANDELA_BINARY) on small scenes written to a scratch folder and checks the sensor JSON on
// stdout: its keys, array shapes, the summary against the values, the grid's point order, the
// inverse-square law and the cosine law for a point light (exact: direct light of point lights
// is computed, not sampled), a furnace-like dome, and determinism across runs and thread counts.

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <random>
#include <set>
#include <sstream>
#include <string>

#include "cli_harness.h"
#include "picture_io/spectral_exr.h"

namespace fs = std::filesystem;
using Catch::Matchers::Contains;
using nlohmann::json;

using namespace candela::test;

namespace {

constexpr double kPi = 3.14159265358979323846;

// `candela measure` on `scene`, which must succeed; returns the parsed stdout.
json measure(const TempDir& dir, const json& scene, const std::string& options = "") {
    writeScene(dir, scene);
    const Run r = cli("measure scene.json " + options, dir);
    INFO("stderr: " << r.err);
    REQUIRE(r.exit_code == 0);
    return json::parse(r.out);
}

// A point light of 100 cd, 2 m above the origin, and nothing else.
json pointLightScene(const json& points) {
    return {
        {"format", "candela/1"},
        {"render", {{"spp", 4}}},
        {"lights",
         {{{"type", "point"},
           {"position", {0, 2, 0}},
           {"spectrum", "A"},
           {"intensity", {{"value", 100}, {"unit", "cd"}}}}}},
        {"sensors",
         {{{"name", "meter"}, {"type", "irradiance"}, {"normal", {0, 1, 0}}, {"points", points}}}}};
}

}  // namespace

TEST_CASE("measure prints the section 5 sensor document", "[io]") {
    TempDir dir;
    const json j = measure(dir, tinyScene());
    CHECK(j["format"] == "candela-sensors/1");
    CHECK(j["spp"] == 4);
    REQUIRE(j["sensors"].is_array());
    REQUIRE(j["sensors"].size() == 2);

    const json& floor = j["sensors"][0];
    CHECK(floor["name"] == "floor");
    CHECK(floor["type"] == "irradiance");
    REQUIRE(floor["points"].size() == 6);
    for (const char* key : {"irradiance_W_m2", "illuminance_lx", "illuminance_stderr_lx"}) {
        INFO(key);
        REQUIRE(floor[key].is_array());
        CHECK(floor[key].size() == 6);
    }
    const std::vector<double> nm = numbers(floor["wavelengths_nm"]);
    REQUIRE(nm.size() == 47);  // 10 nm bins over 360-830 nm
    CHECK(nm.front() == Approx(365));
    CHECK(nm.back() == Approx(825));
    CHECK(std::is_sorted(nm.begin(), nm.end()));
    REQUIRE(floor["spectral_irradiance_W_m2_nm"].size() == 6);
    for (const json& row : floor["spectral_irradiance_W_m2_nm"]) CHECK(row.size() == nm.size());

    // The summary is of the illuminance values above.
    const std::vector<double> lx = numbers(floor["illuminance_lx"]);
    double sum = 0;
    for (double v : lx) {
        CHECK(v > 0);
        sum += v;
    }
    const double mean = sum / lx.size();
    const double mn = *std::min_element(lx.begin(), lx.end());
    const double mx = *std::max_element(lx.begin(), lx.end());
    const json& s = floor["summary"]["illuminance_lx"];
    CHECK(s["mean"].get<double>() == Approx(mean).epsilon(1e-9));
    CHECK(s["min"].get<double>() == Approx(mn).epsilon(1e-9));
    CHECK(s["max"].get<double>() == Approx(mx).epsilon(1e-9));
    CHECK(s["uniformity_min_mean"].get<double>() == Approx(mn / mean).epsilon(1e-9));
    for (double e : numbers(floor["illuminance_stderr_lx"])) CHECK(e >= 0);

    // Each point's irradiance is the integral of its spectral irradiance (10 nm bins).
    for (size_t p = 0; p < 6; ++p) {
        double integral = 0;
        for (double v : numbers(floor["spectral_irradiance_W_m2_nm"][p])) integral += 10.0 * v;
        CHECK(integral == Approx(floor["irradiance_W_m2"][p].get<double>()).epsilon(1e-6));
    }

    const json& eye = j["sensors"][1];
    CHECK(eye["name"] == "eye");
    CHECK(eye["type"] == "radiance");
    for (const char* key : {"radiance_W_m2_sr", "luminance_cd_m2", "luminance_stderr_cd_m2"}) {
        INFO(key);
        REQUIRE(eye[key].is_array());
        CHECK(eye[key].size() == 1);
    }
    CHECK(eye["luminance_cd_m2"][0].get<double>() > 0);
}

TEST_CASE("measure lists grid points row by row with u fastest", "[io]") {
    // tiny.json's floor grid: origin (-1.5, 0.001, 0.5), edge_u (3, 0, 0), edge_v (0, 0, 1),
    // nu = 3, nv = 2: cell centres x = -1, 0, 1 and z = 0.75, 1.25.
    TempDir dir;
    const json j = measure(dir, tinyScene());
    const json& pts = j["sensors"][0]["points"];
    REQUIRE(pts.size() == 6);
    const double expected[6][3] = {{-1, 0.001, 0.75}, {0, 0.001, 0.75}, {1, 0.001, 0.75},
                                   {-1, 0.001, 1.25}, {0, 0.001, 1.25}, {1, 0.001, 1.25}};
    for (size_t p = 0; p < 6; ++p)
        for (size_t k = 0; k < 3; ++k) {
            INFO("point " << p << " component " << k);
            CHECK(pts[p][k].get<double>() == Approx(expected[p][k]).margin(1e-12));
        }
}

TEST_CASE("measure: 100 cd at 2 m gives 25 lx and the cosine law holds off axis",
          "[io][analytic]") {
    // E = I cos(theta) / d^2. On axis: 100 / 2^2 = 25 lx. At (1.5, 0, 0): d = 2.5 m,
    // cos(theta) = 2 / 2.5 = 0.8, E = 100 * 0.8 / 6.25 = 12.8 lx. Beside and above the lamp
    // (normal up, light below the plane): 0.
    TempDir dir;
    const json j = measure(dir, pointLightScene({{0, 0, 0}, {1.5, 0, 0}, {0, 3, 0}}));
    const json& m = j["sensors"][0];
    const std::vector<double> lx = numbers(m["illuminance_lx"]);
    REQUIRE(lx.size() == 3);
    CHECK(lx[0] == Approx(25.0).epsilon(1e-4));
    CHECK(lx[1] == Approx(12.8).epsilon(1e-4));
    CHECK(lx[2] == Approx(0.0).margin(1e-9));
    // Direct light of a point source is computed, not sampled: no Monte Carlo error.
    for (double e : numbers(m["illuminance_stderr_lx"])) CHECK(e == Approx(0.0).margin(1e-9));
    // Radiometric irradiance follows the same law: ratio 12.8 / 25.
    const std::vector<double> W = numbers(m["irradiance_W_m2"]);
    CHECK(W[0] > 0);
    CHECK(W[1] / W[0] == Approx(12.8 / 25.0).epsilon(1e-6));
    // Watts and lumens are tied by the spectrum's luminous efficacy over 360-830 nm, which
    // `candela spectrum A` reports (about 123 lm/W: most of A's power is beyond 830 nm).
    const Run a = cli("spectrum A --json", dir);
    REQUIRE(a.exit_code == 0);
    const double efficacy_lm_W = json::parse(a.out)["luminous_efficacy_lm_W"].get<double>();
    CHECK(lx[0] / W[0] == Approx(efficacy_lm_W).epsilon(1e-4));
}

TEST_CASE("measure: a uniform dome of 100 cd/m2 gives 100 cd/m2 and 100 pi lx", "[io][analytic]") {
    // Nothing occludes the sensors (SPEC.md section 3): E = L * int cos(theta) dw = pi L.
    TempDir dir;
    const json scene = {
        {"format", "candela/1"},
        {"render", {{"spp", 16}}},
        {"lights",
         {{{"type", "dome"},
           {"spectrum", "D65"},
           {"radiance", {{"value", 100}, {"unit", "cd/m2"}}}}}},
        {"sensors",
         {{{"name", "up"}, {"type", "irradiance"}, {"normal", {0, 1, 0}}, {"points", {{0, 0, 0}}}},
          {{"name", "meter"},
           {"type", "radiance"},
           {"position", {0, 0, 0}},
           {"direction", {1, 0, 0}}}}}};
    const json j = measure(dir, scene);
    const double E = j["sensors"][0]["illuminance_lx"][0].get<double>();
    const double E_err = j["sensors"][0]["illuminance_stderr_lx"][0].get<double>();
    CAPTURE(E, E_err);
    CHECK(std::abs(E - 100 * kPi) <= 3 * E_err + 1e-3 * 100 * kPi);
    const double L = j["sensors"][1]["luminance_cd_m2"][0].get<double>();
    const double L_err = j["sensors"][1]["luminance_stderr_cd_m2"][0].get<double>();
    CAPTURE(L, L_err);
    CHECK(std::abs(L - 100) <= 3 * L_err + 1e-3 * 100);
}

TEST_CASE("measure is deterministic for one --seed, and the seed matters", "[io][statistical]") {
    TempDir dir;
    writeScene(dir, tinyScene());
    const Run a = cli("measure scene.json --seed 5 --spp 8", dir);
    const Run b = cli("measure scene.json --seed 5 --spp 8", dir);
    const Run other = cli("measure scene.json --seed 6 --spp 8", dir);
    INFO(a.err << b.err << other.err);
    REQUIRE(a.exit_code == 0);
    REQUIRE(b.exit_code == 0);
    REQUIRE(other.exit_code == 0);
    CHECK(a.out == b.out);
    // The seed matters (else the check above proves nothing): the floor sees the dome and the
    // sphere through path tracing. The results, not the "run" record, which names the seed.
    CHECK(json::parse(a.out)["sensors"] != json::parse(other.out)["sensors"]);
    CHECK(json::parse(a.out)["spp"] == 8);
}

TEST_CASE("render and measure give the same bytes with 1, 2 and 7 threads over many tiles",
          "[io][statistical]") {
    // The renderer splits the image into tiles of at most 16 x 16 pixels (transport/renderer.cpp)
    // and the sensors into one job per point, handed to TBB workers in whatever order they come:
    // a 96 x 64 image is at least 6 x 4 = 24 tiles and the 12 x 8 grid is 96 jobs, so with more
    // than one thread the work is shared out differently from run to run. Every sample draws
    // from its own stream (seed, pixel or point, sample index), so the outputs must not depend
    // on the thread count: the EXR, the PNG and the sensor JSON written by `render`, and the
    // sensor JSON `measure` prints, compared byte for byte. (--threads only caps TBB, whose
    // default arena has one slot per core: on a 2-core machine --threads 7 runs 2 threads.)
    TempDir dir;
    json scene = tinyScene();
    scene["camera"]["width"] = 96;
    scene["camera"]["height"] = 64;
    scene["sensors"][0]["grid"]["nu"] = 12;
    scene["sensors"][0]["grid"]["nv"] = 8;
    scene["outputs"] = {{"exr", "out.exr"},
                        {"spectral_bin_nm", 10},
                        {"png", "out.png"},
                        {"sensors", "out.sensors.json"}};
    writeScene(dir, scene);
    auto slurp = [&](const std::string& name) {
        std::ifstream in(dir.work / name, std::ios::binary);
        REQUIRE(in);
        std::stringstream s;
        s << in.rdbuf();
        return s.str();
    };
    struct Outputs {
        std::string exr, png, sensors, measured;
    };
    // Low spp keeps this quick; two samples still give every pixel and point its own noise.
    auto run = [&](const std::string& options) {
        const Run r = cli("render scene.json --quiet --spp 2 " + options, dir);
        INFO(options << ": " << r.err);
        REQUIRE(r.exit_code == 0);
        Outputs o{slurp("out.exr"), slurp("out.png"), slurp("out.sensors.json"), ""};
        for (const char* f : {"out.exr", "out.png", "out.sensors.json"}) fs::remove(dir.work / f);
        const Run m = cli("measure scene.json --spp 2 " + options, dir);
        INFO(options << ": " << m.err);
        REQUIRE(m.exit_code == 0);
        o.measured = m.out;
        return o;
    };
    const Outputs one = run("--seed 3 --threads 1");
    REQUIRE(json::parse(one.sensors)["sensors"][0]["points"].size() == 96);
    CHECK(one.exr.size() > 1000);
    for (const char* threads : {"2", "7"}) {
        const Outputs many = run(std::string("--seed 3 --threads ") + threads);
        INFO("--threads " << threads);
        CHECK(many.exr == one.exr);
        CHECK(many.png == one.png);
        CHECK(many.sensors == one.sensors);
        CHECK(many.measured == one.measured);
    }
    // render's sensor file is the document measure prints.
    CHECK(one.sensors == one.measured);
    // The seed reaches every output, else equal bytes above would prove nothing.
    // The pixels and results, not the header's and the "run" record's seed.
    const Outputs other = run("--seed 4 --threads 2");
    auto luminance = [&](const std::string& bytes) {
        writeText(dir.work / "seed.exr", bytes);
        const candela::ExrPlanes planes = candela::readExrPlanes((dir.work / "seed.exr").string());
        REQUIRE(planes.find("luminance") != nullptr);
        return planes.find("luminance")->values;
    };
    CHECK(luminance(other.exr) != luminance(one.exr));
    CHECK(other.png != one.png);
    CHECK(json::parse(other.sensors)["sensors"] != json::parse(one.sensors)["sensors"]);
}

// ---- bad input ------------------------------------------------------------------------------

TEST_CASE("measure bad input: a scene without sensors", "[io]") {
    TempDir dir;
    json scene = tinyScene();
    scene.erase("sensors");
    writeScene(dir, scene);
    const std::set<std::string> before = listing(dir.work);
    const Run r = cli("measure scene.json", dir);
    INFO(r.err);
    CHECK(r.exit_code == 2);
    CHECK(lineCount(r.err) == 1);
    CHECK_THAT(r.err, Contains("scene.json"));
    CHECK_THAT(r.err, Contains("sensors"));
    CHECK(r.out.empty());
    CHECK(listing(dir.work) == before);
}

TEST_CASE("measure bad input: missing file or bad option values or unknown key", "[io]") {
    TempDir dir;
    writeScene(dir, tinyScene());
    struct Case {
        std::string args, must_contain;
    };
    for (const Case& c :
         {Case{"measure nowhere.json", "nowhere.json"}, Case{"measure scene.json --spp 0", "spp"},
          Case{"measure scene.json --spp -3", "spp"},
          Case{"measure scene.json --threads -1", "threads"},
          Case{"measure scene.json --frobnicate", "--frobnicate"}, Case{"measure", "SCENE"}}) {
        const Run r = cli(c.args, dir);
        INFO(c.args << "\nstderr: " << r.err);
        CHECK(r.exit_code == 2);
        CHECK(lineCount(r.err) == 1);
        CHECK_THAT(r.err, Contains(c.must_contain));
        CHECK(r.out.empty());
    }
    json scene = tinyScene();
    scene["sensors"][0]["grid"]["nw"] = 3;
    writeScene(dir, scene, "typo.json");
    const Run r = cli("measure typo.json", dir);
    INFO(r.err);
    CHECK(r.exit_code == 2);
    CHECK_THAT(r.err, Contains("typo.json:"));
    CHECK_THAT(r.err, Contains("sensors[0].grid.nw"));
}

// ---- more closed forms through the command line ---------------------------------------------

namespace {

json sensorAt(const std::string& name, const json& normal, const json& points) {
    return {{"name", name}, {"type", "irradiance"}, {"normal", normal}, {"points", points}};
}

json lightScene(const json& light, const json& sensors) {
    // json::array: a braced list of one json would be that json, not an array of it.
    json j = {{"format", "candela/1"}, {"render", {{"spp", 4}}}};
    j["lights"] = json::array({light});
    j["sensors"] = sensors.is_array() ? sensors : json::array({sensors});
    return j;
}

}  // namespace

TEST_CASE("measure: point light flux and cosine distribution and spot cone", "[io][analytic]") {
    TempDir dir;
    const json points = {{0, 0, 0}, {1.5, 0, 0}, {0.5, 0, 0}};
    SECTION("1000 lm isotropic: I = 1000 / 4 pi cd, E = I / 4 at 2 m") {
        const json j = measure(dir, lightScene({{"type", "point"},
                                                {"position", {0, 2, 0}},
                                                {"spectrum", "D65"},
                                                {"flux", {{"value", 1000}, {"unit", "lm"}}}},
                                               {sensorAt("m", {0, 1, 0}, points)}));
        CHECK(j["sensors"][0]["illuminance_lx"][0].get<double>() ==
              Approx(1000 / (4 * kPi) / 4).epsilon(1e-4));
    }
    SECTION("cosine, I0 = 100 cd along -y: at (1.5, 0, 0) I = 80 cd, E = 80 * 0.8 / 6.25") {
        const json j = measure(dir, lightScene({{"type", "point"},
                                                {"position", {0, 2, 0}},
                                                {"spectrum", "D65"},
                                                {"distribution", "cosine"},
                                                {"axis", {0, -1, 0}},
                                                {"intensity", {{"value", 100}, {"unit", "cd"}}}},
                                               {sensorAt("m", {0, 1, 0}, points)}));
        CHECK(j["sensors"][0]["illuminance_lx"][0].get<double>() == Approx(25.0).epsilon(1e-4));
        CHECK(j["sensors"][0]["illuminance_lx"][1].get<double>() == Approx(10.24).epsilon(1e-4));
    }
    SECTION("spot, 30 deg cone: 25 lx below, 100 cos/d^2 at 14 deg, 0 at 36.9 deg") {
        const json j = measure(dir, lightScene({{"type", "spot"},
                                                {"position", {0, 2, 0}},
                                                {"spectrum", "D65"},
                                                {"direction", {0, -1, 0}},
                                                {"cone_deg", 30},
                                                {"intensity", {{"value", 100}, {"unit", "cd"}}}},
                                               {sensorAt("m", {0, 1, 0}, points)}));
        const double d2 = 4.25, cos_theta = 2 / std::sqrt(4.25);
        CHECK(j["sensors"][0]["illuminance_lx"][0].get<double>() == Approx(25.0).epsilon(1e-4));
        CHECK(j["sensors"][0]["illuminance_lx"][1].get<double>() == Approx(0.0).margin(1e-9));
        CHECK(j["sensors"][0]["illuminance_lx"][2].get<double>() ==
              Approx(100 * cos_theta / d2).epsilon(1e-4));
    }
}

TEST_CASE("measure: a distant light of 1000 lx follows the cosine law", "[io][analytic]") {
    TempDir dir;
    const double s60 = std::sqrt(3.0) / 2;
    const json j = measure(dir, lightScene({{"type", "distant"},
                                            {"direction", {0, -1, 0}},
                                            {"spectrum", "D65"},
                                            {"irradiance", {{"value", 1000}, {"unit", "lx"}}}},
                                           {sensorAt("facing", {0, 1, 0}, {{0, 0, 0}}),
                                            sensorAt("tilted", {s60, 0.5, 0}, {{0, 0, 0}}),
                                            sensorAt("away", {0, -1, 0}, {{0, 0, 0}})}));
    CHECK(j["sensors"][0]["illuminance_lx"][0].get<double>() == Approx(1000).epsilon(1e-4));
    CHECK(j["sensors"][1]["illuminance_lx"][0].get<double>() == Approx(500).epsilon(1e-4));
    CHECK(j["sensors"][2]["illuminance_lx"][0].get<double>() == Approx(0).margin(1e-9));
}

TEST_CASE("measure: a luminance meter aimed at a 50 cd/m2 emitter reads 50 cd/m2",
          "[io][analytic]") {
    TempDir dir;
    const json scene = {
        {"format", "candela/1"},
        {"render", {{"spp", 16}}},
        {"materials", {{"black", {{"type", "diffuse"}, {"albedo", 0}}}}},
        {"shapes",
         {{{"type", "rectangle"},
           {"origin", {-1, -1, -2}},
           {"edge_u", {2, 0, 0}},
           {"edge_v", {0, 2, 0}},
           {"material", "black"},
           {"emission", {{"spectrum", "D65"}, {"radiance", {{"value", 50}, {"unit", "cd/m2"}}}}}}}},
        {"sensors",
         {{{"name", "meter"},
           {"type", "radiance"},
           {"position", {0, 0, 0}},
           {"direction", {0, 0, -1}}},
          {{"name", "behind"},
           {"type", "radiance"},
           {"position", {0, 0, 0}},
           {"direction", {0, 0, 1}}}}}};
    const json j = measure(dir, scene);
    const double L = j["sensors"][0]["luminance_cd_m2"][0].get<double>();
    const double L_err = j["sensors"][0]["luminance_stderr_cd_m2"][0].get<double>();
    CAPTURE(L, L_err);
    CHECK(std::abs(L - 50) <= 3 * L_err + 1e-3 * 50);
    CHECK(j["sensors"][1]["luminance_cd_m2"][0].get<double>() == Approx(0).margin(1e-9));
}

TEST_CASE("measure writes nothing to disk and no progress bar when stderr is not a terminal",
          "[io]") {
    TempDir dir;
    writeScene(dir, tinyScene());
    const std::set<std::string> before = listing(dir.work);
    const Run r = cli("measure scene.json", dir);
    REQUIRE(r.exit_code == 0);
    CHECK(r.err.empty());
    CHECK(listing(dir.work) == before);
    const Run render = cli("render scene.json", dir);  // no --quiet: still silent on a file
    REQUIRE(render.exit_code == 0);
    CHECK(render.err.empty());
}

TEST_CASE("measure bad input: --seed out of range", "[io]") {
    // The scene file's render.seed must be in [0, 2147483647]; on the command line -1 and
    // 2^64 + x are silently taken as 18446744073709551615 instead of exit 2.
    TempDir dir;
    writeScene(dir, tinyScene());
    for (const char* seed : {"-1", "99999999999999999999"}) {
        const Run r = cli(std::string("measure scene.json --seed ") + seed, dir);
        INFO("--seed " << seed << "\nstderr: " << r.err);
        CHECK(r.exit_code == 2);
        CHECK_THAT(r.err, Contains("seed"));
    }
}

TEST_CASE("render.light_sampling: auto and solid_angle agree within their standard errors",
          "[io]") {
    // Sensors 1 m above a grey floor, facing it, under a 1 x 1 m panel 2 m up, beside a grey
    // wall: the light they get comes off the floor and the wall. Under "auto" the vertices one
    // diffuse bounce in (the sensor's own counts as one) sample the panel by Product and those
    // two bounces in by plain area, where R / h < 0.5; under "solid_angle" all of them in solid
    // angle: different estimators of one irradiance. Which vertex takes which strategy, and the
    // closed form, are pinned in tests/transport/test_closed_forms.cpp ("light seen after a
    // diffuse bounce").
    TempDir dir;
    json scene = {
        {"format", "candela/1"},
        {"render", {{"spp", 1024}, {"max_depth", 4}}},
        {"materials",
         {{"grey", {{"type", "diffuse"}, {"albedo", 0.5}}},
          {"black", {{"type", "diffuse"}, {"albedo", 0}}}}},
        {"shapes",
         {{{"type", "rectangle"},
           {"origin", {-5, 0, -5}},
           {"edge_u", {0, 0, 10}},
           {"edge_v", {10, 0, 0}},
           {"material", "grey"}},
          {{"type", "rectangle"},
           {"origin", {3, 0, -5}},
           {"edge_u", {0, 3, 0}},
           {"edge_v", {0, 0, 10}},
           {"material", "grey"}},
          {{"type", "rectangle"},
           {"origin", {-0.5, 2, -0.5}},
           {"edge_u", {1, 0, 0}},
           {"edge_v", {0, 0, 1}},
           {"material", "black"},
           {"emission", {{"spectrum", "D65"}, {"flux", {{"value", 1000}, {"unit", "lm"}}}}}}}},
        {"sensors",
         {{{"name", "down"},
           {"type", "irradiance"},
           {"normal", {0, -1, 0}},
           {"points", {{0, 1, 0}, {0.5, 1, 0}, {1, 1, 0.5}, {2, 1, 0}}}}}}};
    const json by_default = measure(dir, scene, "--threads 1");
    scene["render"]["light_sampling"] = "auto";
    const json automatic = measure(dir, scene, "--threads 1");
    scene["render"]["light_sampling"] = "solid_angle";
    const json solid = measure(dir, scene, "--threads 1");
    CHECK(by_default == automatic);
    const auto& a = automatic["sensors"][0];
    const auto& s = solid["sensors"][0];
    for (size_t i = 0; i < 4; ++i) {
        const double ea = a["illuminance_lx"][i], es = s["illuminance_lx"][i];
        const double sa = a["illuminance_stderr_lx"][i], ss = s["illuminance_stderr_lx"][i];
        CAPTURE(i, ea, sa, es, ss);
        CHECK(ea > 1);
        CHECK(std::abs(ea - es) < 4 * std::hypot(sa, ss));
        CHECK(ea != es);  // the setting reaches the renderer
        CHECK(sa < 0.01 * ea);
    }
}

TEST_CASE("the sensor JSON records the run: seed, sampler, light sampling, depth, wavelengths",
          "[io]") {
    TempDir dir;
    json scene = tinyScene();
    scene["render"]["sampler"] = "independent";
    scene["render"]["light_sampling"] = "solid_angle";
    scene["spectral"]["min_nm"] = 380;
    scene["spectral"]["wavelengths_per_sample"] = 2;
    const json j = measure(dir, scene, "--seed 9 --spp 2");
    REQUIRE(j.contains("run"));
    const json& run = j["run"];
    CHECK(run["seed"] == 9);
    CHECK(run["sampler"] == "independent");
    CHECK(run["light_sampling"] == "solid_angle");
    CHECK(run["max_depth"] == 4);
    CHECK(run["wavelengths_per_sample"] == 2);
    CHECK(numbers(run["wavelength_range_nm"]) == std::vector<double>{380, 830});
    const Run version = cli("--version", dir);
    REQUIRE(run["candela_version"].is_string());
    CHECK_THAT(version.out, Contains(run["candela_version"].get<std::string>()));
    CHECK(!run["candela_version"].get<std::string>().empty());
    // render writes the same record into outputs.sensors.
    REQUIRE(cli("render scene.json --seed 9 --spp 2 --quiet", dir).exit_code == 0);
    std::ifstream in(dir.work / "tiny.sensors.json");
    const json written = json::parse(in);
    CHECK(written["run"] == run);
}

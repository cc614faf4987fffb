// Scene files with an image environment light (scene_io/scene_environment.h): the amounts read
// back through the sensors (radiance of a pixel rgb (1,1,1), illuminance of the upper
// hemisphere about `up`), and every bad input an InputError naming file, key and line.
#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "scene_io/scene_loader.h"
#include "spectral/constants.h"
#include "spectral/error.h"
#include "support/exr_test_writer.h"
#include "support/scratch_dir.h"
#include "transport/sensor.h"

using namespace candela;
using Catch::Contains;
namespace fs = std::filesystem;

namespace {

const fs::path& tmpDir() { return test::processScratchDir("candela-test-environment"); }

// A float RGB EXR of w x h pixels, rgb(x, y) per pixel; returns its file name in tmpDir().
template <class F>
std::string writeMap(const std::string& name, int w, int h, F rgb) {
    ExrTestPart part;
    part.width = w, part.height = h;
    part.channels = {{"R", {}}, {"G", {}}, {"B", {}}};
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const std::array<float, 3> c = rgb(x, y);
            for (int k = 0; k < 3; ++k) part.channels[k].values.push_back(c[k]);
        }
    writeTestExr((tmpDir() / name).string(), {part});
    return name;
}

std::string scene(const std::string& light, const std::string& sensors) {
    return R"({"format": "candela/1",
  "lights": [)" +
           light + R"(],
  "sensors": [)" +
           sensors + "]}";
}

std::vector<SensorResult> measure(const std::string& text, int spp) {
    const LoadedScene s = loadSceneFromText(text, "env.json", tmpDir().string());
    SensorSettings settings;
    settings.spp = spp;
    settings.seed = 5;
    settings.path.max_depth = s.max_depth;
    return evaluateSensors(*s.scene, s.sensors, settings);
}

const char* kUpDown =
    R"({"name": "up", "type": "irradiance", "normal": [0, 1, 0], "points": [[0, 0, 0]]},
  {"name": "down", "type": "irradiance", "normal": [0, -1, 0], "points": [[0, 0, 0]]},
  {"name": "sky", "type": "radiance", "position": [0, 0, 0], "direction": [0.2, 1, 0.1]})";

}  // namespace

TEST_CASE("environment scene: radiance is what a pixel of rgb (1,1,1) reads", "[statistical]") {
    // Constant (1,1,1) map of 100 cd/m2: a luminance meter reads 100 cd/m2 anywhere and a plane
    // E = pi x 100 lx, from either side (the map fills the sphere).
    const std::string f = writeMap("white.exr", 16, 8, [](int, int) {
        return std::array<float, 3>{1, 1, 1};
    });
    const auto r = measure(scene(R"({"type": "environment", "file": ")" + f +
                                     R"(", "radiance": {"value": 100, "unit": "cd/m2"}})",
                                 kUpDown),
                           4000);
    for (int i : {0, 1})
        CHECK(std::abs(r[i].photometric[0] - 100 * kPi) <= 4 * r[i].photometric_stderr[0]);
    CHECK(std::abs(r[2].photometric[0] - 100) <= 4 * r[2].photometric_stderr[0] + 1e-9);
}

TEST_CASE("environment scene: illuminance of the upper hemisphere about up", "[statistical]") {
    // A bluish sky with a warm sun above the horizon, black below: `illuminance` 1000 lx makes an
    // up-facing plane read 1000 lx and a down-facing one 0. With up = +x (the map turned on its
    // side) the plane facing +x reads the 1000 lx instead.
    const int w = 64, h = 32;
    const std::string f = writeMap("sky.exr", w, h, [&](int x, int y) {
        if (y >= h / 2) return std::array<float, 3>{0, 0, 0};
        if (x == 40 && y == 6) return std::array<float, 3>{3000, 2600, 2000};
        return std::array<float, 3>{0.5f, 0.7f, 1.0f};
    });
    const std::string light = R"({"type": "environment", "file": ")" + f + R"(", "up": [0, 1, 0],
      "rotate_deg": 30, "illuminance": {"value": 1000, "unit": "lx"}})";
    const auto r = measure(scene(light, kUpDown), 4000);
    INFO("up " << r[0].photometric[0] << " +- " << r[0].photometric_stderr[0]);
    CHECK(std::abs(r[0].photometric[0] - 1000) <= 4 * r[0].photometric_stderr[0]);
    CHECK(r[0].photometric_stderr[0] < 10);  // NEE + MIS finds the sun
    CHECK(r[1].photometric[0] == 0.0);
    // W/m2: the radiometric reading of the same plane.
    const std::string light_W = R"({"type": "environment", "file": ")" + f + R"(",
      "illuminance": {"value": 50, "unit": "W/m2"}})";
    const auto rw = measure(scene(light_W, kUpDown), 4000);
    CHECK(std::abs(rw[0].radiometric[0] - 50) <= 4 * rw[0].radiometric_stderr[0]);
    const std::string side = R"({"type": "environment", "file": ")" + f + R"(", "up": [1, 0, 0],
      "illuminance": {"value": 1000, "unit": "lx"}})";
    const auto rs = measure(
        scene(side,
              R"({"name": "x", "type": "irradiance", "normal": [1, 0, 0], "points": [[0, 0, 0]]},
                       {"name": "-x", "type": "irradiance", "normal": [-1, 0, 0], "points": [[0, 0, 0]]})"),
        4000);
    CHECK(std::abs(rs[0].photometric[0] - 1000) <= 4 * rs[0].photometric_stderr[0]);
    CHECK(rs[1].photometric[0] == 0.0);
}

TEST_CASE("environment scene: matrix frame and equal-area mapping", "[statistical]") {
    // An equal-area map bright where its own z > 0 (the inner diamond |a| + |b| < 1 of the
    // square, pixel centres), with matrix taking map z to world +y (rows: world = M m): the
    // up-facing plane gets the whole illuminance, the down-facing plane none.
    const int n = 32;
    const std::string f = writeMap("ea.exr", n, n, [&](int x, int y) {
        const double a = 2 * (x + 0.5) / n - 1, b = 2 * (y + 0.5) / n - 1;
        const float v = std::abs(a) + std::abs(b) < 1 ? 1.0f : 0.0f;
        return std::array<float, 3>{v, v, v};
    });
    const std::string light = R"({"type": "environment", "file": ")" + f + R"(",
      "mapping": "equal_area", "matrix": [[1, 0, 0], [0, 0, 1], [0, -1, 0]],
      "illuminance": {"value": 500, "unit": "lx"}})";
    const auto r = measure(scene(light, kUpDown), 4000);
    CHECK(std::abs(r[0].photometric[0] - 500) <= 4 * r[0].photometric_stderr[0]);
    CHECK(r[1].photometric[0] == 0.0);
}

TEST_CASE("environment scene: bad input names file, key and line", "[io]") {
    const std::string ok = writeMap("ok.exr", 8, 4, [](int, int) {
        return std::array<float, 3>{1, 1, 1};
    });
    const std::string neg = writeMap("negative.exr", 8, 4, [](int x, int y) {
        return std::array<float, 3>{1, x == 3 && y == 2 ? -0.5f : 1.0f, 1};
    });
    const std::string nan = writeMap("nan.exr", 8, 4, [](int x, int) {
        return std::array<float, 3>{x == 5 ? NAN : 1.0f, 1, 1};
    });
    const std::string inf = writeMap("inf.exr", 8, 4, [](int x, int) {
        return std::array<float, 3>{1, 1, x == 1 ? INFINITY : 1.0f};
    });
    // A NaN in the green channel of a pixel below the horizon, under an illuminance amount
    // (whose integral only reads the upper half): still rejected, by the loader.
    // A PFM header of 12000 x 12000 pixels and no pixels: refused before 4 GB are allocated.
    const std::string truncated = (tmpDir() / "truncated.pfm").string();
    std::ofstream(truncated, std::ios::binary) << "PF\n12000 12000\n-1.0\n";
    const std::string nan_low = writeMap("nan_low.exr", 8, 4, [](int x, int y) {
        return std::array<float, 3>{1, x == 2 && y == 3 ? NAN : 1.0f, 1};
    });
    const std::string black_top = writeMap("black_top.exr", 8, 4, [](int, int y) {
        const float v = y < 2 ? 0.0f : 1.0f;
        return std::array<float, 3>{v, v, v};
    });
    struct Case {
        std::string light, key, message;
    };
    const std::string R = R"("radiance": {"value": 1, "unit": "cd/m2"})";
    const std::vector<Case> cases = {
        {R"("file": "missing.exr", )" + R, "lights[0].file", "missing.exr"},
        {R"("file": "env.json", )" + R, "lights[0].file", "env.json"},
        {R"("file": ")" + ok + R"(", "mapping": "equal_area", )" + R, "lights[0].mapping",
         "square"},
        {R"("file": ")" + ok + R"(", "mapping": "cube", )" + R, "lights[0].mapping", "cube"},
        // Bad pixels: the message names the image file and the pixel (x from the left, y from
        // the top), under the JSON file, line and key.
        {R"("file": ")" + neg + R"(", )" + R, "lights[0].file", "negative.exr\": pixel (3, 2)"},
        {R"("file": ")" + nan + R"(", )" + R, "lights[0].file", "nan.exr\": pixel (5, 0)"},
        {R"("file": ")" + inf + R"(", )" + R, "lights[0].file", "inf.exr\": pixel (1, 0)"},
        {R"("file": ")" + nan_low + R"(", "illuminance": {"value": 10, "unit": "lx"})",
         "lights[0].file", "nan_low.exr\": pixel (2, 3)"},
        {R"("file": ")" + ok + R"(", "radiance": {"value": -1, "unit": "cd/m2"})",
         "lights[0].radiance", ""},
        {R"("file": ")" + ok + R"(", "radiance": {"value": 1, "unit": "lx"})", "lights[0].radiance",
         "unit"},
        {R"("file": ")" + ok + R"(", "illuminance": {"value": 1, "unit": "W/m2/nm"})",
         "lights[0].illuminance.unit", "lx or W/m2"},
        {R"("file": ")" + ok + R"(", )" + R + R"(, "illuminance": {"value": 1, "unit": "lx"})",
         "lights[0].illuminance", "exactly one"},
        {R"("file": ")" + ok + R"(")", "lights[0]", "exactly one amount"},
        {R"("file": ")" + truncated + R"(", "radiance": {"value": 1, "unit": "W/m2/sr"})",
         "lights[0].file", "truncated: its header claims 12000 x 12000 pixels"},
        {R"("file": ")" + black_top + R"(", "illuminance": {"value": 1, "unit": "lx"})",
         "lights[0].illuminance", "black above"},
        {R"("file": ")" + ok + R"(", "matrix": [[1, 0, 0], [0, 2, 0], [0, 0, 1]], )" + R,
         "lights[0].matrix", "rotation"},
        {R"("file": ")" + ok +
             R"(", "matrix": [[1, 0, 0], [0, 1, 0], [0, 0, 1]], "up": [0, 1, 0], )" + R,
         "lights[0].up", "not both"},
        {R"("file": ")" + ok + R"(", "up": [0, 0, 0], )" + R, "lights[0].up", ""},
        {R"("file": ")" + ok + R"(", "spectrum": "D65", )" + R, "lights[0]", "spectrum"},
    };
    for (const Case& c : cases) {
        const std::string text =
            "{\"format\": \"candela/1\",\n\"lights\": [\n{\"type\": "
            "\"environment\",\n" +
            c.light + "}]}";
        INFO(text);
        try {
            loadSceneFromText(text, "env.json", tmpDir().string());
            FAIL("no error");
        } catch (const InputError& e) {
            const std::string msg = e.what();
            INFO(msg);
            CHECK_THAT(msg, Contains("env.json:"));
            if (!c.key.empty()) CHECK_THAT(msg, Contains(c.key));
            // The key named once (the black-map message once carried file, line and key twice).
            if (!c.key.empty()) CHECK(msg.find(c.key + ":") == msg.rfind(c.key + ":"));
            if (!c.message.empty()) CHECK_THAT(msg, Contains(c.message));
        }
    }
}

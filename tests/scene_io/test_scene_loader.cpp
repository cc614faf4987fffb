// The scene loader: every key of SPEC.md section 3 read, bad input rejected with the file, the
// line and the key path.
#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "scene_io/json_document.h"
#include "scene_io/scene_loader.h"
#include "transport/sensor.h"
#include "spectral/constants.h"
#include "spectral/error.h"
#include "spectral/photometry.h"

using namespace candela;
using Catch::Contains;

namespace {

LoadedScene load(const std::string& text) {
    return loadSceneFromText(text, "test.json", CANDELA_SOURCE_DIR "/data/scenes");
}

// A minimal valid scene with `extra` spliced into the top-level object.
std::string scene(const std::string& extra) {
    return "{\n\"format\": \"candela/1\",\n\"materials\": {\"w\": {\"type\": \"diffuse\", "
           "\"albedo\": 0.5}}" +
           (extra.empty() ? std::string() : ",\n" + extra) + "\n}";
}

}  // namespace

TEST_CASE("JSON document records the line of every value", "[io]") {
    const auto doc =
        JsonDocument::parse("{\n \"a\": 1,\n \"b\": [\n  2,\n  {\"c\": 3}\n ]\n}", "x.json");
    CHECK(doc.line("/a") == 2);
    CHECK(doc.line("/b/0") == 4);
    CHECK(doc.line("/b/1/c") == 5);
    CHECK(doc.root()["b"][1]["c"] == 3);
    CHECK_THROWS_WITH(JsonDocument::parse("{\n\"a\": 1,\n\"a\": 2}", "x.json"),
                      Contains("x.json:3") && Contains("duplicate key"));
    CHECK_THROWS_WITH(JsonDocument::parse("{\n\"a\": [1, 2\n}", "x.json"), Contains("x.json:3"));
}

TEST_CASE("the shipped Cornell box loads", "[io]") {
    const LoadedScene s = loadScene(CANDELA_SOURCE_DIR "/data/scenes/cornell.json");
    REQUIRE(s.camera);
    CHECK(s.camera->width == 160);
    CHECK(s.sensors.size() == 3);
    CHECK(s.sensors[0].points.size() == 64);
    CHECK(s.scene->shapeCount() == 8);
    CHECK(s.scene->lights().size() == 1);  // the emissive ceiling panel
}

TEST_CASE("render settings default to 64 spp, 64 bounces, seed 0 and 360-830 nm", "[io]") {
    const LoadedScene s = load(scene(""));
    CHECK(s.spp == 64);
    CHECK(s.max_depth == 64);
    CHECK(s.seed == 0);
    CHECK(s.spectral.min_nm == 360);
    CHECK(s.spectral.max_nm == 830);
    CHECK(s.spectral.wavelengths_per_sample == 4);
}

TEST_CASE("light amounts follow SPEC.md section 3", "[io][analytic]") {
    SECTION("a 1000 lm isotropic point has I = 1000 / 4 pi cd") {
        const LoadedScene s =
            load(scene(R"("lights": [{"type": "point", "position": [0, 0, 0], "spectrum": "D65",
                                                        "flux": {"value": 1000, "unit": "lm"}}])"));
        const auto& light = *s.scene->lights().at(0);
        CHECK(candelasFromSpectralIntensity(*light.deltaSpectrum()) ==
              Approx(1000 / (4 * kPi)).epsilon(1e-9));
    }
    SECTION("a cosine point of flux F has I0 = F / pi") {
        const LoadedScene s =
            load(scene(R"("lights": [{"type": "point", "position": [0, 0, 0], "spectrum": "A",
                                                        "distribution": "cosine", "flux": {"value": 500, "unit": "lm"}}])"));
        CHECK(candelasFromSpectralIntensity(*s.scene->lights().at(0)->deltaSpectrum()) ==
              Approx(500 / kPi).epsilon(1e-9));
    }
    SECTION("spectral units multiply the spectrum") {
        const LoadedScene s =
            load(scene(R"("lights": [{"type": "distant", "direction": [0, -1, 0], "spectrum": "E",
                                                        "irradiance": {"value": 2.5, "unit": "W/m2/nm"}}])"));
        CHECK((*s.scene->lights().at(0)->deltaSpectrum())(500) == Approx(2.5));
    }
}

TEST_CASE("JSON nested beyond 512 levels is refused with its line and never a crash", "[io]") {
    // 20 000 levels overflowed the parser's stack (exit 139, no message).
    for (int depth : {600, 20000}) {
        INFO(depth);
        const std::string text = "{\"format\": \"candela/1\",\n\"x\": " + std::string(depth, '[') +
                                 std::string(depth, ']') + "}";
        CHECK_THROWS_AS(JsonDocument::parse(text, "deep.json"), InputError);
        CHECK_THROWS_WITH(JsonDocument::parse(text, "deep.json"),
                          Contains("deep.json:2:") && Contains("deeper than 512 levels"));
    }
    // 512 levels are still JSON (the document's own object is one of them).
    const std::string ok = std::string(511, '[') + std::string(511, ']');
    CHECK(JsonDocument::parse("{\"a\": " + ok + "}", "ok.json").root()["a"].is_array());
    // A byte that is no JSON text is named as a byte, not printed raw into the message.
    CHECK_THROWS_WITH(JsonDocument::parse(std::string("{\"a\": \x01}"), "bin.json"),
                      Contains("bin.json:1:") && Contains("unexpected byte 0x01"));
    CHECK_THROWS_WITH(JsonDocument::parse(std::string("{\"a\": \0}", 8), "nul.json"),
                      Contains("unexpected byte 0x00"));
}

TEST_CASE("spectral bins narrower than 10 000 to the range are refused, never wrapped", "[io]") {
    // 1e-8 nm bins over 360-830 nm wrapped the bin count around 32 bits: one 470 nm bin, exit 0.
    for (const char* bin : {"1e-8", "1e-300", "0.04"}) {
        INFO(bin);
        const std::string text =
            scene(std::string("\"outputs\": {\"spectral_bin_nm\": ") + bin + "}");
        CHECK_THROWS_WITH(
            loadSceneFromText(text, "bins.json", "."),
            Contains("bins.json:4: outputs.spectral_bin_nm") && Contains("at most 10000"));
    }
    // 0.047 nm: 10 000 bins exactly, allowed.
    const LoadedScene s =
        loadSceneFromText(scene("\"outputs\": {\"spectral_bin_nm\": 0.047}"), "bins.json", ".");
    CHECK(s.outputs.spectral_bin_nm == 0.047);
}

TEST_CASE("integers beyond 64 bits are reported as written and not as 2^63 - 1", "[io]") {
    // strtoll saturated 18446744073709551615 to 9223372036854775807, which the message showed.
    CHECK_THROWS_WITH(
        loadSceneFromText(scene("\"render\": {\"seed\": 18446744073709551615}"), "seed.json", "."),
        Contains("seed.json:4: render.seed") && Contains("1.8446744073709552e+19"));
    CHECK_THROWS_WITH(
        loadSceneFromText(scene(R"("lights": [{"type": "dome", "spectrum": "blackbody:inf",
            "radiance": {"value": 1, "unit": "W/m2/sr"}}])"),
                          "bb.json", "."),
        Contains("lights[0].spectrum") && Contains("'blackbody:inf'") && Contains("finite"));
}

TEST_CASE("bad scene input names the file, the line and the key path", "[io]") {
    struct Case {
        const char* what;
        std::string text;
        const char* key;
    };
    const std::vector<Case> cases = {
        {"unknown top-level key", scene("\"lamps\": []"), "lamps"},
        {"wrong format", "{\"format\": \"candela/2\"}", "format"},
        {"two amounts", scene(R"("lights": [{"type": "point", "position": [0,0,0], "spectrum": "A",
            "intensity": {"value": 1, "unit": "cd"}, "flux": {"value": 1, "unit": "lm"}}])"),
         "lights[0].flux"},
        {"no amount",
         scene(R"("lights": [{"type": "point", "position": [0,0,0], "spectrum": "A"}])"),
         "lights[0]"},
        {"wrong unit", scene(R"("lights": [{"type": "point", "position": [0,0,0], "spectrum": "A",
            "intensity": {"value": 1, "unit": "lx"}}])"),
         "lights[0].intensity.unit"},
        {"unknown spectrum", scene(R"("lights": [{"type": "dome", "spectrum": "D66",
            "radiance": {"value": 1, "unit": "W/m2/sr"}}])"),
         "lights[0].spectrum"},
        {"negative temperature", scene(R"("lights": [{"type": "dome", "spectrum": "blackbody:-5",
            "radiance": {"value": 1, "unit": "W/m2/sr"}}])"),
         "lights[0].spectrum"},
        {"albedo above 1",
         "{\"format\": \"candela/1\", \"materials\": {\"hot\": {\"type\": \"diffuse\", \"albedo\": "
         "1.2}}}",
         "materials.hot.albedo"},
        {"tabulated albedo above 1",
         "{\"format\": \"candela/1\", \"materials\": {\"t\": {\"type\": \"diffuse\",\n"
         "\"albedo\": {\"nm\": [400, 700], \"values\": [0.5, 1.01]}}}}",
         "materials.t.albedo"},
        {"rgb out of range",
         "{\"format\": \"candela/1\", \"materials\": {\"t\": {\"type\": \"diffuse\",\n"
         "\"albedo\": {\"rgb\": [0.5, 1.5, 0]}}}}",
         "materials.t.albedo.rgb[1]"},
        {"zero radius",
         scene(
             R"("shapes": [{"type": "sphere", "center": [0,0,0], "radius": 0, "material": "w"}])"),
         "shapes[0].radius"},
        {"parallel edges",
         scene(R"("shapes": [{"type": "rectangle", "origin": [0,0,0], "edge_u": [1,0,0],
            "edge_v": [2,0,0], "material": "w"}])"),
         "shapes[0].edge_v"},
        {"missing mesh",
         scene(R"("shapes": [{"type": "mesh", "file": "no_such.obj", "material": "w"}])"),
         "shapes[0].file"},
        {"unknown material",
         scene(
             R"("shapes": [{"type": "sphere", "center": [0,0,0], "radius": 1, "material": "x"}])"),
         "shapes[0].material"},
        {"unknown shape key",
         scene(R"("shapes": [{"type": "disk", "center": [0,0,0], "normal": [0,1,0],
            "radius": 1, "material": "w", "colour": 1}])"),
         "shapes[0].colour"},
        {"decreasing wavelengths", scene(R"("lights": [{"type": "dome",
            "spectrum": {"nm": [500, 400], "values": [1, 1]}, "radiance": {"value": 1, "unit": "W/m2/sr"}}])"),
         "lights[0].spectrum"},
        {"negative light spectrum", scene(R"("lights": [{"type": "dome",
            "spectrum": {"nm": [400, 700], "values": [1, -0.5]}, "radiance": {"value": 1, "unit": "W/m2/sr"}}])"),
         "lights[0].spectrum"},
        {"bad wavelength range",
         "{\"format\": \"candela/1\", \"spectral\": {\"min_nm\": 700, \"max_nm\": 400}}",
         "spectral.max_nm"},
        {"unknown sampler", "{\"format\": \"candela/1\", \"render\": {\"sampler\": \"halton\"}}",
         "render.sampler"},
        {"unknown light sampling",
         "{\"format\": \"candela/1\", \"render\": {\"light_sampling\": \"area\"}}",
         "render.light_sampling"},
        {"sampler not a string", "{\"format\": \"candela/1\", \"render\": {\"sampler\": 3}}",
         "render.sampler"},
        {"spp beyond a double's range", "{\"format\": \"candela/1\", \"render\": {\"spp\": 1e400}}",
         "render.spp"},
        {"too many wavelengths per sample",
         "{\"format\": \"candela/1\", \"spectral\": {\"wavelengths_per_sample\": 9}}",
         "spectral.wavelengths_per_sample"},
        {"sensor with points and grid",
         scene(R"("sensors": [{"type": "irradiance", "normal": [0,1,0],
            "points": [[0,0,0]], "grid": {"origin": [0,0,0], "edge_u": [1,0,0], "edge_v": [0,0,1], "nu": 2, "nv": 2}}])"),
         "sensors[0]"},
    };
    for (const Case& c : cases) {
        INFO(c.what);
        try {
            load(c.text);
            FAIL("no error for: " << c.what);
        } catch (const InputError& e) {
            const std::string msg = e.what();
            INFO(msg);
            CHECK(msg.rfind("test.json:", 0) == 0);
            CHECK_THAT(msg, Contains(std::string(": ") + c.key + ": "));
        }
    }
}

TEST_CASE("render.sampler: sobol by default, independent on request", "[io]") {
    CHECK(load("{\"format\": \"candela/1\"}").sampler == SamplerKind::Sobol);
    CHECK(load("{\"format\": \"candela/1\", \"render\": {\"sampler\": \"independent\"}}")
              .sampler == SamplerKind::Independent);
    CHECK(load("{\"format\": \"candela/1\", \"render\": {\"sampler\": \"sobol\"}}").sampler ==
          SamplerKind::Sobol);
}

TEST_CASE("render.light_sampling: auto by default, solid_angle on request", "[io]") {
    CHECK(load("{\"format\": \"candela/1\"}").light_sampling == LightSamplingRule::Auto);
    CHECK(load("{\"format\": \"candela/1\", \"render\": {\"light_sampling\": \"auto\"}}")
              .light_sampling == LightSamplingRule::Auto);
    CHECK(load("{\"format\": \"candela/1\", \"render\": {\"light_sampling\": "
               "\"solid_angle\"}}")
              .light_sampling == LightSamplingRule::SolidAngle);
}

TEST_CASE("error lines point at the offending value", "[io]") {
    const std::string text =
        "{\n  \"format\": \"candela/1\",\n  \"materials\": {\n    \"w\": {\"type\": \"diffuse\",\n"
        "          \"albedo\": 7}\n  }\n}";
    CHECK_THROWS_WITH(load(text), Contains("test.json:5: materials.w.albedo:"));
}

TEST_CASE("SPEC.md section 3's example scene loads and measures", "[io]") {
    // tests/data/io/spec_example/scene.json is SPEC.md's example verbatim (with a 2 m room.obj).
    const LoadedScene s = loadScene(CANDELA_TEST_DATA_DIR "/io/spec_example/scene.json");
    REQUIRE(s.camera);
    CHECK(s.camera->width == 256);
    CHECK(s.max_depth == 16);
    CHECK(s.scene->lights().size() == 4);  // point, distant, dome and the emissive rectangle
    REQUIRE(s.sensors.size() == 3);
    CHECK(s.sensors[0].points.size() == 100);
    CHECK(s.outputs.spectral_bin_nm == 10);
    SensorSettings settings;
    settings.spp = 8;
    settings.path.max_depth = s.max_depth;
    const auto r = evaluateSensors(*s.scene, s.sensors, settings);
    // The desk point lies inside the red sphere (centre 0.5 m up, radius 0.5 m): no light at all.
    CHECK(r[1].photometric[0] == 0.0);
    CHECK(r[0].photometric[50] > 0.0);
    CHECK(r[2].photometric[0] > 0.0);
}

// `candela render` and `convert` for sensors (SPEC.md sections 3 and 5): each sensor's own "spp",
// overridden by --spp; a grid's lux map written by render (decoded by png_decode.h); and
// convert sensors.json --to falsecolor --sensor NAME. Split from test_cli_render.cpp.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <numbers>
#include <optional>
#include <random>
#include <regex>
#include <set>
#include <sstream>
#include <string>

#include "cli_harness.h"
#include "picture_io/spectral_exr.h"
#include "png_decode.h"

using namespace candela;
namespace fs = std::filesystem;
using Catch::Matchers::Contains;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;
using nlohmann::json;

using namespace candela::test;

// ---- sensors: their own spp, lux maps ------------------------------------------------------

namespace {

// A 1 m x 1 m emitter of 1000 cd/m2 (D65) facing down at height 2 m over two sensors at the
// same points: "own" with its own spp, "scene" with render.spp.
json sppScene(int render_spp, std::optional<int> own_spp) {
    json own = {{"name", "own"},
                {"type", "irradiance"},
                {"normal", {0, 1, 0}},
                {"points", {{0, 0, 0}, {0.7, 0, 0.2}}}};
    if (own_spp) own["spp"] = *own_spp;
    json scene = {{"name", "scene"},
                  {"type", "irradiance"},
                  {"normal", {0, 1, 0}},
                  {"points", {{0, 0, 0}, {0.7, 0, 0.2}}}};
    return {{"format", "candela/1"},
            {"render", {{"spp", render_spp}, {"seed", 3}}},
            {"materials", {{"white", {{"type", "diffuse"}, {"albedo", 0.5}}}}},
            {"shapes",
             {{{"type", "rectangle"},
               {"origin", {-0.5, 2, -0.5}},
               {"edge_u", {1, 0, 0}},
               {"edge_v", {0, 0, 1}},  // normal edge_u x edge_v = -y: facing the floor
               {"material", "white"},
               {"emission",
                {{"spectrum", "D65"}, {"radiance", {{"value", 1000}, {"unit", "cd/m2"}}}}}}}},
            {"sensors", {own, scene}},
            {"outputs", {{"sensors", "out.sensors.json"}}}};
}

json renderSensors(const json& scene, const std::string& options = "") {
    TempDir dir;
    writeScene(dir, scene, "s.json");
    const Run r = cli("render s.json --quiet" + options, dir);
    INFO(r.err);
    REQUIRE(r.exit_code == 0);
    std::ifstream in(dir.work / "out.sensors.json");
    return json::parse(in);
}

}  // namespace

TEST_CASE("render: a sensor's own spp is used and reported, unless --spp is given",
          "[io][statistical]") {
    const json mixed = renderSensors(sppScene(4, 256));
    CHECK(mixed["spp"] == 4);  // render.spp
    REQUIRE(mixed["sensors"].size() == 2);
    const json& own = mixed["sensors"][0];
    CHECK(own["spp"] == 256);
    CHECK(mixed["sensors"][1]["spp"] == 4);
    // Used: the sensor's estimates are those of a scene whose render.spp is 256 (a sensor's
    // samples depend on its own spp and the seed only).
    const json all256 = renderSensors(sppScene(256, std::nullopt));
    CHECK(all256["sensors"][0]["spp"] == 256);
    CHECK(own["illuminance_lx"] == all256["sensors"][0]["illuminance_lx"]);
    CHECK(own["illuminance_stderr_lx"] == all256["sensors"][0]["illuminance_stderr_lx"]);
    CHECK(mixed["sensors"][1]["illuminance_lx"] != all256["sensors"][1]["illuminance_lx"]);

    // And right: under the middle of the square, E = pi L F with the configuration factor of a
    // point under a parallel rectangle, four 0.5 m x 0.5 m corners at h = 2 m (A = B = 0.25):
    // F = 4 / (2 pi) [A / sqrt(1 + A^2) atan(B / sqrt(1 + A^2)) + (A <-> B)] = 0.0734767, so
    // E = 230.83 lx, within 4 of the 256-spp standard errors (capped at 2 %).
    const double a = 0.25, s = std::sqrt(1 + a * a);
    const double f = 4 / (2 * std::numbers::pi) * 2 * (a / s * std::atan(a / s));
    const double expected_lx = std::numbers::pi * 1000 * f;
    CHECK_THAT(expected_lx, WithinRel(230.83, 1e-4));
    const double lx = own["illuminance_lx"][0], se = own["illuminance_stderr_lx"][0];
    CAPTURE(lx, se, expected_lx);
    CHECK(se < 0.02 * expected_lx / 4);
    CHECK(std::abs(lx - expected_lx) < 4 * se);
    // At 4 spp the other sensor's error is larger: sqrt(64) = 8 times in expectation.
    CHECK(mixed["sensors"][1]["illuminance_stderr_lx"][0].get<double>() > 3 * se);

    // --spp overrides every sensor's own spp too, and is what each reports.
    const json forced = renderSensors(sppScene(4, 256), " --spp 8");
    const json all8 = renderSensors(sppScene(8, std::nullopt));
    CHECK(forced["spp"] == 8);
    for (size_t k = 0; k < 2; ++k) {
        INFO("sensor " << k);
        CHECK(forced["sensors"][k]["spp"] == 8);
        CHECK(forced["sensors"][k]["illuminance_lx"] == all8["sensors"][k]["illuminance_lx"]);
    }
}

namespace {

// A point light of 100 cd (A) at (0.3, 2, -0.2) over two grid sensors (exact direct light: no
// noise): "floor", 4 x 3 cells over 2 m x 1.5 m with a lux map, and "desk", 5 x 2 cells.
json luxmapScene() {
    auto grid = [](const char* name, json origin, json edge_u, json edge_v, int nu, int nv) {
        return json{
            {"name", name},
            {"type", "irradiance"},
            {"normal", {0, 1, 0}},
            {"grid",
             {{"origin", origin}, {"edge_u", edge_u}, {"edge_v", edge_v}, {"nu", nu}, {"nv", nv}}}};
    };
    json floor = grid("floor", {-1, 0, 0.75}, {2, 0, 0}, {0, 0, -1.5}, 4, 3);
    floor["luxmap"] = "maps/floor.lux.png";  // relative to the scene file
    return {{"format", "candela/1"},
            {"render", {{"spp", 4}}},
            {"lights",
             {{{"type", "point"},
               {"position", {0.3, 2, -0.2}},
               {"spectrum", "A"},
               {"intensity", {{"value", 100}, {"unit", "cd"}}}}}},
            {"sensors",
             {floor,
              grid("desk", {0.2, 0.75, -0.3}, {0.6, 0, 0}, {0, 0, 0.6}, 5, 2),
              {{"name", "eye"},
               {"type", "radiance"},
               {"position", {0, 1, 0}},
               {"direction", {0, -1, 0}}}}},
            {"outputs", {{"sensors", "lux.sensors.json"}}}};
}

}  // namespace

TEST_CASE("render writes a grid's luxmap: its cells in place, on a linear scale, with a legend",
          "[io]") {
    TempDir dir;
    writeScene(dir, luxmapScene(), "project/lux.json");
    fs::create_directories(dir.work / "project" / "maps");
    const Run r = cli("render project/lux.json --quiet", dir);
    INFO(r.err);
    REQUIRE(r.exit_code == 0);
    CHECK(listing(dir.work) == std::set<std::string>{"project/lux.json", "project/quad.obj",
                                                     "project/lux.sensors.json",
                                                     "project/maps/floor.lux.png"});
    std::ifstream in(dir.work / "project" / "lux.sensors.json");
    const json floor = json::parse(in)["sensors"][0];
    REQUIRE(floor["name"] == "floor");
    const std::vector<double> lux = floor["illuminance_lx"].get<std::vector<double>>();
    REQUIRE(lux.size() == 12);

    // picture_io/lux_map.h: blocks of max(8, ceil(320 / nu)) = 80 px, so the map is 320 x 240, with
    // the legend panel on the right.
    const Picture map = readPng(dir.work / "project" / "maps" / "floor.lux.png");
    const int block = 80;
    CHECK(mapWidth(map) == 4 * block);
    CHECK(map.height == 3 * block);
    const LegendCensus legend = legendCensus(map);
    CHECK(legend.text > 50);
    CHECK(legend.colour > 12 * 150);  // the bar: 1 em wide (max(12, 240 / 24) = 12 px), tall
    // "lx" in 12 px type: the l's ascender 9 px tall, two glyphs ~0.4 em wide each.
    const TextBand unit = unitText(map);
    INFO("unit text " << unit.width << " x " << unit.height << " px");
    CHECK(unit.height >= 9);
    CHECK(unit.height <= 12);
    CHECK(unit.width > 2 * 12 / 4);
    CHECK(unit.width <= 2 * 12);

    // Cell (i, j), u fastest, is the block at column i and row nv - 1 - j (v up): uniform inside,
    // the brightest cell exactly viridis at 1 (matplotlib's #FDE725, the top of a linear scale
    // from 0 to the maximum), and the green of viridis growing with the lux.
    const size_t brightest = std::max_element(lux.begin(), lux.end()) - lux.begin();
    auto cellPixel = [&](size_t cell, int dx, int dy) {
        const int i = static_cast<int>(cell % 4), j = static_cast<int>(cell / 4);
        return map.at(i * block + dx, (3 - 1 - j) * block + dy);
    };
    for (size_t cell = 0; cell < 12; ++cell) {
        INFO("cell " << cell << ": " << lux[cell] << " lx");
        const std::uint8_t* c = cellPixel(cell, block / 2, block / 2);
        CHECK(std::equal(c, c + 3, cellPixel(cell, 0, 0)));
        CHECK(std::equal(c, c + 3, cellPixel(cell, block - 1, block - 1)));
        if (cell == brightest) CHECK(colourNear(c, 253, 231, 37, 0));
        for (size_t other = 0; other < 12; ++other)
            if (lux[other] < lux[cell]) CHECK(cellPixel(other, 1, 1)[1] <= c[1]);
    }
    // The light is at x = 0.3, z = -0.2: the brightest cell is the one below it, (2, 1).
    CHECK(brightest == 1 * 4 + 2);
}

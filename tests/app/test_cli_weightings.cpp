// The SPEC.md section 6 quantities end to end through the built binary: `candela compare --equal
// melanopic|ppf` (each light keeps its melanopic radiant power or its photosynthetic photon flux,
// and the table and the candela-compare/1 JSON report every quantity's ratio), the inverse-square
// law for melanopic EDI and PPFD under a point light, and `candela convert --to falsecolor
// --quantity melanopic_edi|ppfd|scotopic` maps of a sensor grid with the legend in their units.
//
// Point lights are exact (their direct light is integrated at 1 nm, not sampled), so the equal
// amounts hold to rounding (1e-9). The daylight efficacy ratio the lux follow is computed here
// from the CIE CSV files in data/cie with a trapezoid sum at 1 nm, independently of
// spectral/human_response.h.

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <functional>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "cli_harness.h"
#include "png_decode.h"  // the test decodes the PNGs (the product only writes them)
#include "support/cie_reference.h"

namespace fs = std::filesystem;
using Catch::Matchers::Contains;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;
using nlohmann::json;

using namespace candela::test;

namespace {

constexpr double kKm_lm_W = 683.002;  // SPEC.md section 1

// ------------------------------------------------------------------ CIE tables, read here

// cieColumn and trapezoid: tests/support/cie_reference.h.

struct Tables {
    std::function<double(double)> a, d65, ybar, mel;
};
const Tables& tables() {
    static const Tables t{
        cieColumn("illuminant-a.csv", "value"), cieColumn("illuminant-d65.csv", "value"),
        cieColumn("cie1931-2deg-xyz.csv", "y"), cieColumn("cie-s026-alpha-opic.csv", "mel")};
    return t;
}

// Photopic lm per W-unit of a relative SPD at step h, and melanopic W per unit, each summed over
// its table's range: V = ybar over 360-830 nm, s_mel over 380-780 nm (CIE S 026 Table 2).
double lumens(const std::function<double(double)>& s, double h = 1.0) {
    return kKm_lm_W * trapezoid([&](double l) { return tables().ybar(l) * s(l); }, 360, 830, h);
}
double melanopic(const std::function<double(double)>& s) {
    return trapezoid([&](double l) { return tables().mel(l) * s(l); }, 380, 780, 1.0);
}
// CIE S 026:2018 3.9: DER_mel = K_mel,v(s) / K_mel,v(D65), K_mel,v = melanopic W per lm, both
// sums at the tables' 1 nm.
double melanopicDer(const std::function<double(double)>& s) {
    return (melanopic(s) / lumens(s)) / (melanopic(tables().d65) / lumens(tables().d65));
}
// Lumens and melanopic W per unit of s as the renderer integrates a point light's direct light
// (spectral/integrate.h): s and the weighting linear between their values on the scene's 1 nm
// grid (360-830 nm), the product integrated exactly on every cell.
double lumensSimulated(const std::function<double(double)>& s) {
    return kKm_lm_W * gridProduct(tables().ybar, s, 360, 830);
}
double melanopicSimulated(const std::function<double(double)>& s) {
    return gridProduct(tables().mel, s, 360, 830);
}
// melanopic EDI / lux of a light of spectrum s as simulated: its melanopic W per lm over
// K_mel,v(D65), which S 026 defines by the 1 nm sums.
double ediPerLuxSimulated(const std::function<double(double)>& s) {
    return (melanopicSimulated(s) / lumensSimulated(s)) /
           (melanopic(tables().d65) / lumens(tables().d65));
}

// ------------------------------------------------------------------ scenes and runs

// A point light of 100 cd at (0.3, 2, -0.2) over the floor y = 0, nothing else; the sensor is
// either the points given or a 4 x 3 grid of 2 m x 1.5 m.
json pointLightScene(const std::string& spectrum, const json& sensor_geometry) {
    json sensor = {{"name", "floor"}, {"type", "irradiance"}, {"normal", {0, 1, 0}}};
    sensor.update(sensor_geometry);
    return {{"format", "candela/1"},
            {"render", {{"spp", 4}}},
            {"lights",
             {{{"type", "point"},
               {"position", {0.3, 2, -0.2}},
               {"spectrum", spectrum},
               {"intensity", {{"value", 100}, {"unit", "cd"}}}}}},
            {"sensors", {sensor}}};
}
const json kPoints = {{"points", {{0, 0, 0}, {1, 0, 0.5}, {-0.7, 0, 1.2}}}};
const json kGrid = {{"grid",
                     {{"origin", {-1, 0, 0.75}},
                      {"edge_u", {2, 0, 0}},
                      {"edge_v", {0, 0, -1.5}},
                      {"nu", 4},
                      {"nv", 3}}}};

}  // namespace

// ------------------------------------------------------------------ compare --equal

TEST_CASE("compare --equal melanopic: equal melanopic EDI, lux as the inverse melanopic DERs",
          "[io][analytic]") {
    TempDir dir;
    writeScene(dir, pointLightScene("D65", kPoints));
    const json written = runJson(dir, "measure scene.json")["sensors"][0];
    const json j = runJson(dir, "compare scene.json --spectra A,D65 --equal melanopic --json");
    CHECK(j["format"] == "candela-compare/1");
    CHECK(j["equal"] == "melanopic");
    REQUIRE(j["runs"].size() == 2);
    CHECK(j["runs"][0]["spectrum"] == "A");
    CHECK(j["runs"][1]["spectrum"] == "D65");

    // Each light keeps the melanopic radiant power of the scene as written (D65, 100 cd), so every
    // point's melanopic EDI is the written scene's, for A as for D65.
    const std::vector<double> edi_written = numbers(written["melanopic_edi_lx"]);
    for (const json& run : j["runs"]) {
        const json& s = run["sensors"][0];
        INFO(run["spectrum"]);
        // The runs' sensors are section 5's, with the section 6 keys.
        for (const char* key :
             {"illuminance_lx", "irradiance_W_m2", "melanopic_edi_lx", "ppfd_umol_m2_s",
              "scotopic_illuminance_lx", "alpha_opic_irradiance_W_m2", "summary"})
            CHECK(s.contains(key));
        const std::vector<double> edi = numbers(s["melanopic_edi_lx"]);
        REQUIRE(edi.size() == 3);
        for (size_t p = 0; p < edi.size(); ++p) CHECK_THAT(edi[p], WithinRel(edi_written[p], 1e-9));
        CHECK_THAT(run["ratios"][0]["melanopic_edi_lx"].get<double>(), WithinAbs(1.0, 1e-9));
    }

    // Equal melanopic W: lux = melanopic W / K_mel,v(s), so lux(D65) / lux(A) = K_mel,v(A) /
    // K_mel,v(D65) = DER_mel(A) (CIE S 026 3.9; DER(D65) = 1), each K_mel,v here of the spectrum
    // as simulated (the sensor's integrals of a point light), which differ from S 026's 1 nm
    // sums by a few 1e-5.
    const Tables& t = tables();
    const double der_a = melanopicDer(t.a);
    // Published: Lighting Toolbox (frudawski.de): A at 100 lx has a melanopic EDI of 49.581 lx.
    CHECK_THAT(der_a, WithinAbs(0.49581, 1e-4));
    const double expected = (melanopicSimulated(t.a) / lumensSimulated(t.a)) /
                            (melanopicSimulated(t.d65) / lumensSimulated(t.d65));
    CHECK_THAT(expected, WithinRel(der_a, 1e-4));
    const std::vector<double> lux_a = numbers(j["runs"][0]["sensors"][0]["illuminance_lx"]),
                              lux_d65 = numbers(j["runs"][1]["sensors"][0]["illuminance_lx"]);
    for (size_t p = 0; p < lux_a.size(); ++p)
        CHECK_THAT(lux_d65[p] / lux_a[p], WithinRel(expected, 1e-9));
    CHECK_THAT(j["runs"][1]["ratios"][0]["illuminance_lx"].get<double>(),
               WithinRel(expected, 1e-9));
    CHECK(j["runs"][0]["ratios"][0]["name"] == "floor");
    for (const char* key : {"irradiance_W_m2", "illuminance_lx", "melanopic_edi_lx",
                            "ppfd_umol_m2_s", "scotopic_illuminance_lx"})
        CHECK_THAT(j["runs"][0]["ratios"][0][key].get<double>(), WithinAbs(1.0, 1e-12));
}

TEST_CASE("compare --equal ppf: equal PPFD at every point", "[io][analytic]") {
    TempDir dir;
    writeScene(dir, pointLightScene("D65", kPoints));
    const json written = runJson(dir, "measure scene.json")["sensors"][0];
    const json j = runJson(dir, "compare scene.json --spectra A,D65,F11 --equal ppf --json");
    CHECK(j["equal"] == "ppf");
    REQUIRE(j["runs"].size() == 3);
    const std::vector<double> ppfd_written = numbers(written["ppfd_umol_m2_s"]);
    for (const json& run : j["runs"]) {
        INFO(run["spectrum"]);
        const std::vector<double> ppfd = numbers(run["sensors"][0]["ppfd_umol_m2_s"]);
        REQUIRE(ppfd.size() == 3);
        for (size_t p = 0; p < ppfd.size(); ++p)
            CHECK_THAT(ppfd[p], WithinRel(ppfd_written[p], 1e-9));
        CHECK_THAT(run["ratios"][0]["ppfd_umol_m2_s"].get<double>(), WithinAbs(1.0, 1e-9));
    }
    // A puts most of its power beyond 700 nm: at equal PPF it needs more watts than D65.
    CHECK(j["runs"][1]["ratios"][0]["irradiance_W_m2"].get<double>() < 0.8);
}

TEST_CASE("compare --equal W and lm keep watts and lux - the table shows every quantity",
          "[io][analytic]") {
    TempDir dir;
    writeScene(dir, pointLightScene("D65", kPoints));
    const json w = runJson(dir, "compare scene.json --spectra A,F11 --json");
    CHECK(w["equal"] == "W");
    CHECK_THAT(w["runs"][1]["ratios"][0]["irradiance_W_m2"].get<double>(), WithinAbs(1.0, 1e-9));
    const json lm = runJson(dir, "compare scene.json --spectra A,F11 --equal lm --json");
    CHECK(lm["equal"] == "lm");
    CHECK_THAT(lm["runs"][1]["ratios"][0]["illuminance_lx"].get<double>(), WithinAbs(1.0, 1e-9));

    const Run table = cli("compare scene.json --spectra A,F11 --equal melanopic", dir);
    INFO(table.out << table.err);
    REQUIRE(table.exit_code == 0);
    for (const char* heading :
         {"W/m2", "lx", "mel EDI lx", "PPFD umol/m2/s", "scotopic lx", "ratio to A", "melanopic"})
        CHECK_THAT(table.out, Contains(heading));
}

TEST_CASE("compare bad input: an unknown --equal exits 2 and lists the known ones", "[io]") {
    TempDir dir;
    writeScene(dir, pointLightScene("D65", kPoints));
    const Run r = cli("compare scene.json --spectra A,D65 --equal candle", dir);
    INFO(r.err);
    CHECK(r.exit_code == 2);
    CHECK_THAT(r.err, Contains("candle"));
    CHECK_THAT(r.err, Contains("W, lm, melanopic, ppf"));
    CHECK(lineCount(r.err) == 1);
    CHECK(r.out.empty());
}

// ------------------------------------------------------------------ inverse-square law

TEST_CASE("a point light gives melanopic EDI and PPFD that follow I cos / d^2 like the lux",
          "[io][analytic]") {
    // E_v = I cos(theta) / d^2 with I = 100 cd, cos(theta) = h / d, h = 2 m: E_v = 200 / d^3 lx.
    // One spectrum (A) everywhere, so every weighted quantity is E_v times a constant of the
    // spectrum: melanopic EDI / lux = DER_mel(A) of A as simulated (ediPerLuxSimulated).
    TempDir dir;
    writeScene(dir, pointLightScene("A", kGrid));
    const json s = runJson(dir, "measure scene.json")["sensors"][0];
    const std::vector<double> lux = numbers(s["illuminance_lx"]),
                              edi = numbers(s["melanopic_edi_lx"]),
                              ppfd = numbers(s["ppfd_umol_m2_s"]),
                              scot = numbers(s["scotopic_illuminance_lx"]);
    const json& points = s["points"];
    REQUIRE(lux.size() == 12);
    const double der_a = ediPerLuxSimulated(tables().a);
    CHECK_THAT(der_a, WithinRel(melanopicDer(tables().a), 1e-4));
    for (size_t p = 0; p < lux.size(); ++p) {
        const double dx = points[p][0].get<double>() - 0.3, dy = points[p][1].get<double>() - 2,
                     dz = points[p][2].get<double>() + 0.2;
        const double d = std::sqrt(dx * dx + dy * dy + dz * dz);
        INFO("point " << p << ", d = " << d);
        CHECK_THAT(lux[p], WithinRel(100.0 * (2.0 / d) / (d * d), 1e-9));
        CHECK_THAT(edi[p] / lux[p], WithinRel(edi[0] / lux[0], 1e-9));
        CHECK_THAT(ppfd[p] / lux[p], WithinRel(ppfd[0] / lux[0], 1e-9));
        CHECK_THAT(scot[p] / lux[p], WithinRel(scot[0] / lux[0], 1e-9));
        CHECK_THAT(edi[p] / lux[p], WithinRel(der_a, 1e-9));
    }
}

// ------------------------------------------------------------------ convert --quantity

TEST_CASE("convert --to falsecolor maps a grid's melanopic EDI, PPFD and scotopic lux", "[io]") {
    TempDir dir;
    writeScene(dir, pointLightScene("A", kGrid));
    const Run m = cli("measure scene.json", dir);
    REQUIRE(m.exit_code == 0);
    std::ofstream(dir.work / "floor.sensors.json") << m.out;

    struct Map {
        const char* quantity;
        int unit_glyphs;  // lx | lx (melanopic EDI) | µmol/m²/s (9 code points) | lx (scotopic)
    };
    const Map maps[] = {{"illuminance", 2}, {"melanopic_edi", 18}, {"ppfd", 9}, {"scotopic", 13}};
    std::vector<Picture> pictures;
    double em_px = 0;  // the legend's type size, from the first map's "lx"
    for (const Map& q : maps) {
        const std::string png = std::string(q.quantity) + ".png";
        const Run r = cli("convert floor.sensors.json --to falsecolor --quantity " +
                              std::string(q.quantity) + " -o " + png,
                          dir);
        INFO(q.quantity << ": " << r.err);
        REQUIRE(r.exit_code == 0);
        pictures.push_back(readPng(dir.work / png));
        // The legend's unit in DejaVu Sans: "lx" stands as tall as the l's ascender, 0.76 em;
        // every unit is 0.3 to 0.8 em a code point wide (its glyphs' advances average 0.44 em
        // for "lx" to 0.56 em for "µmol/m²/s"), so each is there, whole, at the legend's size.
        const TextBand unit = unitText(pictures.back());
        INFO("unit text " << unit.width << " x " << unit.height << " px");
        if (em_px == 0) em_px = unit.height / 0.76;
        CHECK(unit.height >= 9);
        CHECK(unit.width > 0.3 * em_px * q.unit_glyphs);
        CHECK(unit.width < 0.8 * em_px * q.unit_glyphs);
    }
    // One spectrum: every quantity is the lux times a constant, so on the linear scale from 0 to
    // each map's maximum the maps are the same picture; only the legends differ.
    const Picture& lux = pictures[0];
    const int w = mapWidth(lux);
    CHECK(w >= 320);  // lux_map.h: at least 320 px wide where the grid allows
    for (size_t k = 1; k < pictures.size(); ++k) {
        INFO(maps[k].quantity);
        REQUIRE(mapWidth(pictures[k]) == w);
        REQUIRE(pictures[k].height == lux.height);
        bool same = true;
        for (int y = 0; y < lux.height; ++y)
            for (int x = 0; x < w; ++x)
                same = same && std::equal(lux.at(x, y), lux.at(x, y) + 3, pictures[k].at(x, y));
        CHECK(same);
    }
}

TEST_CASE("convert bad input: an unknown or missing quantity exits 2 naming it", "[io]") {
    TempDir dir;
    writeScene(dir, pointLightScene("A", kGrid));
    const Run m = cli("measure scene.json", dir);
    REQUIRE(m.exit_code == 0);
    std::ofstream(dir.work / "new.sensors.json") << m.out;
    // A file written before section 6: no melanopic_edi_lx.
    json old = json::parse(m.out);
    old["sensors"][0].erase("melanopic_edi_lx");
    std::ofstream(dir.work / "old.sensors.json") << old.dump();

    struct Case {
        std::string args;
        std::vector<std::string> messages;
    };
    const std::vector<Case> cases = {
        {"convert new.sensors.json --to falsecolor --quantity melatonin -o out.png",
         {"melatonin", "luminance, illuminance, irradiance, melanopic_edi, ppfd, scotopic"}},
        {"convert new.sensors.json --to falsecolor --quantity mesopic -o out.png",
         {"mesopic", "radiance sensors"}},
        {"convert old.sensors.json --to falsecolor --quantity melanopic_edi -o out.png",
         {"old.sensors.json", "\"melanopic_edi_lx\""}},
        // Asked for by name, luminance of an irradiance grid is refused, not drawn as lux.
        {"convert new.sensors.json --to falsecolor --quantity luminance -o out.png",
         {"new.sensors.json", "--quantity luminance", "irradiance, not radiance"}},
    };
    for (const Case& c : cases) {
        const Run r = cli(c.args, dir);
        INFO(c.args << "\n" << r.err);
        CHECK(r.exit_code == 2);
        for (const std::string& msg : c.messages) CHECK_THAT(r.err, Contains(msg));
        CHECK(lineCount(r.err) == 1);
        CHECK_FALSE(fs::exists(dir.work / "out.png"));
    }
    // The old file still maps what it has.
    CHECK(
        cli("convert old.sensors.json --to falsecolor --quantity ppfd -o out.png", dir).exit_code ==
        0);
}

// Lighting measurement from scene files: photometric sources, their normalisation, and sensors,
// pinned to closed forms (CIE 171:2006-style analytic cases).
#include <catch2/catch.hpp>
#include <cmath>
#include <string>

#include "scene_io/scene_loader.h"
#include "spectral/constants.h"
#include "spectral/integrate.h"
#include "spectral/named_spectra.h"
#include "spectral/photometry.h"
#include "transport/sensor.h"

using namespace candela;

namespace {

std::vector<SensorResult> measure(const std::string& text, int spp = 16,
                                  const LoadOptions& options = {}) {
    const LoadedScene s = loadSceneFromText(text, "lighting.json", ".", options);
    SensorSettings settings;
    settings.spp = spp;
    settings.seed = 3;
    settings.path.max_depth = s.max_depth;
    return evaluateSensors(*s.scene, s.sensors, settings);
}

}  // namespace

TEST_CASE("Lambertian point source of 1000 cd, 3 m above a floor: E = I0 h^2 / d^4", "[analytic]") {
    // I(theta) = I0 cos(theta), E = I cos(theta) / d^2 with cos = h / d: E = I0 h^2 / d^4.
    const std::string text = R"({"format": "candela/1",
      "lights": [{"type": "point", "position": [0, 3, 0], "spectrum": "A", "distribution": "cosine",
                  "axis": [0, -1, 0], "intensity": {"value": 1000, "unit": "cd"}}],
      "sensors": [{"name": "floor", "type": "irradiance", "normal": [0, 1, 0],
                   "points": [[0, 0, 0], [1, 0, 0], [2, 0, 1], [3, 0, 0], [0, 0, 4]]}]})";
    const SensorResult r = measure(text).at(0);
    const double h = 3, I0 = 1000;
    CHECK(r.photometric[0] == Approx(111.111111).epsilon(1e-6));
    for (size_t i = 0; i < r.spec.points.size(); ++i) {
        const Vec3 p = r.spec.points[i];
        const double d2 = h * h + p.x * p.x + p.z * p.z;
        CHECK(r.photometric[i] == Approx(I0 * h * h / (d2 * d2)).epsilon(1e-6));
        CHECK(r.photometric_stderr[i] == 0.0);
    }
}

TEST_CASE("luminous flux is conserved: 10000 lm in a closed black box", "[analytic]") {
    // The illuminance integrated over the six inner walls (cell centres x cell areas, a midpoint
    // rule on 40 x 40 cells per wall) must give back the source's 10000 lm.
    std::string sensors;
    const char* walls[6][4] = {
        // origin, edge_u, edge_v, inward normal for a box [-1, 1] x [0, 2] x [-1, 1]
        {"[-1, 0, -1]", "[2, 0, 0]", "[0, 0, 2]", "[0, 1, 0]"},
        {"[-1, 2, -1]", "[2, 0, 0]", "[0, 0, 2]", "[0, -1, 0]"},
        {"[-1, 0, -1]", "[2, 0, 0]", "[0, 2, 0]", "[0, 0, 1]"},
        {"[-1, 0, 1]", "[2, 0, 0]", "[0, 2, 0]", "[0, 0, -1]"},
        {"[-1, 0, -1]", "[0, 0, 2]", "[0, 2, 0]", "[1, 0, 0]"},
        {"[1, 0, -1]", "[0, 0, 2]", "[0, 2, 0]", "[-1, 0, 0]"}};
    std::string shapes;
    for (int w = 0; w < 6; ++w) {
        sensors += std::string(w ? "," : "") + "{\"name\": \"wall" + std::to_string(w) +
                   "\", \"type\": \"irradiance\", \"normal\": " + walls[w][3] +
                   ", \"grid\": {\"origin\": " + walls[w][0] + ", \"edge_u\": " + walls[w][1] +
                   ", \"edge_v\": " + walls[w][2] + ", \"nu\": 40, \"nv\": 40}}";
        shapes += std::string(w ? "," : "") +
                  "{\"type\": \"rectangle\", \"origin\": " + walls[w][0] +
                  ", \"edge_u\": " + walls[w][1] + ", \"edge_v\": " + walls[w][2] +
                  ", \"material\": \"black\"}";
    }
    const std::string text =
        R"({"format": "candela/1", "materials": {"black": {"type": "diffuse", "albedo": 0}},
      "lights": [{"type": "point", "position": [0.2, 0.9, -0.1], "spectrum": "D65", "flux": {"value": 10000, "unit": "lm"}}],
      "shapes": [)" +
        shapes + R"(], "sensors": [)" + sensors + "]}";
    const auto results = measure(text, 1);
    double flux_lm = 0;
    for (const SensorResult& r : results) {
        const double cell_area = 4.0 / (40 * 40);
        for (double e : r.photometric) flux_lm += e * cell_area;
    }
    // Sensors sit on the walls; the ones exactly on a wall see the source unoccluded.
    CHECK(flux_lm == Approx(10000).epsilon(2e-4));
}

TEST_CASE("spot light: full intensity inside cone_deg, zero beyond falloff_deg", "[analytic]") {
    // Spot 2 m above the floor pointing down, cone 20 deg, falloff 30 deg, I0 = 500 cd.
    // At angle theta from the axis the floor point is at r = h tan(theta) and E = I(theta) cos^3 /
    // h^2.
    const double h = 2, I0 = 500;
    std::string pts;
    const double angles[] = {0, 10, 19.5, 25, 29.5, 30.5, 40};
    for (int i = 0; i < 7; ++i)
        pts += std::string(i ? "," : "") + "[" +
               std::to_string(h * std::tan(angles[i] * kPi / 180)) + ", 0, 0]";
    const std::string text = R"({"format": "candela/1",
      "lights": [{"type": "spot", "position": [0, 2, 0], "direction": [0, -1, 0], "cone_deg": 20, "falloff_deg": 30,
                  "spectrum": "D65", "intensity": {"value": 500, "unit": "cd"}}],
      "sensors": [{"name": "floor", "type": "irradiance", "normal": [0, 1, 0], "points": [)" +
                             pts + "]}]}";
    const SensorResult r = measure(text).at(0);
    for (int i = 0; i < 7; ++i) {
        const double t = angles[i] * kPi / 180, c3 = std::pow(std::cos(t), 3);
        INFO("theta " << angles[i] << " E " << r.photometric[i]);
        if (angles[i] < 20)
            CHECK(r.photometric[i] == Approx(I0 * c3 / (h * h)).epsilon(1e-6));
        else if (angles[i] > 30)
            CHECK(r.photometric[i] == 0.0);
        else {
            CHECK(r.photometric[i] < I0 * c3 / (h * h));
            CHECK(r.photometric[i] > 0.0);
        }
    }
    // Smoothstep in cos(theta) between the two edges: halfway in cos gives exactly half.
    const double cmid = 0.5 * (std::cos(20 * kPi / 180) + std::cos(30 * kPi / 180)),
                 tmid = std::acos(cmid);
    const std::string mid = R"({"format": "candela/1",
      "lights": [{"type": "spot", "position": [0, 2, 0], "direction": [0, -1, 0], "cone_deg": 20, "falloff_deg": 30,
                  "spectrum": "D65", "intensity": {"value": 500, "unit": "cd"}}],
      "sensors": [{"name": "mid", "type": "irradiance", "normal": [0, 1, 0], "points": [[)" +
                            std::to_string(h * std::tan(tmid)) + ", 0, 0]]}]}";
    CHECK(measure(mid).at(0).photometric[0] ==
          Approx(0.5 * I0 * std::pow(cmid, 3) / (h * h)).epsilon(1e-5));
}

TEST_CASE("equal-watt spectra compare in lux exactly as their luminous efficacies say",
          "[analytic]") {
    const std::string text = R"({"format": "candela/1",
      "lights": [{"type": "point", "position": [0, 2, 0], "spectrum": "D65", "flux": {"value": 10, "unit": "W"}}],
      "sensors": [{"name": "p", "type": "irradiance", "normal": [0, 1, 0], "points": [[0, 0, 0], [1, 0, 0.5]]}]})";
    const char* names[] = {"A", "D65", "F11", "blackbody:3000"};
    std::vector<double> lux, watts;
    for (const char* n : names) {
        const SpectrumOverride o{namedSpectrum(n), EqualAmount::RadiantPower};
        LoadOptions options;
        options.override_spectrum = &o;
        const SensorResult r = measure(text, 4, options).at(0);
        lux.push_back(r.photometric[0]);
        watts.push_back(r.radiometric[0]);
    }
    for (int i = 1; i < 4; ++i) {
        CHECK(watts[i] == Approx(watts[0]).epsilon(1e-6));
        const double ratio = luminousEfficacy_lm_W(namedSpectrum(names[i]), 360, 830) /
                             luminousEfficacy_lm_W(namedSpectrum(names[0]), 360, 830);
        CHECK(lux[i] / lux[0] == Approx(ratio).epsilon(1e-3));
    }
    // Equal lumens: the lux agree exactly, the watts differ as 1 / efficacy.
    const SpectrumOverride o{namedSpectrum("F11"), EqualAmount::LuminousFlux};
    LoadOptions options;
    options.override_spectrum = &o;
    const SensorResult f11 = measure(text, 4, options).at(0);
    const SensorResult d65 = measure(text, 4).at(0);
    CHECK(f11.photometric[0] == Approx(d65.photometric[0]).epsilon(1e-4));
}

// A light's stated amount is what the sensors read back whatever its spectrum's shape, for sampled
// and for exact (delta) lights alike: spectra with steps (band-pass tables that start and end at
// non-zero values) included. Until the grid integrals of spectral/integrate.h, amounts were
// normalised by the CIE 5 nm summation, which counts a 100 nm band as 105 nm: a dome of
// 10 W/m2/sr read 9.62 and a point light's spectral bins added up to 9.55 of its 10 W/sr.
// Expected values are the amounts themselves (a dome seen by a radiance meter reads its radiance,
// a point light I at d on axis gives E = I / d^2), checked within 4 standard errors of the
// sampled estimates and to rounding for the exact ones.
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdint>
#include <string>
#include <utility>

#include "scene_io/scene_loader.h"
#include "transport/sensor.h"

using namespace candela;

namespace {

// A band 500-600 nm on the 1 nm grid and one whose steps fall between its nodes.
const char* const kBands[] = {R"({"nm": [500, 600], "values": [1, 1]})",
                              R"({"nm": [502.5, 597.3], "values": [1, 1]})"};

// The sensors of a scene file's text, 4096 paths per point.
std::vector<SensorResult> measureText(const std::string& text, uint64_t seed) {
    const LoadedScene s = loadSceneFromText(text, "band.json", ".");
    SensorSettings settings;
    settings.spp = 4096;
    settings.seed = seed;
    return evaluateSensors(*s.scene, s.sensors, settings);
}

std::vector<SensorResult> measure(const std::string& lights, const std::string& sensors) {
    return measureText(
        R"({"format": "candela/1", "lights": [)" + lights + R"(], "sensors": [)" + sensors + "]}",
        3);
}

// An irradiance sensor at the origin facing +y, under the lights at y = 2.
const char* const kSensorBelow =
    R"({"name": "e", "type": "irradiance", "normal": [0, 1, 0], "points": [[0, 0, 0]]})";

double binSum(const SensorResult& r) {
    double sum = 0;
    for (double v : r.spectral.at(0)) sum += v * r.bin_width_nm;
    return sum;
}

}  // namespace

TEST_CASE("a band-pass dome reads back its radiance and luminance", "[io][statistical]") {
    for (const char* band : kBands) {
        INFO(band);
        const std::string meter =
            R"({"name": "m", "type": "radiance", "position": [0, 0, 0], "direction": [1, 0, 0]})";
        const SensorResult w = measure(R"({"type": "dome", "spectrum": )" + std::string(band) +
                                           R"(, "radiance": {"value": 10, "unit": "W/m2/sr"}})",
                                       meter)
                                   .at(0);
        INFO("W/m2/sr: " << w.radiometric[0] << " +- " << w.radiometric_stderr[0]);
        CHECK(std::abs(w.radiometric[0] - 10) <= 4 * w.radiometric_stderr[0] + 1e-6);
        CHECK(w.radiometric_stderr[0] < 1e-3);
        CHECK(binSum(w) == Approx(w.radiometric[0]).epsilon(1e-6));
        const SensorResult v = measure(R"({"type": "dome", "spectrum": )" + std::string(band) +
                                           R"(, "radiance": {"value": 1000, "unit": "cd/m2"}})",
                                       meter)
                                   .at(0);
        INFO("cd/m2: " << v.photometric[0] << " +- " << v.photometric_stderr[0]);
        CHECK(std::abs(v.photometric[0] - 1000) <= 4 * v.photometric_stderr[0] + 1e-4);
        CHECK(v.photometric_stderr[0] < 0.1);
    }
}

TEST_CASE("a band-pass sphere emitter of flux Phi gives E = Phi / (4 pi d^2), sampled",
          "[io][statistical]") {
    // A Lambertian sphere of uniform radiance L and radius r emits Phi = 4 pi^2 r^2 L and gives a
    // plane facing its centre at d the irradiance pi L (r / d)^2 = Phi / (4 pi d^2). Its light is
    // sampled (area light), so this checks the flux rule through the estimator, where the point
    // light's totals above come from the same integrals the amount was scaled by.
    for (const char* band : kBands) {
        INFO(band);
        for (const auto& [value, unit] : {std::pair<double, std::string>{10, "W"},
                                          std::pair<double, std::string>{1000, "lm"}}) {
            const std::string text = std::string(R"({"format": "candela/1",
                "materials": {"black": {"type": "diffuse", "albedo": 0}},
                "shapes": [{"type": "sphere", "center": [0, 2, 0], "radius": 0.1,
                            "material": "black", "emission": {"spectrum": )") +
                                     band + R"(, "flux": {"value": )" + std::to_string(value) +
                                     R"(, "unit": ")" + unit + R"("}}}], "sensors": [)" +
                                     kSensorBelow + "]}";
            const SensorResult r = measureText(text, 5).at(0);
            const bool lm = unit == "lm";
            const double got = lm ? r.photometric[0] : r.radiometric[0];
            const double err = lm ? r.photometric_stderr[0] : r.radiometric_stderr[0];
            const double expected = value / (4 * M_PI * 4);
            INFO(unit << ": " << got << " +- " << err << ", expected " << expected);
            CHECK(std::abs(got - expected) <= 4 * err + 1e-6 * expected);
            CHECK(err < 2e-3 * expected);
        }
    }
}

TEST_CASE("a band-pass point light: E = I / d^2 in W/m2 and lx, and its bins add up to E",
          "[io][analytic]") {
    const std::string sensor = kSensorBelow;
    for (const char* band : kBands) {
        INFO(band);
        const SensorResult w =
            measure(R"({"type": "point", "position": [0, 2, 0], "spectrum": )" + std::string(band) +
                        R"(, "intensity": {"value": 10, "unit": "W/sr"}})",
                    sensor)
                .at(0);
        CHECK(w.radiometric[0] == Approx(10.0 / 4).epsilon(1e-9));
        CHECK(binSum(w) == Approx(10.0 / 4).epsilon(1e-9));
        const SensorResult v =
            measure(R"({"type": "point", "position": [0, 2, 0], "spectrum": )" + std::string(band) +
                        R"(, "intensity": {"value": 1000, "unit": "cd"}})",
                    sensor)
                .at(0);
        CHECK(v.photometric[0] == Approx(1000.0 / 4).epsilon(1e-9));
    }
}

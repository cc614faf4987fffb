// The scene loader's flux -> radiance step for area emitters (SPEC.md section 3, "emission":
// {"flux": ...}), tested through loadSceneFromText and irradiance sensors, never by repeating the
// loader's arithmetic: a Lambertian emitter of area A and flux Phi has radiance
// L = Phi / (pi A) (one-sided) or Phi / (2 pi A) (two-sided, Phi split over both faces), and a
// receiver with view factor F to it reads E = pi L F. Every expected illuminance below is
// Phi F / A (one-sided) or Phi F / (2 A) (two-sided) with F from a closed form (Howell's catalogue
// of configuration factors) and A the shape's area from its dimensions, checked within 4 standard
// errors of the sensor's own estimate AND within 1%.
#include <catch2/catch.hpp>
#include <cmath>
#include <string>
#include <vector>

#include "scene_io/scene_loader.h"
#include "spectral/constants.h"
#include "transport/sensor.h"

using namespace candela;

namespace {

constexpr double kFlux_lm = 1000.0;

// Differential area to a parallel rectangle a x b at distance c, the element below one corner
// (Howell, B-3).
double cornerViewFactor(double a, double b, double c) {
    const double A = a / c, B = b / c;
    const double sa = std::sqrt(1 + A * A), sb = std::sqrt(1 + B * B);
    return (A / sa * std::atan(B / sa) + B / sb * std::atan(A / sb)) / (2 * kPi);
}

// A point at height c below (x, z) inside the projection of the rectangle [x0, x1] x [z0, z1]:
// the sum of the four rectangles that have their corner above the point.
double pointToRectangle(double x, double z, double x0, double x1, double z0, double z1, double c) {
    return cornerViewFactor(x1 - x, z1 - z, c) + cornerViewFactor(x - x0, z1 - z, c) +
           cornerViewFactor(x1 - x, z - z0, c) + cornerViewFactor(x - x0, z - z0, c);
}

// One black shape (albedo 0: no interreflection) with a D65 emission of kFlux_lm lumens, and the
// sensors given; mesh files resolve in tests/data/io.
std::vector<SensorResult> measure(const std::string& shape, bool two_sided,
                                  const std::string& sensors, int spp) {
    const std::string emission = R"("emission": {"spectrum": "D65", "flux": {"value": )" +
                                 std::to_string(kFlux_lm) + R"(, "unit": "lm"}, "two_sided": )" +
                                 (two_sided ? "true" : "false") + "}";
    const std::string text = R"({"format": "candela/1",
      "materials": {"black": {"type": "diffuse", "albedo": 0}},
      "shapes": [{)" + shape +
                             R"(, "material": "black", )" + emission + R"(}],
      "sensors": [)" + sensors +
                             "]}";
    const LoadedScene s = loadSceneFromText(text, "emitter_flux.json", CANDELA_TEST_DATA_DIR "/io");
    SensorSettings settings;
    settings.spp = spp;
    settings.seed = 7;
    settings.path.max_depth = 1;
    return evaluateSensors(*s.scene, s.sensors, settings);
}

void checkIlluminance(const SensorResult& r, size_t i, double expected_lx) {
    const double e = r.photometric.at(i), se = r.photometric_stderr.at(i);
    INFO(r.spec.name << "[" << i << "]: E = " << e << " +- " << se << " lx, expected "
                     << expected_lx);
    CHECK(std::abs(e - expected_lx) <= 4 * se);
    CHECK(std::abs(e - expected_lx) <= 0.01 * expected_lx);
}

}  // namespace

TEST_CASE("flux emitter rectangle: E = Phi F / A below, nothing above unless two-sided",
          "[io][statistical]") {
    // 1 m x 0.8 m at y = 1, edge_u x edge_v = -y (facing down): A = 0.8 m2. Sensors 1 m below at
    // the centre and off-centre, and 1 m above the centre facing down.
    const double A = 1.0 * 0.8;
    const double F_centre = pointToRectangle(0, 0, -0.5, 0.5, -0.4, 0.4, 1.0);
    const double F_off = pointToRectangle(0.3, -0.2, -0.5, 0.5, -0.4, 0.4, 1.0);
    const std::string rectangle =
        R"("type": "rectangle", "origin": [-0.5, 1, -0.4], "edge_u": [1, 0, 0], "edge_v": [0, 0, 0.8])";
    const std::string sensors =
        R"({"name": "below", "type": "irradiance", "normal": [0, 1, 0],
            "points": [[0, 0, 0], [0.3, 0, -0.2]]},
           {"name": "above", "type": "irradiance", "normal": [0, -1, 0], "points": [[0, 2, 0]]})";
    SECTION("one-sided: L = Phi / (pi A)") {
        const auto r = measure(rectangle, false, sensors, 20000);
        checkIlluminance(r[0], 0, kFlux_lm * F_centre / A);  // 277.7 lx
        checkIlluminance(r[0], 1, kFlux_lm * F_off / A);
        CHECK(r[1].photometric[0] == 0.0);
    }
    SECTION("two-sided: L = Phi / (2 pi A), the same on both sides") {
        const auto r = measure(rectangle, true, sensors, 20000);
        checkIlluminance(r[0], 0, kFlux_lm * F_centre / (2 * A));  // 138.9 lx
        checkIlluminance(r[0], 1, kFlux_lm * F_off / (2 * A));
        checkIlluminance(r[1], 0, kFlux_lm * F_centre / (2 * A));
    }
}

TEST_CASE("flux emitter disk: coaxial E = Phi F / A with F = a^2 / (h^2 + a^2)",
          "[io][statistical]") {
    // Radius a = 0.5 m at h = 0.75 m facing down: A = pi a^2; differential element to a parallel
    // coaxial disk, F = a^2 / (h^2 + a^2) = 0.25 / 0.8125 (Howell, B-13).
    const double a = 0.5, h = 0.75, A = kPi * a * a, F = a * a / (h * h + a * a);
    const std::string disk =
        R"("type": "disk", "center": [0, 0.75, 0], "normal": [0, -1, 0], "radius": 0.5)";
    const std::string sensors =
        R"({"name": "below", "type": "irradiance", "normal": [0, 1, 0], "points": [[0, 0, 0]]},
           {"name": "above", "type": "irradiance", "normal": [0, -1, 0], "points": [[0, 1.5, 0]]})";
    SECTION("one-sided") {
        const auto r = measure(disk, false, sensors, 20000);
        checkIlluminance(r[0], 0, kFlux_lm * F / A);  // 391.8 lx
        CHECK(r[1].photometric[0] == 0.0);
    }
    SECTION("two-sided") {
        const auto r = measure(disk, true, sensors, 20000);
        checkIlluminance(r[0], 0, kFlux_lm * F / (2 * A));  // 195.9 lx
        checkIlluminance(r[1], 0, kFlux_lm * F / (2 * A));
    }
}

TEST_CASE("flux emitter sphere: outside E = Phi (r/d)^2 / A, inside Phi / A", "[io][statistical]") {
    // Radius r = 0.3 m: A = 4 pi r^2. A point at distance d from the centre facing it sees the
    // sphere with F = (r/d)^2 (Howell, B-20, the sphere entirely above the horizon); a point
    // inside sees the inner surface over its whole hemisphere, F = 1.
    const double r = 0.3, d = 1.5, A = 4 * kPi * r * r, F_out = (r / d) * (r / d);
    const std::string sensors =
        R"({"name": "outside", "type": "irradiance", "normal": [0, 1, 0], "points": [[0, 0, 0]]},
           {"name": "inside", "type": "irradiance", "normal": [0.3, -1, 0.2],
            "points": [[0.05, 1.45, -0.1]]})";
    SECTION("one-sided, outward: emits outside only") {
        const auto res = measure(R"("type": "sphere", "center": [0, 1.5, 0], "radius": 0.3)", false,
                                 sensors, 40000);
        checkIlluminance(res[0], 0, kFlux_lm * F_out / A);  // Phi / (4 pi d^2) = 35.37 lx
        CHECK(res[1].photometric[0] == 0.0);
    }
    SECTION("one-sided, inside: an integrating sphere of radiance Phi / (pi A)") {
        const auto res =
            measure(R"("type": "sphere", "center": [0, 1.5, 0], "radius": 0.3, "inside": true)",
                    false, sensors, 40000);
        CHECK(res[0].photometric[0] == 0.0);
        checkIlluminance(res[1], 0, kFlux_lm / A);  // 884.2 lx
    }
    SECTION("two-sided: half of the flux on each side") {
        const auto res = measure(R"("type": "sphere", "center": [0, 1.5, 0], "radius": 0.3)", true,
                                 sensors, 40000);
        checkIlluminance(res[0], 0, kFlux_lm * F_out / (2 * A));  // 17.68 lx
        checkIlluminance(res[1], 0, kFlux_lm / (2 * A));          // 442.1 lx
    }
}

TEST_CASE("flux emitter mesh: A is the area of the transformed triangles", "[io][statistical]") {
    // tests/data/io/emitter_square.obj: a 1 m square facing down as four unequal triangles,
    // scaled by (0.8, 1, 0.5) and lifted to y = 1: a 0.8 m x 0.5 m rectangle, A = 0.4 m2.
    const double A = 0.8 * 0.5;
    const double F_centre = pointToRectangle(0, 0, -0.4, 0.4, -0.25, 0.25, 1.0);
    const double F_off = pointToRectangle(-0.2, 0.1, -0.4, 0.4, -0.25, 0.25, 1.0);
    const std::string mesh =
        R"("type": "mesh", "file": "emitter_square.obj",
           "transform": {"scale": [0.8, 1, 0.5], "translate": [0, 1, 0]})";
    const std::string sensors =
        R"({"name": "below", "type": "irradiance", "normal": [0, 1, 0],
            "points": [[0, 0, 0], [-0.2, 0, 0.1]]},
           {"name": "above", "type": "irradiance", "normal": [0, -1, 0], "points": [[0, 2, 0]]})";
    SECTION("one-sided") {
        const auto r = measure(mesh, false, sensors, 20000);
        checkIlluminance(r[0], 0, kFlux_lm * F_centre / A);
        checkIlluminance(r[0], 1, kFlux_lm * F_off / A);
        CHECK(r[1].photometric[0] == 0.0);
    }
    SECTION("two-sided") {
        const auto r = measure(mesh, true, sensors, 20000);
        checkIlluminance(r[0], 0, kFlux_lm * F_centre / (2 * A));
        checkIlluminance(r[0], 1, kFlux_lm * F_off / (2 * A));
        checkIlluminance(r[1], 0, kFlux_lm * F_centre / (2 * A));
    }
}

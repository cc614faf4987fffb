// Goniometric point lights in scene JSON (`"distribution": {"goniometric": image}`): images
// written here (EXR through the test writer, PNG through picture_io), measured with irradiance
// sensors, whose delta-light path is exact: E = I(direction) cos / d^2 (SPEC.md section 3).
// Closed forms:
//   uniform image, I0:             E = I0 / d^2 facing the light, identical to an isotropic light;
//   uniform image, flux F:         I0 = F / (4 pi);
//   top half bright (latlong):     I0 = F / (2 pi) above the equator, 0 below;
//   cosine lobe about the axis:    I(theta) = I0 cos theta, F = pi I0;
//   RGB pixels:                    intensity (R + G + B) / 3 (pbrt-v4's average);
//   8-bit pixels:                  sRGB-decoded, code 128 -> ((128/255 + 0.055)/1.055)^2.4.
#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "geometry/equal_area_sphere.h"
#include "picture_io/png_writer.h"
#include "scene_io/scene_loader.h"
#include "spectral/constants.h"
#include "spectral/error.h"
#include "spectral/photometry.h"
#include "support/exr_test_writer.h"
#include "support/scratch_dir.h"
#include "transport/sensor.h"

using namespace candela;
using Catch::Contains;

namespace {

namespace fs = std::filesystem;

std::string testDir() { return test::processScratchDir("candela-test-goniometric").string(); }

// A single-channel ("Y") float EXR, rows from the top.
void writeY(const std::string& name, int w, int h, const std::vector<float>& y) {
    ExrTestPart part;
    part.width = w, part.height = h;
    part.channels = {{"Y", y, false}};
    writeTestExr(testDir() + "/" + name, {part});
}

void writeRgb(const std::string& name, int w, int h, const std::vector<float>& r,
              const std::vector<float>& g, const std::vector<float>& b) {
    ExrTestPart part;
    part.width = w, part.height = h;
    part.channels = {{"B", b, false}, {"G", g, false}, {"R", r, false}};
    writeTestExr(testDir() + "/" + name, {part});
}

struct Sensor {
    Vec3 point, normal;
};

// The light and one irradiance sensor per point, each facing the light at the origin unless
// `normal` says otherwise; returns the photometric illuminance of each (lx).
std::vector<double> illuminance(const std::string& light_json, const std::vector<Sensor>& at) {
    std::string sensors;
    for (size_t i = 0; i < at.size(); ++i) {
        const Vec3 p = at[i].point, n = at[i].normal;
        char buf[400];
        std::snprintf(buf, sizeof buf,
                      R"(%s{"name": "s%zu", "type": "irradiance", "normal": [%.17g, %.17g, %.17g],)"
                      R"( "points": [[%.17g, %.17g, %.17g]]})",
                      i ? ",\n" : "", i, n.x, n.y, n.z, p.x, p.y, p.z);
        sensors += buf;
    }
    const std::string text = "{\n\"format\": \"candela/1\",\n\"lights\": [" + light_json +
                             "],\n\"sensors\": [\n" + sensors + "]\n}";
    const LoadedScene s = loadSceneFromText(text, "test.json", testDir());
    SensorSettings settings;
    settings.spp = 1;
    std::vector<double> e;
    for (const SensorResult& r : evaluateSensors(*s.scene, s.sensors, settings))
        e.push_back(r.photometric.at(0));
    return e;
}

// A sensor at distance d from the origin toward unit direction u, facing the origin.
Sensor facing(const Vec3& u, double d) { return {u * d, -u}; }

std::string light(const std::string& distribution, const std::string& amount,
                  const std::string& extra = "") {
    return R"({"type": "point", "position": [0, 0, 0], "spectrum": "D65", )" + extra +
           R"("distribution": )" + distribution + ", " + amount + "}";
}

const std::string kCd100 = R"("intensity": {"value": 100, "unit": "cd"})";

}  // namespace

TEST_CASE("goniometric: a uniform image is an isotropic point light, E = I / d^2", "[analytic]") {
    writeY("uniform4.exr", 4, 4, std::vector<float>(16, 0.7f));
    writeY("uniform_ll.exr", 8, 3, std::vector<float>(24, 2.0f));
    const std::vector<Sensor> sensors = {facing({0, -1, 0}, 2),
                                         facing(normalize(Vec3(1, 2, -3)), 3),
                                         facing({1, 0, 0}, 0.5),
                                         facing({0, 0, -1}, 1),
                                         // tilted 60 degrees away from the light: cos = 1/2
                                         {{0, -2, 0}, {std::sqrt(0.75), 0.5, 0}}};
    const double expected[] = {100 / 4.0, 100 / 9.0, 100 / 0.25, 100.0, 0.5 * 100 / 4.0};
    const auto iso = illuminance(light(R"("isotropic")", kCd100), sensors);
    for (const std::string& d :
         {std::string(R"({"goniometric": "uniform4.exr"})"),
          std::string(R"({"goniometric": "uniform4.exr", "interpolation": "nearest"})"),
          std::string(R"({"goniometric": "uniform_ll.exr", "mapping": "latlong"})")}) {
        const auto e = illuminance(light(d, kCd100), sensors);
        INFO(d);
        for (size_t i = 0; i < sensors.size(); ++i) {
            // The sensor integrates the spectrum at 1 nm, the amount uses the V table: 1.5e-6.
            CHECK(e[i] == Approx(expected[i]).epsilon(1e-5));
            CHECK(e[i] == Approx(iso[i]).epsilon(1e-12));
        }
    }
    // flux F: I = F / (4 pi).
    const auto f = illuminance(
        light(R"({"goniometric": "uniform4.exr"})", R"("flux": {"value": 1000, "unit": "lm"})"),
        {facing({0, 1, 0}, 2)});
    CHECK(f[0] == Approx(1000 / (4 * kPi) / 4).epsilon(1e-5));
}

TEST_CASE("goniometric: a top-half-bright image, flux F -> I0 = F / (2 pi) above, 0 below",
          "[analytic]") {
    // latlong 8 x 6, top three rows 1 (theta < 90 degrees about the axis), the rest 0; axis up.
    std::vector<float> y(48, 0.0f);
    for (int i = 0; i < 24; ++i) y[i] = 1.0f;
    writeY("tophalf.exr", 8, 6, y);
    const double i0 = 1000 / (2 * kPi);
    for (const char* interp : {"nearest", "bilinear"}) {
        const std::string d =
            std::string(R"({"goniometric": "tophalf.exr", "mapping": "latlong", )") +
            R"("interpolation": ")" + interp + "\"}";
        const auto e = illuminance(
            light(d, R"("flux": {"value": 1000, "unit": "lm"})", R"("axis": [0, 1, 0], )"),
            {facing({0, 1, 0}, 2), facing(normalize(Vec3(1, 1, 0.5)), 3), facing({0, -1, 0}, 2),
             facing(normalize(Vec3(-0.3, -1, 0.2)), 1)});
        INFO(interp);
        CHECK(e[0] == Approx(i0 / 4).epsilon(1e-5));
        CHECK(e[1] == Approx(i0 / 9).epsilon(1e-5));
        CHECK(e[2] == Approx(0).margin(1e-12));
        CHECK(e[3] == Approx(0).margin(1e-12));
    }
}

TEST_CASE("goniometric: a cosine lobe, I = I0 cos theta about the axis, flux pi I0", "[analytic]") {
    // Equal-area 64 x 64, pixel = max(0, z) at its centre's direction; axis down (the default),
    // so local (X, Y, Z) = (world x, world z, -world y). Bilinear between centres: within 1e-3
    // of cos theta (O(h^2), h = 1/64) away from the map's creases (the square's axes and its
    // diagonal diamond, where a smooth function on the sphere has a kink in the square and the
    // interpolation error is O(h): 4.5% at theta = 60 degrees on the X axis); the flux integral
    // within 1e-3 of pi.
    const int n = 64;
    std::vector<float> y(n * n);
    for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i)
            y[j * n + i] = static_cast<float>(
                std::max(0.0, equalAreaSquareToSphere({(i + 0.5) / n, (j + 0.5) / n}).z));
    writeY("coslobe.exr", n, n, y);
    const double deg = kPi / 180;
    auto world = [&](double theta_deg, double phi_deg) {
        const double t = theta_deg * deg, p = phi_deg * deg;
        return Vec3(std::sin(t) * std::cos(p), -std::cos(t), std::sin(t) * std::sin(p));
    };
    const Vec3 at60 = world(60, 30), at30 = world(30, 200);
    const auto e = illuminance(
        light(R"({"goniometric": "coslobe.exr"})", kCd100),
        {facing({0, -1, 0}, 2), facing(at60, 2), facing(at30, 1), facing({0, 1, 0}, 2)});
    CHECK(e[0] == Approx(100 / 4.0).epsilon(1e-3));
    CHECK(e[1] == Approx(100 * 0.5 / 4).epsilon(1e-3));
    CHECK(e[2] == Approx(100 * std::cos(30 * deg)).epsilon(1e-3));
    CHECK(e[3] == Approx(0).margin(1e-12));
    // flux 1000 lm -> I0 = 1000 / pi cd at nadir.
    const auto f = illuminance(
        light(R"({"goniometric": "coslobe.exr"})", R"("flux": {"value": 1000, "unit": "lm"})"),
        {facing({0, -1, 0}, 1)});
    CHECK(f[0] == Approx(1000 / kPi).epsilon(1e-3));
}

TEST_CASE("goniometric: orientation in the frame, x_axis, y_axis mirror", "[analytic]") {
    // 3 x 3, nearest: the centre pixel along the axis, the bottom row's middle along
    // Y = axis x X, the top row's middle along -Y, the right column's middle along X.
    writeY("nine.exr", 3, 3, {1, 2, 3, 4, 5, 6, 7, 8, 9});
    const std::string d = R"({"goniometric": "nine.exr", "interpolation": "nearest")";
    const std::vector<Sensor> s = {facing({0, -1, 0}, 1), facing({0, 0, 1}, 1),
                                   facing({0, 0, -1}, 1), facing({1, 0, 0}, 1)};
    // Default axis [0, -1, 0]: X = world x, Y = (0, -1, 0) x (1, 0, 0) = +z.
    auto e = illuminance(light(d + "}", kCd100), s);
    CHECK(e[0] == Approx(100 * 5 / 9.0).epsilon(1e-5));
    CHECK(e[1] == Approx(100 * 8 / 9.0).epsilon(1e-5));
    CHECK(e[2] == Approx(100 * 2 / 9.0).epsilon(1e-5));
    CHECK(e[3] == Approx(100 * 6 / 9.0).epsilon(1e-5));
    // y_axis = -(axis x X): the image mirrored top to bottom.
    e = illuminance(light(d + R"(, "y_axis": [0, 0, -1]})", kCd100), s);
    CHECK(e[1] == Approx(100 * 2 / 9.0).epsilon(1e-5));
    CHECK(e[2] == Approx(100 * 8 / 9.0).epsilon(1e-5));
    CHECK(e[3] == Approx(100 * 6 / 9.0).epsilon(1e-5));
    // x_axis = +z: Y = (0, -1, 0) x (0, 0, 1) = -x.
    e = illuminance(light(d + R"(, "x_axis": [0, 0, 1]})", kCd100), s);
    CHECK(e[1] == Approx(100 * 6 / 9.0).epsilon(1e-5));
    CHECK(e[3] == Approx(100 * 2 / 9.0).epsilon(1e-5));
}

TEST_CASE("goniometric: RGB pixels are averaged, 8-bit pixels sRGB-decoded", "[io]") {
    // 3 x 3, nearest: the centre (R, G, B) = (0.2, 0.4, 0.9), mean 0.5; the rest (1, 1, 1).
    std::vector<float> r(9, 1), g(9, 1), b(9, 1);
    r[4] = 0.2f, g[4] = 0.4f, b[4] = 0.9f;
    writeRgb("rgb.exr", 3, 3, r, g, b);
    auto e = illuminance(light(R"({"goniometric": "rgb.exr", "interpolation": "nearest"})", kCd100),
                         {facing({0, -1, 0}, 1), facing({0, 1, 0}, 1)});
    CHECK(e[0] == Approx(100 * 0.5).epsilon(1e-5));
    CHECK(e[1] == Approx(100).epsilon(1e-5));
    // A PNG of grey 128 with a white centre: the centre is the peak; the rest decodes to
    // ((128/255 + 0.055) / 1.055)^2.4 = 0.2158605 (IEC 61966-2-1), or 128/255 when linear.
    Rgb8Image png{3, 3, std::vector<std::uint8_t>(27, 128)};
    for (int c = 0; c < 3; ++c) png.rgb[12 + c] = 255;
    writePng(testDir() + "/grey.png", png);
    const double decoded = std::pow((128 / 255.0 + 0.055) / 1.055, 2.4);
    for (const char* enc : {"", R"(, "encoding": "sRGB")"}) {
        e = illuminance(
            light(std::string(R"({"goniometric": "grey.png", "interpolation": "nearest")") + enc +
                      "}",
                  kCd100),
            {facing({0, -1, 0}, 1), facing({0, 1, 0}, 1)});
        CHECK(e[0] == Approx(100).epsilon(1e-5));
        CHECK(e[1] == Approx(100 * decoded).epsilon(1e-5));
    }
    e = illuminance(
        light(R"({"goniometric": "grey.png", "interpolation": "nearest", "encoding": "linear"})",
              kCd100),
        {facing({0, 1, 0}, 1)});
    CHECK(e[0] == Approx(100 * 128 / 255.0).epsilon(1e-5));
}

TEST_CASE("goniometric: a spot light's cone over a uniform image is the plain spot", "[analytic]") {
    writeY("uniform4.exr", 4, 4, std::vector<float>(16, 0.7f));
    const std::string spot =
        R"({"type": "spot", "position": [0, 0, 0], "spectrum": "D65", "direction": [0, -1, 0],)"
        R"( "cone_deg": 20, "falloff_deg": 40, "flux": {"value": 800, "unit": "lm"})";
    const std::vector<Sensor> s = {facing({0, -1, 0}, 2), facing(normalize(Vec3(0.5, -1, 0)), 2)};
    const auto plain = illuminance(spot + "}", s);
    const auto gonio =
        illuminance(spot + R"(, "distribution": {"goniometric": "uniform4.exr"}})", s);
    for (size_t i = 0; i < s.size(); ++i) CHECK(gonio[i] == Approx(plain[i]).epsilon(1e-6));
}

TEST_CASE("goniometric: bad input names the file, key and line", "[io]") {
    writeY("uniform4.exr", 4, 4, std::vector<float>(16, 0.7f));
    writeY("wide.exr", 4, 2, std::vector<float>(8, 1.0f));
    writeY("negative.exr", 2, 2, {1, 1, -0.5f, 1});
    writeY("nan.exr", 2, 2, {1, std::nanf(""), 1, 1});
    writeY("inf.exr", 2, 2, {1, 1, 1, INFINITY});
    writeY("black.exr", 2, 2, {0, 0, 0, 0});
    { std::ofstream(testDir() + "/not_an_image.exr") << "hello\n"; }
    const auto fails = [](const std::string& light_json, const std::string& key,
                          const std::string& problem) {
        INFO(light_json);
        try {
            illuminance(light_json, {facing({0, -1, 0}, 1)});
            FAIL("no error");
        } catch (const InputError& e) {
            const std::string msg = e.what();
            INFO(msg);
            CHECK(msg.rfind("test.json:3:", 0) == 0);  // the file and the light's line
            CHECK_THAT(msg, Contains(": " + key + ": ") && Contains(problem));
        }
    };
    fails(light(R"({"goniometric": "missing.exr"})", kCd100), "lights[0].distribution.goniometric",
          "missing.exr");
    fails(light(R"({"goniometric": "not_an_image.exr"})", kCd100),
          "lights[0].distribution.goniometric", "not_an_image.exr");
    fails(light(R"({"goniometric": "wide.exr"})", kCd100), "lights[0].distribution.goniometric",
          "wide.exr: the intensity image is 4 x 2 pixels; an equal-area (octahedral) image must be "
          "square");
    fails(light(R"({"goniometric": "negative.exr"})", kCd100), "lights[0].distribution.goniometric",
          "negative.exr: pixel (0, 1)");
    fails(light(R"({"goniometric": "nan.exr"})", kCd100), "lights[0].distribution.goniometric",
          "nan.exr: pixel (1, 0)");
    fails(light(R"({"goniometric": "inf.exr"})", kCd100), "lights[0].distribution.goniometric",
          "finite");
    fails(light(R"({"goniometric": "black.exr"})", kCd100), "lights[0].distribution.goniometric",
          "zero everywhere");
    // No amount: the image is a relative shape.
    fails(
        R"({"type": "point", "position": [0, 0, 0], "spectrum": "D65", "distribution": {"goniometric": "uniform4.exr"}})",
        "lights[0]", "needs exactly one amount key: intensity or flux");
    fails(light(R"({"goniometric": "uniform4.exr"})",
                kCd100 + R"(, "flux": {"value": 1, "unit": "lm"})"),
          "lights[0].flux", "exactly one");
    fails(light(R"({"goniometric": "uniform4.exr"})", R"("intensity": {"value": 1, "unit": "lx"})"),
          "lights[0].intensity.unit", "not a unit of intensity");
    fails(light(R"({"goniometric": "uniform4.exr", "mapping": "cube"})", kCd100),
          "lights[0].distribution.mapping", "unknown value \"cube\"");
    fails(light(R"({"goniometric": "uniform4.exr", "interpolation": "cubic"})", kCd100),
          "lights[0].distribution.interpolation", "unknown value");
    fails(light(R"({"goniometric": "uniform4.exr", "x_axis": [0, 1, 1]})", kCd100),
          "lights[0].distribution.x_axis", "perpendicular");
    fails(light(R"({"goniometric": "uniform4.exr", "x_axis": [1, 0, 0], "y_axis": [1, 0, 1]})",
                kCd100),
          "lights[0].distribution.y_axis", "perpendicular");
    fails(light(R"({"goniometric": "uniform4.exr", "scale": 2})", kCd100),
          "lights[0].distribution.scale", "unknown key");
    fails(light(R"({"goniometric": 7})", kCd100), "lights[0].distribution.goniometric", "");
}

// pbrt-v4's image infinite light (LightSource "infinite" "string filename") imported as an
// equal-area environment light: the JSON it becomes, its errors, and twin renders whose mean
// luminance is derived by hand from pbrt-v4's source (src/pbrt/lights.cpp, LightBase::Create
// "infinite", ImageInfiniteLight::ImageLe; the derivation is in each test).
//
// The map: a 64 x 64 equal-area square (pbrt-v4's EqualAreaSquareToSphere; geometry/
// equal_area_sphere.h) that is rgb (1, 1, 1) at the pixels whose centre has z > 0 -- the inner
// diamond |2u - 1| + |2v - 1| < 1 of the square -- black where z < 0, and 1/2 at the pixels the
// equator (the diamond's edge, along pixel diagonals) cuts in half: a sky of uniform radiance
// over the light's upper hemisphere, to second order in the pixel size.
#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <functional>
#include <string>

#include "mean_luminance.h"
#include "scene_io/pbrt_scene.h"
#include "scene_io/scene_loader.h"
#include "spectral/error.h"
#include "support/exr_test_writer.h"
#include "support/scratch_dir.h"
#include "transport/renderer.h"

using namespace candela;
using Catch::Contains;
namespace fs = std::filesystem;

namespace {

const fs::path& dir() {
    static const fs::path d = [] {
        const fs::path p = test::processScratchDir("candela-test-pbrt-environment");
        auto write = [&](const std::string& name, int w, int h) {
            ExrTestPart part;
            part.width = w, part.height = h;
            part.channels = {{"R", {}}, {"G", {}}, {"B", {}}};
            for (int y = 0; y < h; ++y)
                for (int x = 0; x < w; ++x) {
                    const double a = 2 * (x + 0.5) / w - 1, b = 2 * (y + 0.5) / h - 1;
                    // The equator |a| + |b| = 1 runs along pixel diagonals, through the
                    // centres of the pixels it halves: those get 1/2.
                    const double d = std::abs(a) + std::abs(b) - 1;
                    const float v = std::abs(d) < 1e-9 ? 0.5f : (d < 0 ? 1.0f : 0.0f);
                    for (auto& c : part.channels) c.values.push_back(v);
                }
            writeTestExr((p / name).string(), {part});
        };
        write("sky_ea.exr", 64, 64);
        write("wide.exr", 64, 32);
        return p;
    }();
    return d;
}

PbrtImport importText(const std::string& text, bool strict = false) {
    PbrtImportOptions o;
    o.strict = strict;
    return importPbrtText(text, "test.pbrt", dir().string(), o);
}

std::string errorOf(const std::function<void()>& f) {
    try {
        f();
    } catch (const InputError& e) {
        return e.what();
    }
    return "(no error)";
}

// Mean luminance (cd/m2) of the imported picture and its standard error (mean_luminance.h).
test::MeanLuminance renderMean(const std::string& text, int spp) {
    const PbrtImport imported = importText(text);
    return test::renderMeanLuminance(loadSceneFromDocument(imported.document(), dir().string()),
                                     spp);
}

// A matte quad of reflectance 0.5 at y = 0 filling the picture (100 m wide, seen from 1 m above
// with a 30 deg fov), under `light`.
std::string quadScene(const std::string& light) {
    return "LookAt 0 1 0  0 0 0  0 0 1\nCamera \"perspective\" \"float fov\" 30\n"
           "Film \"rgb\" \"integer xresolution\" 16 \"integer yresolution\" 16\nWorldBegin\n"
           "AttributeBegin\n" +
           light +
           "AttributeEnd\n"
           "Material \"diffuse\" \"rgb reflectance\" [0.5 0.5 0.5]\n"
           "Shape \"bilinearmesh\" \"point3 P\" [-50 0 -50  50 0 -50  -50 0 50  50 0 50]\n";
}

// Within 4 standard errors of the estimate plus `allowance` (a fraction of the expected value:
// the documented bias of the closed form, 0.1% for the horizon pixels and the centre sum). The
// standard error is kept below 0.2% so that 4 sigma + 0.1% < 1%: a 1% error fails.
void checkTwin(const std::string& light, double expected_cd_m2, double allowance = 1e-3) {
    const test::MeanLuminance m = renderMean(quadScene(light), 128);
    INFO("expected " << expected_cd_m2 << " cd/m2, Candela " << m.mean << " +- "
                     << m.standard_error);
    CHECK(std::abs(m.mean - expected_cd_m2) < 4 * m.standard_error + allowance * expected_cd_m2);
    CHECK(m.standard_error < 0.002 * expected_cd_m2);
}

}  // namespace

TEST_CASE("pbrt import: an image infinite light becomes an equal-area environment light",
          "[pbrt]") {
    const PbrtImport got = importText(
        "WorldBegin\nRotate -90 1 0 0\n"
        "LightSource \"infinite\" \"string filename\" \"sky_ea.exr\" \"float scale\" 3\n");
    REQUIRE(got.scene["lights"].size() == 1);
    const auto& l = got.scene["lights"][0];
    CHECK(l["type"] == "environment");
    CHECK(l["mapping"] == "equal_area");
    CHECK(l["file"] == "sky_ea.exr");
    CHECK(l["clamp_negative"] == true);
    // No illuminance: rgb (1,1,1) has int ybar L = scale "nits" = 3 cd/m2.
    CHECK(l["radiance"]["value"].get<double>() == Approx(3));
    CHECK(l["radiance"]["unit"] == "cd/m2");
    // Rotate -90 about x: light +z -> world +y, +y -> world -z (rows of the CTM's linear part).
    const auto& m = l["matrix"];
    CHECK(m[0][0].get<double>() == Approx(1));
    CHECK(m[1][2].get<double>() == Approx(1));
    CHECK(m[2][1].get<double>() == Approx(-1));
    CHECK(std::abs(m[1][1].get<double>()) < 1e-12);
    CHECK(got.warnings.empty());
}

TEST_CASE("pbrt import: image infinite light errors and the unsupported portal", "[pbrt]") {
    CHECK_THAT(errorOf([] {
                   importText(
                       "WorldBegin\n\nLightSource \"infinite\" \"string filename\" "
                       "\"wide.exr\"\n");
               }),
               Contains("test.pbrt:3") && Contains("square"));
    CHECK_THAT(errorOf([] {
                   importText(
                       "WorldBegin\nLightSource \"infinite\" \"string filename\" "
                       "\"missing.exr\"\n");
               }),
               Contains("test.pbrt:2") && Contains("missing.exr"));
    CHECK_THAT(errorOf([] {
                   importText(
                       "WorldBegin\nLightSource \"infinite\" \"string filename\" "
                       "\"sky_ea.exr\" \"rgb L\" [1 1 1]\n");
               }),
               Contains("test.pbrt:2") && Contains("both"));
    const std::string portal =
        "WorldBegin\nLightSource \"infinite\" \"string filename\" \"sky_ea.exr\"\n"
        "  \"point3 portal\" [0 0 0  1 0 0  1 1 0  0 1 0]\n";
    const PbrtImport got = importText(portal);
    REQUIRE(got.warnings.size() == 1);
    CHECK_THAT(got.warnings[0], Contains("test.pbrt:2") && Contains("portal"));
    CHECK(got.scene["lights"][0]["type"] == "environment");
    CHECK_THAT(errorOf([&] { importText(portal, true); }), Contains("portal"));
}

TEST_CASE("pbrt twin: image infinite light with scale", "[pbrt][twin]") {
    // No illuminance: scale' = scale / SpectrumToPhotometric(D65) and ImageLe's
    // RGBIlluminantSpectrum of (1,1,1) is the colour space's D65, so the bright pixels have
    // int ybar L = scale = 3 cd/m2. With "Rotate -90 1 0 0" the light's +z is world +y: the
    // quad sees radiance L over its whole upper hemisphere (the bright pixels cover z > 0, to
    // the pixels along the horizon, whose projected solid angle is ~1e-3 of pi), E = pi L and it
    // reflects 0.5 L = 1.5 cd/m2.
    checkTwin(
        "Rotate -90 1 0 0\n"
        "LightSource \"infinite\" \"string filename\" \"sky_ea.exr\" \"float scale\" 3\n",
        1.5);
    // Without the rotation the bright half is world z > 0: the quad (normal +y) sees it over a
    // quarter sphere, y > 0 and z > 0, whose projected solid angle int cos dw is pi / 2, so
    // E = pi L / 2 and it reflects 0.75 cd/m2.
    checkTwin("LightSource \"infinite\" \"string filename\" \"sky_ea.exr\" \"float scale\" 3\n",
              0.75);
}

TEST_CASE("pbrt twin: image infinite light with illuminance", "[pbrt][twin]") {
    // "illuminance" E_v = 1000 and scale 0.5: pbrt-v4 multiplies scale' by E_v / k_e with
    //   k_e = 2 pi / N^2 sum_{pixel centres with z > 0} Y(rgb) z,  Y(1,1,1) = 1 (sRGB luminance
    // row sums to 1). The centres are uniform in solid angle (equal-area), so the sum tends to
    // N^2 / (4 pi) int_{z>0} z dw = N^2 / 4 and k_e to pi / 2 (at N = 64 the centre sum is 0.1%
    // lower). So the bright pixels have int ybar L = 0.5 x 1000 / (pi / 2) = 1000 / pi cd/m2,
    // the up-facing quad receives E = pi L = 1000 lx (twice 0.5 x E_v: pbrt-v4 counts each pixel
    // as 2 pi / N^2 sr where it subtends 4 pi / N^2) and reflects 0.5 E / pi = 159.15 cd/m2.
    checkTwin(
        "Rotate -90 1 0 0\n"
        "LightSource \"infinite\" \"string filename\" \"sky_ea.exr\" \"float scale\" 0.5\n"
        "  \"float illuminance\" 1000\n",
        500 / M_PI);
}

TEST_CASE("pbrt import: an image infinite light under non-uniform scale is orthonormalised",
          "[pbrt]") {
    // "Scale 1 3 1" then "Rotate -90 1 0 0": the CTM's columns (light x, y, z in the world) are
    // (1, 0, 0), (0, 0, -3), (0, 3, 0): orthogonal but of unequal length. Orthonormalised, with
    // the pole kept, the frame is x = (1, 0, 0), z = (0, 1, 0), y = z x x = (0, 0, -1) (the sign
    // of the transform's y column): the same frame as the rotation alone. Reported, and the
    // written scene loads (the loader takes only rotations, mirrored or uniformly scaled).
    const std::string text =
        "WorldBegin\nScale 1 3 1\nRotate -90 1 0 0\n"
        "LightSource \"infinite\" \"string filename\" \"sky_ea.exr\" \"float scale\" 3\n";
    const PbrtImport got = importText(text);
    REQUIRE(got.warnings.size() == 1);
    CHECK_THAT(got.warnings[0], Contains("test.pbrt:4") && Contains("non-uniform scale"));
    const auto& m = got.scene["lights"][0]["matrix"];
    const double expected[3][3] = {{1, 0, 0}, {0, 0, 1}, {0, -1, 0}};
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c)
            CHECK(m[r][c].get<double>() == Approx(expected[r][c]).margin(1e-12));
    CHECK_NOTHROW(loadSceneFromDocument(got.document(), dir().string()));
    CHECK_THAT(errorOf([&] { importText(text, true); }), Contains("non-uniform scale"));
    // A shear (a non-orthogonal CTM): the pole kept along the z column, x orthogonalised to it.
    const PbrtImport sheared = importText(
        "WorldBegin\nTransform [1 0 0 0  0.5 1 0 0  0 0 2 0  0 0 0 1]\n"
        "LightSource \"infinite\" \"string filename\" \"sky_ea.exr\"\n");
    REQUIRE(sheared.warnings.size() == 1);
    const auto& s = sheared.scene["lights"][0]["matrix"];
    CHECK(s[2][2].get<double>() == Approx(1));  // z column (0, 0, 1): the pole
    CHECK_NOTHROW(loadSceneFromDocument(sheared.document(), dir().string()));
    // A uniform scale maps directions exactly: written as is, not reported.
    const PbrtImport uniform = importText(
        "WorldBegin\nScale 2 2 2\n"
        "LightSource \"infinite\" \"string filename\" \"sky_ea.exr\"\n");
    CHECK(uniform.warnings.empty());
    CHECK(uniform.scene["lights"][0]["matrix"][1][1].get<double>() == Approx(2));
}

// pbrt-v4's LightSource "goniometric" imported (scene_io/pbrt_convert_lights.cpp): the Candela
// JSON it becomes (position, the frame from pbrt's y/z swap and the transform, the intensity
// from scale, power and the image), and its errors. The rendered twins are in
// test_pbrt_twins.cpp. The numbers follow pbrt-v4's GoniometricLight::Create (lights.cpp):
// I0 = scale x P_max x (power / k_e if power > 0), k_e = 4 pi sum(pixels) / (w h).
#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>

#include "scene_io/pbrt_scene.h"
#include "scene_io/scene_loader.h"
#include "spectral/constants.h"
#include "spectral/error.h"
#include "support/exr_test_writer.h"
#include "support/scratch_dir.h"
#include "transport/light.h"

using namespace candela;
using nlohmann::json;
namespace fs = std::filesystem;

namespace {

fs::path testDir() { return test::processScratchDir("candela-test-pbrt-goniometric-import"); }

void writeY(const std::string& name, int w, int h, const std::vector<float>& y) {
    ExrTestPart part;
    part.width = w, part.height = h;
    part.channels = {{"Y", y, false}};
    writeTestExr((testDir() / name).string(), {part});
}

PbrtImport importText(const std::string& text, bool strict = false) {
    PbrtImportOptions o;
    o.strict = strict;
    return importPbrtText(text, "test.pbrt", testDir().string(), o);
}

std::string errorOf(const std::string& text) {
    try {
        importText(text);
    } catch (const InputError& e) {
        return e.what();
    }
    return "(no error)";
}

void checkVec(const json& j, const Vec3& v) {
    INFO(j.dump());
    REQUIRE(j.size() == 3);
    CHECK(j[0].get<double>() == Approx(v.x).margin(1e-12));
    CHECK(j[1].get<double>() == Approx(v.y).margin(1e-12));
    CHECK(j[2].get<double>() == Approx(v.z).margin(1e-12));
}

}  // namespace

TEST_CASE("pbrt import: goniometric becomes a point light with an equal-area image", "[pbrt]") {
    writeY("nine.exr", 3, 3, {1, 2, 1, 1, 3, 1, 1, 4, 1});
    SECTION("untransformed but translated: Z = light y, X = light x, Y = light z (a mirror)") {
        const PbrtImport got = importText(
            "WorldBegin\nTranslate 1 2 3\n"
            "LightSource \"goniometric\" \"string filename\" \"nine.exr\" \"float scale\" 2\n");
        REQUIRE(got.warnings.empty());
        const json& l = got.scene["lights"].at(0);
        CHECK(l["type"] == "point");
        checkVec(l["position"], {1, 2, 3});
        checkVec(l["axis"], {0, 1, 0});
        const json& d = l["distribution"];
        CHECK(d["goniometric"] == "nine.exr");
        CHECK(d["mapping"] == "equal_area");
        CHECK(d["interpolation"] == "nearest");  // pbrt-v4's LookupNearestChannel
        checkVec(d["x_axis"], {1, 0, 0});
        checkVec(d["y_axis"], {0, 0, 1});
        CHECK(l["spectrum"] == "D65");
        // No power: I0 = scale x P_max = 2 x 4 cd.
        CHECK(l["intensity"]["value"].get<double>() == Approx(8));
        CHECK(l["intensity"]["unit"] == "cd");
    }
    SECTION("power P: I0 = P_max P / k_e, k_e = 4 pi 15 / 9") {
        const PbrtImport got = importText(
            "WorldBegin\nLightSource \"goniometric\" \"string filename\" \"nine.exr\" "
            "\"float power\" 100 \"float scale\" 2\n");
        CHECK(got.scene["lights"][0]["intensity"]["value"].get<double>() ==
              Approx(2 * 4 * 100 / (4 * kPi * 15 / 9)).epsilon(1e-12));
    }
    SECTION("Rotate 90 about z: light y -> world -x, light x -> world y") {
        const PbrtImport got = importText(
            "WorldBegin\nRotate 90 0 0 1\n"
            "LightSource \"goniometric\" \"string filename\" \"nine.exr\"\n");
        const json& l = got.scene["lights"][0];
        checkVec(l["axis"], {-1, 0, 0});
        checkVec(l["distribution"]["x_axis"], {0, 1, 0});
        checkVec(l["distribution"]["y_axis"], {0, 0, 1});
        // Loaded: toward world -x is the image centre (3), toward +z the bottom row's middle (4),
        // toward -z the top row's middle (2), all of the peak 4.
        const LoadedScene s = loadSceneFromDocument(got.document(), testDir().string());
        const Light& light = *s.scene->lights().at(0);
        Vec3 wi;
        double dist = 0;
        CHECK(light.deltaFactor({-1, 0, 0}, &wi, &dist) == Approx(3 / 4.0));
        CHECK(light.deltaFactor({0, 0, 1}, &wi, &dist) == Approx(1.0));
        CHECK(light.deltaFactor({0, 0, -1}, &wi, &dist) == Approx(2 / 4.0));
    }
    SECTION("a scaled transform is drawn with its rotation and reported") {
        const std::string text =
            "WorldBegin\nScale 2 2 2\n"
            "LightSource \"goniometric\" \"string filename\" \"nine.exr\"\n";
        const PbrtImport got = importText(text);
        REQUIRE(got.warnings.size() == 1);
        CHECK(got.warnings[0].rfind("test.pbrt:3: a goniometric light under a transform", 0) == 0);
        checkVec(got.scene["lights"][0]["axis"], {0, 1, 0});
        try {
            importText(text, true);
            FAIL("no error under --strict");
        } catch (const InputError& e) {
            CHECK(std::string(e.what()).rfind("test.pbrt:3:", 0) == 0);
        }
    }
}

TEST_CASE("pbrt import: bad goniometric lights name the pbrt file and line", "[pbrt]") {
    writeY("wide.exr", 4, 2, std::vector<float>(8, 1.0f));
    writeY("nan.exr", 2, 2, {1, std::nanf(""), 1, 1});
    writeY("black.exr", 2, 2, {0, 0, 0, 0});
    { std::ofstream(testDir() / "garbage.exr") << "not an image\n"; }
    auto err = [](const std::string& params) {
        return errorOf("WorldBegin\n\nLightSource \"goniometric\" " + params + "\n");
    };
    using Catch::Contains;
    using Catch::StartsWith;
    CHECK_THAT(err(""), StartsWith("test.pbrt:3:") && Contains("needs \"string filename\""));
    CHECK_THAT(err("\"string filename\" \"missing.exr\""),
               StartsWith("test.pbrt:3:") && Contains("missing.exr"));
    CHECK_THAT(err("\"string filename\" \"garbage.exr\""),
               StartsWith("test.pbrt:3:") && Contains("garbage.exr"));
    CHECK_THAT(err("\"string filename\" \"wide.exr\""),
               StartsWith("test.pbrt:3:") && Contains("(4, 2) is not square"));
    CHECK_THAT(err("\"string filename\" \"nan.exr\""),
               StartsWith("test.pbrt:3:") && Contains("pixel (1, 0)"));
    CHECK_THAT(err("\"string filename\" \"black.exr\""),
               StartsWith("test.pbrt:3:") && Contains("zero everywhere"));
    CHECK_THAT(err("\"string filename\" \"black.exr\" \"float power\" \"x\""),
               StartsWith("test.pbrt:3:"));
}

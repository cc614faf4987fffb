// An image file's own primaries (picture_io/image_primaries.h): OpenEXR files written here with
// OpenEXR's own chromaticities attribute (tests/support/exr_test_writer.h, so the reader under
// test is not also the writer), read through OpenImageIO. The matrices are checked against XYZ
// worked out from published matrices only (scripts/chromaticities_expected.py):
//   AP1 -> XYZ            Academy S-2014-004 (ACEScg)
//   AP0 -> XYZ            SMPTE ST 2065-1 (ACES2065-1; Academy TB-2014-004)
//   Bradford              Lam (1985), ACES white (0.32168, 0.33767) -> D65 (0.3127, 0.3290)
//   Rec.709 RGB -> XYZ    IEC 61966-2-1 (4 decimals)
//   BT.2020 -> BT.709     ITU-R BT.2087-0 (4 decimals)
// The 4-decimal published matrices set the margins (3 x 5e-5 per row at most).
#include <array>
#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "picture_io/image_file.h"
#include "picture_io/image_primaries.h"
#include "spectral/error.h"
#include "support/exr_test_writer.h"
#include "support/published_chromaticities.h"
#include "support/scratch_dir.h"

using namespace candela;
using Catch::Contains;
namespace fs = std::filesystem;
using namespace candela::test;

namespace {

// A 1 x 1 float RGB OpenEXR with the given chromaticities (none when empty); returns its path.
std::string writeTagged(const std::string& name, const std::vector<float>& chromaticities,
                        std::array<float, 3> rgb = {0.5f, 0.5f, 0.5f}) {
    const fs::path& dir = test::processScratchDir("candela-test-image-primaries");
    ExrTestPart part;
    part.channels = {{"R", {rgb[0]}}, {"G", {rgb[1]}}, {"B", {rgb[2]}}};
    if (!chromaticities.empty()) part.float_attributes["chromaticities"] = chromaticities;
    const std::string path = (dir / name).string();
    writeTestExr(path, {part});
    return path;
}

std::optional<ImagePrimaries> primariesOf(const std::string& path) {
    return imagePrimaries(readImageFile(path), path);
}

// XYZ (white Y = 1) of a linear Rec.709 rgb by IEC 61966-2-1's published matrix.
std::array<double, 3> xyzIec709(const Vec3d& rgb) {
    const double m[3][3] = {
        {0.4124, 0.3576, 0.1805}, {0.2126, 0.7152, 0.0722}, {0.0193, 0.1192, 0.9505}};
    std::array<double, 3> xyz{};
    for (int i = 0; i < 3; ++i) xyz[i] = m[i][0] * rgb[0] + m[i][1] * rgb[1] + m[i][2] * rgb[2];
    return xyz;
}

}  // namespace

TEST_CASE("readImageFile: the chromaticities attribute as stored or absent", "[io]") {
    const ImageFile none = readImageFile(writeTagged("untagged.exr", {}));
    CHECK_FALSE(none.chromaticities.has_value());
    const ImageFile ap1 = readImageFile(writeTagged("acescg.exr", kAp1));
    REQUIRE(ap1.chromaticities.has_value());
    REQUIRE(ap1.chromaticities->size() == 8);
    for (int i = 0; i < 8; ++i) CHECK((*ap1.chromaticities)[i] == kAp1[i]);  // floats, exact
}

TEST_CASE("imagePrimaries: ACEScg and ACES2065-1 files to Rec.709 through Bradford", "[analytic]") {
    // File rgb -> the code's Rec.709 -> XYZ by IEC's matrix, against Bradford x AP1->XYZ (or
    // AP0->XYZ) x rgb by hand.
    const auto ap1 = primariesOf(writeTagged("acescg.exr", kAp1));
    REQUIRE(ap1.has_value());
    const std::array<double, 3> xyz_ap1 = xyzIec709(ap1->to_rec709 * Vec3d{{0.6, 0.4, 0.25}});
    const double expected_ap1[3] = {0.4851325, 0.4448363, 0.2705862};
    for (int i = 0; i < 3; ++i) CHECK(xyz_ap1[i] == Approx(expected_ap1[i]).margin(1.5e-4));
    // The file's white is Rec.709's white (1, 1, 1): the adaptation's meaning.
    const Vec3d w = ap1->to_rec709 * Vec3d{{1, 1, 1}};
    for (int c = 0; c < 3; ++c) CHECK(w[c] == Approx(1).margin(1e-6));
    CHECK_THAT(ap1->description(), Contains("0.713") && Contains("0.32168"));

    const auto ap0 = primariesOf(writeTagged("aces2065.exr", kAp0));
    REQUIRE(ap0.has_value());
    const std::array<double, 3> xyz_ap0 = xyzIec709(ap0->to_rec709 * Vec3d{{0.3, 0.2, 0.1}});
    const double expected_ap0[3] = {0.2822564, 0.2404259, 0.1087695};
    for (int i = 0; i < 3; ++i) CHECK(xyz_ap0[i] == Approx(expected_ap0[i]).margin(1.5e-4));
}

TEST_CASE("imagePrimaries: a BT.2020 file is the BT.2087 matrix", "[analytic]") {
    const auto p = primariesOf(writeTagged("bt2020.exr", kBt2020));
    REQUIRE(p.has_value());
    // ITU-R BT.2087-0: (0.5, 0.4, 0.3) BT.2020 -> (0.57337, 0.38837, 0.28627) BT.709.
    const Vec3d rgb = p->to_rec709 * Vec3d{{0.5, 0.4, 0.3}};
    const double expected[3] = {0.57337, 0.38837, 0.28627};
    for (int c = 0; c < 3; ++c) CHECK(rgb[c] == Approx(expected[c]).margin(1e-4));
}

TEST_CASE("imagePrimaries: untagged and Rec.709-tagged files are Rec.709 as stored", "[io]") {
    CHECK_FALSE(primariesOf(writeTagged("untagged.exr", {})).has_value());
    CHECK_FALSE(primariesOf(writeTagged("rec709.exr", kRec709)).has_value());
    // Within 1e-4 of every number: still Rec.709 (writers round); beyond it: converted.
    std::vector<float> near = kRec709, off = kRec709;
    near[0] += 0.00009f, near[7] -= 0.00009f;
    off[6] += 0.0003f;  // the white moved
    CHECK_FALSE(primariesOf(writeTagged("rec709-near.exr", near)).has_value());
    CHECK(primariesOf(writeTagged("rec709-off.exr", off)).has_value());
}

TEST_CASE("imagePrimaries bad attribute: InputError naming file and attribute", "[io]") {
    struct Case {
        std::string name;
        std::vector<float> values;
        std::string message;
    };
    std::vector<float> nan = kAp1, collinear = kAp1, white_y0 = kAp1, outside = kAp1;
    nan[3] = NAN;
    // On the line x + y = 0.75, in numbers a float holds exactly.
    collinear = {0.625f, 0.125f, 0.375f, 0.375f, 0.125f, 0.625f, 0.3127f, 0.3290f};
    white_y0[7] = 0.0f;
    outside[6] = 0.05f, outside[7] = 0.9f;  // far above the green primary
    const std::vector<Case> cases = {
        {"six.exr", {0.713f, 0.293f, 0.165f, 0.830f, 0.128f, 0.044f}, "has 6 numbers"},
        {"nan.exr", nan, "green y = nan"},
        {"collinear.exr", collinear, "collinear"},
        {"white-y0.exr", white_y0, "y > 0"},
        {"outside.exr", outside, "outside the triangle"},
    };
    for (const Case& c : cases) {
        const std::string path = writeTagged(c.name, c.values);
        INFO(path);
        try {
            primariesOf(path);
            FAIL("no error");
        } catch (const InputError& e) {
            INFO(e.what());
            CHECK_THAT(e.what(), Contains(path));
            CHECK_THAT(e.what(), Contains("\"chromaticities\" attribute"));
            CHECK_THAT(e.what(), Contains(c.message));
        }
    }
    // readImageFile itself does not judge the attribute (goniometric images never ask).
    CHECK_NOTHROW(readImageFile(writeTagged("six.exr", {0.7f, 0.3f, 0.2f, 0.7f, 0.1f, 0.1f})));
}

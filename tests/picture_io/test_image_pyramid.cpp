// MIP pyramids (picture_io/image_pyramid.h): each level's texel is the area mean of the texels
// below it, checked against means worked out by hand.
#include <catch2/catch.hpp>

#include "picture_io/image_pyramid.h"

using namespace candela;

namespace {

RgbLevel image(int w, int h, float (*f)(int x, int y, int channel)) {
    RgbLevel l;
    l.width = w, l.height = h;
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
            for (int k = 0; k < 3; ++k) l.rgb.push_back(f(x, y, k));
    return l;
}

float at(const RgbLevel& l, int x, int y, int k) {
    return l.rgb[(static_cast<size_t>(y) * l.width + x) * 3 + k];
}

}  // namespace

TEST_CASE("MIP pyramid of a 4 x 4 image: every texel the mean of the 2 x 2 below", "[analytic]") {
    // R = (4 y + x) / 16 (0 .. 15 / 16 row by row), G = 1 at the top-left texel only, B = 0.3.
    const auto levels = buildBoxPyramid(image(4, 4, [](int x, int y, int k) {
        return k == 0 ? (4 * y + x) / 16.0f : k == 1 ? (x == 0 && y == 0 ? 1.0f : 0.0f) : 0.3f;
    }));
    REQUIRE(levels.size() == 3);
    REQUIRE(levels[1].width == 2);
    REQUIRE(levels[1].height == 2);
    REQUIRE(levels[2].width == 1);
    REQUIRE(levels[2].height == 1);
    // Level 1, R: top-left (0 + 1 + 4 + 5) / 4 / 16 = 2.5 / 16; top-right (2 + 3 + 6 + 7) / 4 / 16
    // = 4.5 / 16; bottom-left (8 + 9 + 12 + 13) / 4 / 16 = 10.5 / 16; bottom-right 12.5 / 16.
    CHECK(at(levels[1], 0, 0, 0) == Approx(0.15625).margin(1e-7));
    CHECK(at(levels[1], 1, 0, 0) == Approx(0.28125).margin(1e-7));
    CHECK(at(levels[1], 0, 1, 0) == Approx(0.65625).margin(1e-7));
    CHECK(at(levels[1], 1, 1, 0) == Approx(0.78125).margin(1e-7));
    // G: one texel of 1 among the four of the top-left block, none elsewhere.
    CHECK(at(levels[1], 0, 0, 1) == Approx(0.25).margin(1e-7));
    CHECK(at(levels[1], 1, 0, 1) == Approx(0.0).margin(1e-7));
    CHECK(at(levels[1], 0, 1, 1) == Approx(0.0).margin(1e-7));
    CHECK(at(levels[1], 1, 1, 1) == Approx(0.0).margin(1e-7));
    for (int y = 0; y < 2; ++y)
        for (int x = 0; x < 2; ++x) CHECK(at(levels[1], x, y, 2) == Approx(0.3).margin(1e-7));
    // Level 2: the mean of all sixteen, R = 7.5 / 16, G = 1 / 16, B = 0.3.
    CHECK(at(levels[2], 0, 0, 0) == Approx(0.46875).margin(1e-7));
    CHECK(at(levels[2], 0, 0, 1) == Approx(0.0625).margin(1e-7));
    CHECK(at(levels[2], 0, 0, 2) == Approx(0.3).margin(1e-7));
    // Level 0 is the input, untouched.
    CHECK(at(levels[0], 3, 2, 0) == 11 / 16.0f);
}

TEST_CASE("MIP pyramid of a non-square image halves each side down to 1 x 1", "[analytic]") {
    // 4 x 2: R = x / 4 (0, 0.25, 0.5, 0.75 in both rows). Level 1 is 2 x 1: (0 + 0.25) / 2 =
    // 0.125 and (0.5 + 0.75) / 2 = 0.625; level 2 is 1 x 1: 0.375.
    const auto levels =
        buildBoxPyramid(image(4, 2, [](int x, int, int) { return static_cast<float>(x) / 4; }));
    REQUIRE(levels.size() == 3);
    REQUIRE(levels[1].width == 2);
    REQUIRE(levels[1].height == 1);
    CHECK(at(levels[1], 0, 0, 0) == Approx(0.125).margin(1e-7));
    CHECK(at(levels[1], 1, 0, 0) == Approx(0.625).margin(1e-7));
    REQUIRE(levels[2].width == 1);
    REQUIRE(levels[2].height == 1);
    CHECK(at(levels[2], 0, 0, 0) == Approx(0.375).margin(1e-7));
    // Odd sizes: 5 x 3 -> 2 x 1 -> 1 x 1; a constant image stays constant.
    const auto odd = buildBoxPyramid(image(5, 3, [](int, int, int) { return 0.7f; }));
    REQUIRE(odd.size() == 3);
    CHECK(odd[1].width == 2);
    CHECK(odd[1].height == 1);
    CHECK(at(odd[1], 1, 0, 2) == Approx(0.7).margin(1e-6));
    CHECK(at(odd[2], 0, 0, 0) == Approx(0.7).margin(1e-6));
}

TEST_CASE("MIP pyramid of odd sizes: area-weighted, every level keeps the image's mean",
          "[analytic]") {
    // R = x + 10 y on 5 x 3 (mean 12). 5 -> 2: texel 0 covers [0, 2.5), the third column half,
    // (0 + 1 + 0.5 * 2) / 2.5 = 0.8 in x, and texel 1 (0.5 * 2 + 3 + 4) / 2.5 = 3.2; 3 -> 1
    // averages the rows, 10 in y. OpenImageIO's box resize weighted whole texels by where their
    // centres fell: the 1 x 1 level of a 5 x 3 noise texture was 11% off its mean.
    const auto levels = buildBoxPyramid(
        image(5, 3, [](int x, int y, int) { return static_cast<float>(x + 10 * y); }));
    REQUIRE(levels.size() == 3);
    REQUIRE(levels[1].width == 2);
    REQUIRE(levels[1].height == 1);
    CHECK(at(levels[1], 0, 0, 0) == Approx(10.8).margin(1e-5));
    CHECK(at(levels[1], 1, 0, 1) == Approx(13.2).margin(1e-5));
    CHECK(at(levels[2], 0, 0, 2) == Approx(12.0).margin(1e-5));
    // 7 x 7 -> 3 x 3 -> 1 x 1: the top is the mean of all 49 texels of x^2 y, 13 * 3 (x^2 over
    // 0 .. 6 averages 91 / 7).
    const auto seven = buildBoxPyramid(
        image(7, 7, [](int x, int y, int) { return static_cast<float>(x * x * y); }));
    REQUIRE(seven.size() == 3);
    CHECK(at(seven[2], 0, 0, 0) == Approx(13.0 * 3.0).margin(1e-4));
}

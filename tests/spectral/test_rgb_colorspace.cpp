// RGB colour spaces: matrices pinned to the published values of the standards that define them.
#include <catch2/catch.hpp>
#include <string>

#include "spectral/error.h"
#include "spectral/rgb_colorspace.h"

using namespace candela;

namespace {

void checkMatrix(const Mat3& m, const double (&expected)[3][3], double margin) {
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) {
            INFO("element [" << i << "][" << j << "]");
            CHECK(m.m[i][j] == Approx(expected[i][j]).margin(margin));
        }
}

}  // namespace

TEST_CASE("Rec.709 RGB -> XYZ matches IEC 61966-2-1 / ITU-R BT.709", "[analytic]") {
    // IEC 61966-2-1:1999 equation (F.7), printed to four decimals.
    const double published[3][3] = {
        {0.4124, 0.3576, 0.1805}, {0.2126, 0.7152, 0.0722}, {0.0193, 0.1192, 0.9505}};
    checkMatrix(rec709().rgb_to_xyz, published, 1e-4);
    // And its inverse, IEC 61966-2-1 equation (F.6) / (8): 3.2406 -1.5372 -0.4986 ...
    const double inverse[3][3] = {
        {3.2406, -1.5372, -0.4986}, {-0.9689, 1.8758, 0.0415}, {0.0557, -0.2040, 1.0570}};
    checkMatrix(rec709().xyz_to_rgb, inverse, 1e-3);  // the standard rounds its own inverse
}

TEST_CASE("the Y row is each space's luminance coefficients", "[analytic]") {
    // ITU-R BT.709-6 item 3.2: Y = 0.2126 R + 0.7152 G + 0.0722 B.
    CHECK(rec709().rgb_to_xyz.m[1][0] == Approx(0.2126).margin(5e-5));
    CHECK(rec709().rgb_to_xyz.m[1][1] == Approx(0.7152).margin(5e-5));
    CHECK(rec709().rgb_to_xyz.m[1][2] == Approx(0.0722).margin(5e-5));
    // ITU-R BT.2020-2 Table 4: Y = 0.2627 R + 0.6780 G + 0.0593 B.
    CHECK(rec2020().rgb_to_xyz.m[1][0] == Approx(0.2627).margin(5e-5));
    CHECK(rec2020().rgb_to_xyz.m[1][1] == Approx(0.6780).margin(5e-5));
    CHECK(rec2020().rgb_to_xyz.m[1][2] == Approx(0.0593).margin(5e-5));
    // ACEScg (Academy S-2014-004 section 4.1.4): Y = 0.2722287168 R + 0.6740817658 G + 0.0536895174
    // B.
    CHECK(acesAp1().rgb_to_xyz.m[1][0] == Approx(0.2722287168).margin(1e-9));
    CHECK(acesAp1().rgb_to_xyz.m[1][1] == Approx(0.6740817658).margin(1e-9));
    CHECK(acesAp1().rgb_to_xyz.m[1][2] == Approx(0.0536895174).margin(1e-9));
}

TEST_CASE("ACES AP0 RGB -> XYZ matches SMPTE ST 2065-1", "[analytic]") {
    // SMPTE ST 2065-1:2012 section 4.1.4 (ten decimals).
    const double published[3][3] = {{0.9525523959, 0.0, 0.0000936786},
                                    {0.3439664498, 0.7281660966, -0.0721325464},
                                    {0.0, 0.0, 1.0088251844}};
    checkMatrix(acesAp0().rgb_to_xyz, published, 1e-9);
    const double inverse[3][3] = {{1.0498110175, 0.0, -0.0000974845},
                                  {-0.4959030231, 1.3733130458, 0.0982400361},
                                  {0.0, 0.0, 0.9912520182}};
    checkMatrix(acesAp0().xyz_to_rgb, inverse, 1e-9);
}

TEST_CASE("ACEScg AP1 RGB -> XYZ matches Academy S-2014-004", "[analytic]") {
    // S-2014-004 section 4.1.4.
    const double published[3][3] = {{0.6624541811, 0.1340042065, 0.1561876870},
                                    {0.2722287168, 0.6740817658, 0.0536895174},
                                    {-0.0055746495, 0.0040607335, 1.0103391003}};
    checkMatrix(acesAp1().rgb_to_xyz, published, 1e-9);
}

TEST_CASE("Rec.2020 and Display P3 RGB -> XYZ", "[analytic]") {
    // No standard prints these to more than four decimals; the ten-decimal values are the RP 177
    // derivation as tabulated by colour-science (colour.models RGB_COLOURSPACE_BT2020 and
    // RGB_COLOURSPACE_DISPLAY_P3), which agree with BT.2020-2's luminance row above.
    const double bt2020[3][3] = {{0.6369580483, 0.1446169036, 0.1688809752},
                                 {0.2627002120, 0.6779980715, 0.0593017165},
                                 {0.0, 0.0280726930, 1.0609850577}};
    checkMatrix(rec2020().rgb_to_xyz, bt2020, 1e-9);
    const double p3[3][3] = {{0.4865709486, 0.2656676932, 0.1982172852},
                             {0.2289745641, 0.6917385218, 0.0792869141},
                             {0.0, 0.0451133819, 1.0439443689}};
    checkMatrix(displayP3().rgb_to_xyz, p3, 1e-9);
}

TEST_CASE("RGB (1, 1, 1) maps to the white with Y = 1 and back", "[analytic]") {
    for (const RgbColorSpace* cs : {&rec709(), &rec2020(), &displayP3(), &acesAp0(), &acesAp1()}) {
        INFO(cs->name);
        const Vec3d w = cs->toXyz(Vec3d{{1, 1, 1}});
        CHECK(w[1] == Approx(1.0).margin(1e-12));
        CHECK(w[0] / (w[0] + w[1] + w[2]) == Approx(cs->white.x).margin(1e-12));
        CHECK(w[1] / (w[0] + w[1] + w[2]) == Approx(cs->white.y).margin(1e-12));
        const Vec3d back = cs->fromXyz(w);
        for (int i = 0; i < 3; ++i) CHECK(back[i] == Approx(1.0).margin(1e-12));
        // Each primary alone has its own chromaticity.
        const Chromaticity prim[3] = {cs->red, cs->green, cs->blue};
        for (int j = 0; j < 3; ++j) {
            Vec3d e;
            e[j] = 1.0;
            const Vec3d p = cs->toXyz(e);
            const double s = p[0] + p[1] + p[2];
            CHECK(p[0] / s == Approx(prim[j].x).margin(1e-12));
            CHECK(p[1] / s == Approx(prim[j].y).margin(1e-12));
        }
    }
}

TEST_CASE("RGB colour spaces by name - bad names and bad primaries are InputError", "[analytic]") {
    CHECK(&rgbColorSpace("rec709") == &rec709());
    CHECK(&rgbColorSpace("srgb-linear") == &rec709());
    CHECK(&rgbColorSpace("acescg") == &acesAp1());
    CHECK(&rgbColorSpace("ap0") == &acesAp0());
    CHECK_THROWS_AS(rgbColorSpace("sRGB gamma"), InputError);
    CHECK_THROWS_WITH(rgbColorSpace("bogus"), Catch::Contains("bogus"));
    // Collinear primaries have no matrix.
    CHECK_THROWS_AS(rgbToXyzMatrix({0.1, 0.1}, {0.2, 0.2}, {0.3, 0.3}, kWhiteD65), InputError);
    CHECK_THROWS_AS(rgbToXyzMatrix({0.64, 0.33}, {0.3, 0.6}, {0.15, 0.06}, {0.3, 0.0}), InputError);
    // A white beyond the red primary (x 0.70 > 0.64), and one just across the red-green edge
    // (which passes through (0.47, 0.465)), are outside the triangle; D65 and ACES AP0's white
    // (whose blue primary has y < 0) are inside.
    CHECK_THROWS_WITH(rgbToXyzMatrix({0.64, 0.33}, {0.3, 0.6}, {0.15, 0.06}, {0.70, 0.25}),
                      Catch::Contains("outside the triangle"));
    CHECK_THROWS_AS(rgbToXyzMatrix({0.64, 0.33}, {0.3, 0.6}, {0.15, 0.06}, {0.47, 0.47}),
                    InputError);
    CHECK_NOTHROW(rgbToXyzMatrix({0.64, 0.33}, {0.3, 0.6}, {0.15, 0.06}, kWhiteD65));
    CHECK_NOTHROW(rgbToXyzMatrix({0.7347, 0.2653}, {0.0, 1.0}, {0.0001, -0.0770}, kWhiteAces));
}

TEST_CASE("rgbConversionMatrix: ACEScg to Rec.709 is Bradford between the published matrices",
          "[analytic]") {
    // Expected: Bradford(ACES white -> D65) x AP1->XYZ (Academy S-2014-004), with Lam's Bradford
    // matrix, worked out by scripts/chromaticities_expected.py from published matrices only. The
    // code's ACEScg -> Rec.709 matrix, taken back to XYZ with Rec.709's matrix, must equal it.
    const double acescg_to_xyz_d65[3][3] = {{0.6522375, 0.1282361, 0.1699822},
                                            {0.2676722, 0.6743400, 0.0579878},
                                            {-0.0053818, 0.0013691, 1.0930705}};
    const Mat3 m = rgbConversionMatrix(acesAp1(), rec709());
    checkMatrix(rec709().rgb_to_xyz * m, acescg_to_xyz_d65, 1e-6);
    // The ACES white (1, 1, 1) is D65's (1, 1, 1).
    const Vec3d w = m * Vec3d{{1, 1, 1}};
    for (int c = 0; c < 3; ++c) CHECK(w[c] == Approx(1).margin(1e-12));
}

TEST_CASE("rgbConversionMatrix: BT.2020 to BT.709 matches ITU-R BT.2087", "[analytic]") {
    // ITU-R BT.2087-0 section 2, linear BT.2020 RGB -> linear BT.709 RGB (both D65, no
    // adaptation), to the 4 decimals published.
    const double bt2087[3][3] = {
        {1.6605, -0.5876, -0.0728}, {-0.1246, 1.1329, -0.0083}, {-0.0182, -0.1006, 1.1187}};
    checkMatrix(rgbConversionMatrix(rec2020(), rec709()), bt2087, 5e-5);
    // The same space both ways: the identity (no adaptation between equal whites).
    const double identity[3][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    checkMatrix(rgbConversionMatrix(rec709(), rec709()), identity, 1e-14);
}

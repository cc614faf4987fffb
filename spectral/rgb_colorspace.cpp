#include "spectral/rgb_colorspace.h"

#include <cmath>
#include <sstream>

#include "spectral/error.h"

namespace candela {
namespace {

// (x/y, 1, (1-x-y)/y): the XYZ of a chromaticity with Y = 1.
Vec3d unitLuminanceXyz(const Chromaticity& c, const char* what) {
    if (!(c.y > 0) || !std::isfinite(c.x) || !std::isfinite(c.y)) {
        std::ostringstream msg;
        msg << "RGB colour space: " << what << " chromaticity (" << c.x << ", " << c.y
            << ") needs a finite x and y > 0";
        throw InputError(msg.str());
    }
    return Vec3d{{c.x / c.y, 1.0, (1.0 - c.x - c.y) / c.y}};
}

}  // namespace

Mat3 rgbToXyzMatrix(const Chromaticity& red, const Chromaticity& green, const Chromaticity& blue,
                    const Chromaticity& white) {
    // Columns (x, y, 1 - x - y) / y for the primaries. A primary may have y <= 0 (ACES AP0's blue
    // has y = -0.077), so use the unnormalised form (x, y, z) for them: RP 177's scale factors
    // absorb any per-column factor, and only the white needs its Y fixed to 1.
    const Chromaticity prim[3] = {red, green, blue};
    Mat3 p;
    for (int j = 0; j < 3; ++j) {
        p.m[0][j] = prim[j].x;
        p.m[1][j] = prim[j].y;
        p.m[2][j] = 1.0 - prim[j].x - prim[j].y;
    }
    const double det = p.determinant();
    if (!(std::fabs(det) > 1e-12) || !std::isfinite(det))
        throw InputError(
            "RGB colour space: the three primaries are collinear; no RGB <-> XYZ matrix");
    const Vec3d w = unitLuminanceXyz(white, "white");
    const Vec3d s = p.inverse() * w;  // S = P^-1 W
    // Column j of P diag(S) sums to S_j, the white's barycentric weight on primary j (times
    // X + Y + Z of the white). A weight <= 0 puts the white outside the triangle, where
    // (1, 1, 1) would need a negative amount of a primary: no RGB space has that white.
    for (int j = 0; j < 3; ++j)
        if (!(s[j] > 0))
            throw InputError(
                "RGB colour space: the white lies outside the triangle of the primaries");
    Mat3 m;
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) m.m[i][j] = p.m[i][j] * s[j];  // P diag(S)
    return m;
}

RgbColorSpace makeRgbColorSpace(std::string name, const Chromaticity& red,
                                const Chromaticity& green, const Chromaticity& blue,
                                const Chromaticity& white) {
    RgbColorSpace cs;
    cs.name = std::move(name);
    cs.red = red, cs.green = green, cs.blue = blue, cs.white = white;
    cs.rgb_to_xyz = rgbToXyzMatrix(red, green, blue, white);
    cs.xyz_to_rgb = cs.rgb_to_xyz.inverse();
    return cs;
}

Mat3 rgbConversionMatrix(const RgbColorSpace& from, const RgbColorSpace& to, CatMethod method) {
    const bool same_white = from.white.x == to.white.x && from.white.y == to.white.y;
    const Mat3 adapt = same_white
                           ? Mat3::identity()
                           : chromaticAdaptationMatrix(xyzFromChromaticity(from.white, 1.0),
                                                       xyzFromChromaticity(to.white, 1.0), method);
    return to.xyz_to_rgb * adapt * from.rgb_to_xyz;
}

const RgbColorSpace& rec709() {
    static const RgbColorSpace cs =
        makeRgbColorSpace("rec709", {0.640, 0.330}, {0.300, 0.600}, {0.150, 0.060}, kWhiteD65);
    return cs;
}

const RgbColorSpace& rec2020() {
    static const RgbColorSpace cs =
        makeRgbColorSpace("rec2020", {0.708, 0.292}, {0.170, 0.797}, {0.131, 0.046}, kWhiteD65);
    return cs;
}

const RgbColorSpace& displayP3() {
    static const RgbColorSpace cs =
        makeRgbColorSpace("display-p3", {0.680, 0.320}, {0.265, 0.690}, {0.150, 0.060}, kWhiteD65);
    return cs;
}

const RgbColorSpace& acesAp0() {
    static const RgbColorSpace cs = makeRgbColorSpace("aces2065-1", {0.7347, 0.2653}, {0.0, 1.0},
                                                      {0.0001, -0.0770}, kWhiteAces);
    return cs;
}

const RgbColorSpace& acesAp1() {
    static const RgbColorSpace cs =
        makeRgbColorSpace("acescg", {0.713, 0.293}, {0.165, 0.830}, {0.128, 0.044}, kWhiteAces);
    return cs;
}

const std::vector<std::string>& rgbColorSpaceNames() {
    static const std::vector<std::string> names = {
        "rec709", "srgb-linear", "rec2020", "display-p3", "aces2065-1", "ap0", "acescg", "ap1"};
    return names;
}

const RgbColorSpace& rgbColorSpace(std::string_view name) {
    if (name == "rec709" || name == "srgb-linear") return rec709();
    if (name == "rec2020") return rec2020();
    if (name == "display-p3") return displayP3();
    if (name == "aces2065-1" || name == "ap0") return acesAp0();
    if (name == "acescg" || name == "ap1") return acesAp1();
    std::string known;
    for (const auto& n : rgbColorSpaceNames()) known += (known.empty() ? "" : ", ") + n;
    throw InputError("unknown RGB colour space '" + std::string(name) + "' (known: " + known + ")");
}

}  // namespace candela

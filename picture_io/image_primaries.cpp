#include "picture_io/image_primaries.h"

#include <cmath>
#include <sstream>

#include "spectral/error.h"

namespace candela {
namespace {

constexpr const char* kNumberNames[8] = {"red x",  "red y",  "green x", "green y",
                                         "blue x", "blue y", "white x", "white y"};

std::string xy(const Chromaticity& c) {
    std::ostringstream s;
    s << "(" << c.x << ", " << c.y << ")";
    return s.str();
}

[[noreturn]] void fail(const std::string& path, const std::string& what) {
    throw InputError(path + ": the \"chromaticities\" attribute " + what);
}

}  // namespace

bool isRec709Chromaticities(const std::array<double, 8>& xy) {
    const RgbColorSpace& rec = rec709();
    const double reference[8] = {rec.red.x,  rec.red.y,  rec.green.x, rec.green.y,
                                 rec.blue.x, rec.blue.y, rec.white.x, rec.white.y};
    for (int i = 0; i < 8; ++i)
        if (!(std::abs(xy[i] - reference[i]) <= kRec709ChromaticityTolerance)) return false;
    return true;
}

std::string ImagePrimaries::description() const {
    return "primaries R " + xy(space.red) + " G " + xy(space.green) + " B " + xy(space.blue) +
           ", white " + xy(space.white);
}

std::optional<ImagePrimaries> imagePrimaries(const ImageFile& file, const std::string& path) {
    if (!file.chromaticities) return std::nullopt;
    const std::vector<double>& c = *file.chromaticities;
    if (c.size() != 8) {
        std::ostringstream s;
        s << "has " << c.size() << " numbers";
        if (const auto it = file.attributes.find("chromaticities"); it != file.attributes.end())
            s << " (\"" << it->second << "\")";
        s << "; it needs 8: red, green, blue and white x, y";
        fail(path, s.str());
    }
    for (int i = 0; i < 8; ++i)
        if (!std::isfinite(c[i])) {
            std::ostringstream s;
            s << "has " << kNumberNames[i] << " = " << c[i] << "; its 8 numbers must be finite";
            fail(path, s.str());
        }
    const Chromaticity red{c[0], c[1]}, green{c[2], c[3]}, blue{c[4], c[5]}, white{c[6], c[7]};

    if (isRec709Chromaticities({c[0], c[1], c[2], c[3], c[4], c[5], c[6], c[7]}))
        return std::nullopt;
    const RgbColorSpace& rec = rec709();

    ImagePrimaries p;
    try {
        p.space = makeRgbColorSpace(path, red, green, blue, white);
    } catch (const InputError& e) {
        // rgb_colorspace.cpp's message says which (white y <= 0, collinear primaries, the white
        // outside the primaries' triangle).
        fail(path, "is degenerate: R " + xy(red) + " G " + xy(green) + " B " + xy(blue) +
                       ", white " + xy(white) + ": " + e.what());
    }
    p.to_rec709 = rgbConversionMatrix(p.space, rec, CatMethod::Bradford);
    return p;
}

}  // namespace candela

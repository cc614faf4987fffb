// The RGB illuminant uplift table (spectral/rgb_illuminant_table.h): greys are exactly D65-shaped,
// every colour's spectrum has that colour (XYZ under the 2 deg observer -> Rec.709), blends are
// continuous across the faces where channels tie.
#include <catch2/catch.hpp>
#include <random>

#include "spectral/colorimetry.h"
#include "spectral/named_spectra.h"
#include "spectral/rgb_colorspace.h"
#include "spectral/rgb_illuminant_table.h"

using namespace candela;

namespace {

// s(lambda) / D65(lambda) of an rgb as a reflectance spectrum (so its colour under D65 is rgb).
class BlendFactor final : public SpectrumFunction {
  public:
    BlendFactor(const RgbIlluminantTable& t, RgbIlluminantBlend b) : t_(t), b_(b) {}
    double value(double l) const override { return t_.reflectanceFactor(b_, l); }

  private:
    const RgbIlluminantTable& t_;
    RgbIlluminantBlend b_;
};

}  // namespace

TEST_CASE("rgb illuminant table: greys give D65 times the grey", "[analytic]") {
    const RgbIlluminantTable& t = RgbIlluminantTable::instance();
    for (float g : {1.0f, 0.25f, 37.0f}) {
        const RgbIlluminantBlend b = t.blend(g, g, g);
        CHECK(b.scale == 2 * g);
        for (double l : {360.0, 480.0, 560.0, 700.0, 830.0})
            CHECK(t.reflectanceFactor(b, l) == Approx(g).epsilon(1e-12));
    }
    CHECK(t.blend(0, 0, 0).scale == 0);
    CHECK(t.reflectanceFactor(t.blend(0, 0, 0), 500) == 0);
}

TEST_CASE("rgb illuminant table: every colour keeps its rgb", "[analytic]") {
    // Colour of s / D65 as a reflectance under D65 = rgb (as Candela's {"rgb"} reflectances are
    // defined: xyz_to_rgb(Rec.709) reflectiveXYZ / 100): the blend of node fits reproduces the
    // target up to the fits' residual, since the target is affine in the table coordinates.
    const RgbIlluminantTable& t = RgbIlluminantTable::instance();
    const Spectrum d65 = namedSpectrum("D65");
    const Mat3 to_rgb = rec709().xyz_to_rgb;
    std::mt19937_64 gen(3);
    std::uniform_real_distribution<float> u(0.0f, 1.0f);
    for (int k = 0; k < 40; ++k) {
        // Moderately saturated colours (the model reaches them), scaled up to 20.
        const float m = 20 * u(gen);
        const float rgb[3] = {m * (0.3f + 0.7f * u(gen)), m * (0.3f + 0.7f * u(gen)),
                              m * (0.3f + 0.7f * u(gen))};
        const RgbIlluminantBlend b = t.blend(rgb[0], rgb[1], rgb[2]);
        const Spectrum s(std::make_shared<BlendFactor>(t, b));
        const XYZ xyz = reflectiveXYZ(s, d65);
        const Vec3d got = to_rgb * Vec3d{{xyz.X / 100, xyz.Y / 100, xyz.Z / 100}};
        for (int c = 0; c < 3; ++c) CHECK(got[c] == Approx(rgb[c]).margin(1e-3 * m));
    }
}

TEST_CASE("rgb illuminant table: continuous where the largest channel changes", "[analytic]") {
    const RgbIlluminantTable& t = RgbIlluminantTable::instance();
    const RgbIlluminantBlend a = t.blend(1.0f, 1.0f, 0.3f);          // r and g tie
    const RgbIlluminantBlend b = t.blend(1.0f, 1.0f - 1e-6f, 0.3f);  // r largest
    const RgbIlluminantBlend c = t.blend(1.0f - 1e-6f, 1.0f, 0.3f);  // g largest
    for (double l : {400.0, 520.0, 610.0})
        for (const auto* x : {&b, &c})
            CHECK(t.reflectanceFactor(*x, l) == Approx(t.reflectanceFactor(a, l)).epsilon(1e-4));
}

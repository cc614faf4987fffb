// Materials from mesh files (scene_io/file_materials.h): a mesh shape without "material" takes
// the MTL / glTF materials, one shape per material, mapped as the table says. Pinned against
// independent numbers: a Lambertian's pi f = albedo and a smooth conductor's normal-incidence
// reflectance = F0 (both the `rgb` uplift of the file's colour); an emitter of colour (c, c, c)
// has the luminance c K_m int y-bar = c x 683.002 lm/W x 106.857 nm (CIE 1931 y-bar summed at
// 1 nm over 360-830 nm; pbrt-v4's CIE_Y_integral = 106.856895).
#include <catch2/catch.hpp>
#include <cmath>
#include <sstream>
#include <string>

#include "materials/coated_diffuse.h"
#include "materials/conductor.h"
#include "materials/dielectric.h"
#include "materials/diffuse.h"
#include "scene_io/scene_loader.h"
#include "spectral/constants.h"
#include "spectral/error.h"
#include "spectral/observer.h"
#include "spectral/rgb_to_spectrum.h"

using namespace candela;
using Catch::Contains;

namespace {

LoadedScene loadMesh(const std::string& file) {
    return loadSceneFromText(
        R"({"format": "candela/1", "shapes": [{"type": "mesh", "file": ")" + file + R"("}]})",
        "file_materials.json", CANDELA_TEST_DATA_DIR "/scene_io");
}

template <class M>
const M* materialOf(const LoadedScene& s, unsigned id) {
    return dynamic_cast<const M*>(s.scene->shape(id).material);
}

// pi f(normal, normal) of a material: the albedo for a Lambertian.
double piF(const Material& m, double lambda_nm, double u = 0.5, double v = 0.5) {
    ShadingPoint at;
    at.u = u, at.v = v;
    return kPi * m.eval(at, {0, 0, 1}, {0, 0, 1}, SampledWavelengths::fixed(lambda_nm))[0];
}

// The weight of the mirror sample at normal incidence: the Fresnel reflectance F(0).
double normalIncidenceReflectance(const Material& m, double lambda_nm) {
    const BsdfSample s =
        m.sample(ShadingPoint{}, {0, 0, 1}, SampledWavelengths::fixed(lambda_nm), 0.5, 0.5, 0.5);
    REQUIRE(s.valid());
    CHECK(s.wi.z == Approx(1.0));
    return s.weight()[0];
}

// Luminance (cd/m2) of an area emitter's radiance toward its normal: K_m int V L dl, 1 nm steps.
double luminance(const AreaLight& light, const Vec3& n) {
    double sum = 0;
    for (double l = 360; l <= 830; l += 1)
        sum += (l == 360 || l == 830 ? 0.5 : 1.0) * cie1931().y(l) *
               light.emitted(n, n, SampledWavelengths::fixed(l))[0];
    return 683.002 * sum;
}

constexpr double kYbarIntegral_nm = 106.856895;

bool hasWarning(const LoadedScene& s, const std::string& needle) {
    int n = 0;
    for (const auto& w : s.warnings) n += w.find(needle) != std::string::npos;
    INFO("warnings containing '" << needle << "': " << n);
    return n == 1;
}

}  // namespace

TEST_CASE("OBJ + MTL materials map to Candela's", "[io]") {
    // materials.obj: six quads, usemtl matte, textured, plastic, mirror, glass, lamp (in that
    // order, which is the order of the shapes).
    const LoadedScene s = loadMesh("materials.obj");
    REQUIRE(s.scene->shapeCount() == 6);
    for (double l : {450.0, 550.0, 650.0}) {
        INFO("lambda = " << l << " nm");
        // matte: Kd 0.6 0.3 0.1, illum 1 -> diffuse.
        const auto* matte = materialOf<DiffuseMaterial>(s, 0);
        REQUIRE(matte);
        CHECK(piF(*matte, l) == Approx(rgbToReflectance(0.6, 0.3, 0.1)(l)).epsilon(1e-5));
        // mirror: Ks 0.9 0.8 0.7, illum 3 -> smooth conductor with F0 = Ks.
        const auto* mirror = materialOf<ConductorMaterial>(s, 3);
        REQUIRE(mirror);
        CHECK(normalIncidenceReflectance(*mirror, l) ==
              Approx(rgbToReflectance(0.9, 0.8, 0.7)(l)).epsilon(1e-4));
    }
    // textured: Kd 1 1 1 x map_Kd texels2x2.png -> a textured diffuse (texel values:
    // test_image_texture.cpp); at the centre of the lower-right texel (u, v) = (0.75, 0.25) it is
    // the grey code 128: sRGB-decoded ((128/255 + 0.055) / 1.055)^2.4 = 0.2158605, flat.
    const auto* textured = materialOf<DiffuseMaterial>(s, 1);
    REQUIRE(textured);
    CHECK(s.scene->shape(1).shape->hasUv());
    CHECK(piF(*textured, 500, 0.75, 0.25) == Approx(0.2158605).epsilon(1e-4));
    CHECK(materialOf<CoatedDiffuseMaterial>(s, 2));            // plastic: illum 2, Ks > 0
    const auto* glass = materialOf<DielectricMaterial>(s, 4);  // illum 7, Ni 1.5
    REQUIRE(glass);
    CHECK(glass->transmits());
    // lamp: Ke 2 2 2 -> D65-shaped emission of luminance 2 K_m int y-bar.
    const AreaLight* lamp = s.scene->shape(5).light;
    REQUIRE(lamp);
    CHECK(luminance(*lamp, {0, 0, 1}) == Approx(2 * 683.002 * kYbarIntegral_nm).epsilon(2e-3));
    for (unsigned i = 0; i < 5; ++i) CHECK_FALSE(s.scene->shape(i).light);
    // Reported once each: the bump map and the Ks strength of the coated plastic.
    CHECK(hasWarning(s, "bump"));
    CHECK(hasWarning(s, "Ks strength"));
}

TEST_CASE("glTF pbrMetallicRoughness materials map to Candela's", "[io]") {
    // materials.gltf: plastic (metallic 0, roughness 0.5), gold (metallic 1, base colour
    // 1 0.766 0.336, roughness 0), glass (KHR_materials_transmission 1, KHR_materials_ior 1.45),
    // lamp (emissiveFactor 1 1 1 x KHR_materials_emissive_strength 4).
    const LoadedScene s = loadMesh("materials.gltf");
    REQUIRE(s.scene->shapeCount() == 4);
    CHECK(materialOf<CoatedDiffuseMaterial>(s, 0));
    const auto* gold = materialOf<ConductorMaterial>(s, 1);
    REQUIRE(gold);
    for (double l : {450.0, 550.0, 650.0})
        CHECK(normalIncidenceReflectance(*gold, l) ==
              Approx(rgbToReflectance(1.0, 0.766, 0.336)(l)).epsilon(1e-4));
    const auto* glass = materialOf<DielectricMaterial>(s, 2);
    REQUIRE(glass);
    CHECK(glass->transmits());
    // Smooth ior 1.45: normal-incidence R = ((1.45 - 1) / 2.45)^2 = 0.0337359; the sampler picks
    // reflection with that probability, so the pdf of the mirror direction is R.
    const SampledWavelengths wl = SampledWavelengths::fixed(550);
    const BsdfSample r = glass->sample(ShadingPoint{}, {0, 0, 1}, wl, 0.001, 0.5, 0.5);
    REQUIRE(r.valid());
    CHECK(r.wi.z == Approx(1.0));
    CHECK(r.pdf == Approx(0.0337359).epsilon(1e-4));
    const AreaLight* lamp = s.scene->shape(3).light;
    REQUIRE(lamp);
    CHECK(luminance(*lamp, {0, 1, 0}) == Approx(4 * 683.002 * kYbarIntegral_nm).epsilon(2e-3));
}

TEST_CASE("a mesh file without materials needs \"material\" in the scene", "[io]") {
    try {
        loadMesh("square_ascii.ply");
        FAIL("no error");
    } catch (const InputError& e) {
        CHECK_THAT(e.what(), Contains("file_materials.json:1") && Contains("shapes[0].material") &&
                                 Contains("square_ascii.ply"));
    }
}

TEST_CASE("the shipped textured example scene loads with its file materials", "[io]") {
    const LoadedScene s = loadScene(CANDELA_SOURCE_DIR "/data/scenes/textured/textured.json");
    REQUIRE(s.scene->shapeCount() == 3);  // tiles, glaze, lamp (one shape per MTL material)
    CHECK(s.scene->shape(0).shape->hasUv());
    CHECK(materialOf<DiffuseMaterial>(s, 0));
    CHECK(materialOf<CoatedDiffuseMaterial>(s, 1));
    REQUIRE(s.scene->shape(2).light);
    // Ke 0.2 0.2 0.2: luminance 0.2 K_m int y-bar.
    CHECK(luminance(*s.scene->shape(2).light, {0, -1, 0}) ==
          Approx(0.2 * 683.002 * kYbarIntegral_nm).epsilon(2e-3));
}

TEST_CASE("a .glb's embedded base colour texture is read and multiplied by the factor", "[io]") {
    // quad.glb: baseColorFactor (0.8, 0.6, 0.4) x texels2x2.png (embedded), metallic 0,
    // roughness 0.5 -> coated_diffuse, ior 1.5, alpha 0.25. At the lower-left texel's centre,
    // (u, v) = (0.25, 0.25), the texel is sRGB (20, 50, 210): the material must equal the same
    // coated_diffuse written with {"rgb": factor x decoded texel}.
    const LoadedScene s = loadMesh("quad.glb");
    REQUIRE(s.scene->shapeCount() == 1);
    CHECK(s.scene->shape(0).shape->hasUv());
    const auto* glb = materialOf<CoatedDiffuseMaterial>(s, 0);
    REQUIRE(glb);
    auto lin = [](int code) {
        const double v = code / 255.0;
        return v <= 0.04045 ? v / 12.92 : std::pow((v + 0.055) / 1.055, 2.4);
    };
    std::ostringstream ref;
    ref << R"({"format": "candela/1", "materials": {"m": {"type": "coated_diffuse", "ior": 1.5,
           "roughness": 0.25, "albedo": {"rgb": [)"
        << 0.8 * lin(20) << ", " << 0.6 * lin(50) << ", " << 0.4 * lin(210) << R"(]}}},
           "shapes": [{"type": "sphere", "center": [0, 0, 0], "radius": 1, "material": "m"}]})";
    const LoadedScene r = loadSceneFromText(ref.str(), "ref.json", ".");
    const Material& expected = *r.scene->shape(0).material;
    ShadingPoint at;
    at.u = 0.25, at.v = 0.25;
    const Vec3 wo = normalize(Vec3(0.3, 0.1, 0.9)), wi = normalize(Vec3(-0.2, 0.4, 0.8));
    for (double l : {450.0, 550.0, 650.0}) {
        const SampledWavelengths wl = SampledWavelengths::fixed(l);
        CHECK(glb->eval(at, wo, wi, wl)[0] ==
              Approx(expected.eval(ShadingPoint{}, wo, wi, wl)[0]).epsilon(1e-4));
    }
    for (const auto& w : s.warnings) CHECK(w.find("embedded") == std::string::npos);
}

TEST_CASE("a texture the MTL names but that is missing: InputError naming both files", "[io]") {
    try {
        loadMesh("missing_texture.obj");
        FAIL("no error");
    } catch (const InputError& e) {
        CHECK_THAT(e.what(), Contains("file_materials.json:1") && Contains("shapes[0].file") &&
                                 Contains("missing_texture.obj") && Contains("painted") &&
                                 Contains("no_such_texture.png"));
    }
}

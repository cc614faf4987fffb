// The `materials` section of SPEC.md section 3: every material type and key read into the model
// it names, checked against published values, and every bad value rejected with the file, the
// line and the key path.
#include <catch2/catch.hpp>
#include <cmath>
#include <string>

#include "scene_io/scene_loader.h"
#include "materials/coated_diffuse.h"
#include "materials/conductor.h"
#include "materials/dielectric.h"
#include "materials/thin_dielectric.h"
#include "spectral/error.h"

using namespace candela;
using Catch::Contains;

namespace {

// One material named "m" on a unit sphere (closed) at the origin.
LoadedScene loadMaterial(const std::string& material, const std::string& shape = "sphere") {
    const std::string shape_json =
        shape == "sphere"
            ? R"({"type": "sphere", "center": [0, 0, 0], "radius": 1, "material": "m"})"
        : shape == "inside_sphere"
            ? R"({"type": "sphere", "center": [0, 0, 0], "radius": 1, "inside": true, "material": "m"})"
            : R"({"type": "rectangle", "origin": [0, 0, 0], "edge_u": [1, 0, 0], "edge_v": [0, 0, 1], "material": "m"})";
    const std::string text = "{\n\"format\": \"candela/1\",\n\"materials\": {\n\"m\": " + material +
                             "\n},\n\"shapes\": [\n" + shape_json + "\n]\n}";
    return loadSceneFromText(text, "test.json", CANDELA_SOURCE_DIR "/data/scenes");
}

template <class T>
const T& materialOf(const LoadedScene& s) {
    const T* m = dynamic_cast<const T*>(s.scene->shape(0).material);
    REQUIRE(m != nullptr);
    return *m;
}

// Normal-incidence reflectance of a dielectric interface, ((n - 1) / (n + 1))^2 (Born and Wolf).
double normalReflectance(double n) { return std::pow((n - 1) / (n + 1), 2); }
// ... and of a conductor: ((n - 1)^2 + k^2) / ((n + 1)^2 + k^2).
double conductorNormalReflectance(double n, double k) {
    return ((n - 1) * (n - 1) + k * k) / ((n + 1) * (n + 1) + k * k);
}

}  // namespace

TEST_CASE("named glasses are the catalogue's: N-BK7 and N-SF11 at the d line", "[io][analytic]") {
    // Schott catalogue: N-BK7 nd = 1.51680, N-SF11 nd = 1.78472 at 587.56 nm (5 digits).
    const ShadingPoint at{};
    for (auto [name, nd] : {std::pair{"N-BK7", 1.51680}, std::pair{"N-SF11", 1.78472}}) {
        INFO(name);
        const LoadedScene s = loadMaterial(
            std::string(R"({"type": "dielectric", "ior": {"glass": ")") + name + "\"}}");
        const auto& m = materialOf<DielectricMaterial>(s);
        CHECK(m.reflectance(at, 1.0, 587.56) == Approx(normalReflectance(nd)).epsilon(2e-5));
        CHECK((m.flags() & kBsdfDispersive) != 0);
    }
    // Fused silica (Malitson 1965): n = 1.4585 at 587.6 nm; water 1.333 (Daimon and Masumura).
    const LoadedScene silica =
        loadMaterial(R"({"type": "dielectric", "ior": {"glass": "fused_silica"}})");
    CHECK(materialOf<DielectricMaterial>(silica).reflectance(at, 1.0, 587.56) ==
          Approx(normalReflectance(1.4585)).epsilon(2e-4));
}

TEST_CASE("Sellmeier and Cauchy indices from the scene file", "[io][analytic]") {
    const ShadingPoint at{};
    // The Schott N-BK7 coefficients written out give nd = 1.51680.
    const LoadedScene s = loadMaterial(R"({"type": "dielectric", "ior": {"sellmeier":
        {"B": [1.03961212, 0.231792344, 1.01046945], "C_um2": [0.00600069867, 0.0200179144, 103.560653]}}})");
    CHECK(materialOf<DielectricMaterial>(s).reflectance(at, 1.0, 587.56) ==
          Approx(normalReflectance(1.51680)).epsilon(2e-5));
    // Cauchy n = A + B / lambda^2: A = 1.5, B = 0.004 um^2 at 0.5 um gives 1.516.
    const LoadedScene c =
        loadMaterial(R"({"type": "dielectric", "ior": {"cauchy": {"A": 1.5, "B_um2": 0.004}}})");
    CHECK(materialOf<DielectricMaterial>(c).reflectance(at, 1.0, 500) ==
          Approx(normalReflectance(1.516)).epsilon(1e-9));
    // A flat table does not disperse either.
    const LoadedScene flat =
        loadMaterial(R"({"type": "dielectric", "ior": {"nm": [300, 900], "values": [1.5, 1.5]}})");
    CHECK((materialOf<DielectricMaterial>(flat).flags() & kBsdfDispersive) == 0);
    // A plain number does not disperse.
    const LoadedScene n = loadMaterial(R"({"type": "dielectric", "ior": 1.5})");
    CHECK((materialOf<DielectricMaterial>(n).flags() & kBsdfDispersive) == 0);
    CHECK(materialOf<DielectricMaterial>(n).reflectance(at, 1.0, 700) ==
          Approx(0.04).epsilon(1e-12));
    // exterior_ior: glass 1.5 in water 1.333 reflects ((1.5 - 1.333) / (1.5 + 1.333))^2.
    const LoadedScene w =
        loadMaterial(R"({"type": "dielectric", "ior": 1.5, "exterior_ior": 1.333})");
    CHECK(materialOf<DielectricMaterial>(w).reflectance(at, 1.0, 550) ==
          Approx(std::pow(0.167 / 2.833, 2)).epsilon(1e-9));
}

TEST_CASE("named metals are the tabulated measurements", "[io][analytic]") {
    const ShadingPoint at{};
    // Johnson and Christy 1972 at 616.8 nm: Au n = 0.21, k = 3.272; Ag n = 0.06, k = 4.152;
    // Cu n = 0.30, k = 3.205 (data/materials/metals/*.csv, tabulated wavelength).
    struct Row {
        const char* metal;
        double n, k;
    };
    for (const Row& r : {Row{"Au", 0.21, 3.272}, Row{"Ag", 0.06, 4.152}, Row{"Cu", 0.30, 3.205}}) {
        INFO(r.metal);
        const LoadedScene s =
            loadMaterial(std::string(R"({"type": "conductor", "metal": ")") + r.metal + "\"}");
        CHECK(materialOf<ConductorMaterial>(s).reflectance(at, 1.0, 616.8) ==
              Approx(conductorNormalReflectance(r.n, r.k)).epsilon(1e-9));
    }
    // eta and k given directly, as spectra.
    const LoadedScene s = loadMaterial(
        R"({"type": "conductor", "eta": 0.5, "k": {"nm": [300, 900], "values": [2, 4]}, "roughness": [0.1, 0.3]})");
    CHECK(materialOf<ConductorMaterial>(s).reflectance(at, 1.0, 600) ==
          Approx(conductorNormalReflectance(0.5, 3.0)).epsilon(1e-9));
    CHECK((materialOf<ConductorMaterial>(s).flags() & kBsdfGlossy) != 0);
}

TEST_CASE("thin films, panes and coatings load with their parameters", "[io][analytic]") {
    const ShadingPoint at{};
    // Quarter-wave MgF2 (n1 = 1.38) on glass (n2 = 1.52) at 550 nm, normal incidence:
    // R = ((n0 n2 - n1^2) / (n0 n2 + n1^2))^2 (Heavens 1955).
    const LoadedScene s = loadMaterial(R"({"type": "dielectric", "ior": 1.52,
        "coating": {"thin_film": {"ior": 1.38, "thickness_nm": 99.6376811594}}})");
    const double r = (1.52 - 1.38 * 1.38) / (1.52 + 1.38 * 1.38);
    CHECK(materialOf<DielectricMaterial>(s).reflectance(at, 1.0, 550) ==
          Approx(r * r).epsilon(1e-6));

    // A 6 mm pane of n = 1.52 at normal incidence: T = (1 - r) / (1 + r), r = ((n-1)/(n+1))^2.
    const LoadedScene p =
        loadMaterial(R"({"type": "thin_dielectric", "ior": 1.52, "thickness_mm": 6})", "rectangle");
    const double rp = normalReflectance(1.52);
    CHECK(materialOf<ThinDielectricMaterial>(p).shadowTransmittance(1.0, 550.0) ==
          Approx((1 - rp) / (1 + rp)).epsilon(1e-12));
    CHECK(p.scene->hasPanes());

    // coated_diffuse: the coating's index defaults to 1.5.
    const LoadedScene c = loadMaterial(R"({"type": "coated_diffuse", "albedo": 0.5})");
    CHECK(materialOf<CoatedDiffuseMaterial>(c).specularAlbedo(1.0, 550) ==
          Approx(0.04).epsilon(1e-9));
    const LoadedScene c2 =
        loadMaterial(R"({"type": "coated_diffuse", "albedo": 0.5, "ior": 1.3, "roughness": 0.2})");
    CHECK((materialOf<CoatedDiffuseMaterial>(c2).flags() & kBsdfGlossy) != 0);
    // An absorbing coating: T(mu) = exp(-tau / mu_t), at normal incidence exp(-0.2); a spectral
    // optical depth varies with lambda (here 0.1 at 400 nm to 0.5 at 700 nm: 0.3 at 550 nm).
    const LoadedScene c3 = loadMaterial(
        R"({"type": "coated_diffuse", "albedo": 0.5, "coating_optical_depth": 0.2})");
    CHECK(materialOf<CoatedDiffuseMaterial>(c3).coatingTransmittance(1.0, 550) ==
          Approx(std::exp(-0.2)).epsilon(1e-12));
    const LoadedScene c4 = loadMaterial(R"({"type": "coated_diffuse", "albedo": 0.5,
        "coating_optical_depth": {"nm": [400, 700], "values": [0.1, 0.5]}})");
    CHECK(materialOf<CoatedDiffuseMaterial>(c4).coatingTransmittance(1.0, 550) ==
          Approx(std::exp(-0.3)).epsilon(1e-9));
    CHECK(materialOf<CoatedDiffuseMaterial>(c4).coatingTransmittance(1.0, 400) ==
          Approx(std::exp(-0.1)).epsilon(1e-9));

    // Absorption inside a closed shape is accepted.
    CHECK_NOTHROW(loadMaterial(R"({"type": "dielectric", "ior": 1.5, "absorption_per_m": 2})"));
}

TEST_CASE("bad material input names the file, the line and the key path", "[io]") {
    struct Case {
        const char* what;
        std::string material;
        const char* key;
        const char* also;  // another piece the message must hold
        const char* shape = "sphere";
    };
    const std::vector<Case> cases = {
        {"unknown type", R"({"type": "plastic"})", "materials.m.type", "coated_diffuse"},
        {"unknown key", R"({"type": "conductor", "metal": "Au", "colour": 1})", "materials.m",
         "colour"},
        {"unknown metal", R"({"type": "conductor", "metal": "Unobtainium"})", "materials.m.metal",
         "Au"},
        {"unknown glass", R"({"type": "dielectric", "ior": {"glass": "BK7"}})",
         "materials.m.ior.glass", "N-BK7"},
        {"roughness above 1", R"({"type": "conductor", "metal": "Au", "roughness": 1.5})",
         "materials.m.roughness", "[0, 1]"},
        {"negative roughness", R"({"type": "dielectric", "ior": 1.5, "roughness": -0.1})",
         "materials.m.roughness", "[0, 1]"},
        {"anisotropic roughness out of range",
         R"({"type": "conductor", "metal": "Ag", "roughness": [0.1, 2]})",
         "materials.m.roughness[1]", "[0, 1]"},
        {"roughness of one element", R"({"type": "conductor", "metal": "Ag", "roughness": [0.1]})",
         "materials.m.roughness", "alpha_u"},
        {"zero ior", R"({"type": "dielectric", "ior": 0})", "materials.m.ior", "> 0"},
        {"ior from an illuminant name", R"({"type": "dielectric", "ior": "D65"})",
         "materials.m.ior", "not the spectrum name"},
        {"negative ior", R"({"type": "thin_dielectric", "ior": -1.5, "thickness_mm": 4})",
         "materials.m.ior", "> 0", "rectangle"},
        {"negative k", R"({"type": "conductor", "eta": 1.2, "k": -0.5})", "materials.m.k", ">= 0"},
        {"negative coating optical depth",
         R"({"type": "coated_diffuse", "albedo": 0.5, "coating_optical_depth": -0.1})",
         "materials.m.coating_optical_depth", ">= 0"},
        {"coating optical depth negative somewhere",
         R"({"type": "coated_diffuse", "albedo": 0.5,
             "coating_optical_depth": {"nm": [400, 700], "values": [0.1, -0.5]}})",
         "materials.m.coating_optical_depth", ">= 0"},
        {"eta zero somewhere",
         R"({"type": "conductor", "eta": {"nm": [300, 830], "values": [1, 0]}, "k": 1})",
         "materials.m.eta", "nm"},
        {"metal and eta", R"({"type": "conductor", "metal": "Au", "eta": 1, "k": 1})",
         "materials.m.metal", "not both"},
        {"Sellmeier negative in range",
         R"({"type": "dielectric", "ior": {"sellmeier": {"B": [-2, 0, 0], "C_um2": [0.01, 0, 0]}}})",
         "materials.m.ior", "finite and > 0"},
        {"Sellmeier pole in range",
         R"({"type": "dielectric", "ior": {"sellmeier": {"B": [1, 0, 0], "C_um2": [0.25, 0, 0]}}})",
         "materials.m.ior", "nm"},
        {"Sellmeier of two terms",
         R"({"type": "dielectric", "ior": {"sellmeier": {"B": [1, 0], "C_um2": [0.01, 0, 0]}}})",
         "materials.m.ior.sellmeier.B", "three"},
        {"zero film thickness",
         R"({"type": "conductor", "metal": "Ti", "coating": {"thin_film": {"ior": 2.4, "thickness_nm": 0}}})",
         "materials.m.coating.thin_film.thickness_nm", "> 0"},
        {"negative film thickness",
         R"({"type": "coated_diffuse", "albedo": 0.5, "coating": {"thin_film": {"ior": 1.4, "thickness_nm": -20}}})",
         "materials.m.coating.thin_film.thickness_nm", "> 0"},
        {"zero film index",
         R"({"type": "dielectric", "ior": 1.5, "coating": {"thin_film": {"ior": 0, "thickness_nm": 100}}})",
         "materials.m.coating.thin_film.ior", "> 0"},
        {"unknown coating", R"({"type": "dielectric", "ior": 1.5, "coating": {"paint": 1}})",
         "materials.m.coating", "paint"},
        {"pane thickness zero", R"({"type": "thin_dielectric", "ior": 1.5, "thickness_mm": 0})",
         "materials.m.thickness_mm", "positive", "rectangle"},
        {"negative absorption", R"({"type": "dielectric", "ior": 1.5, "absorption_per_m": -1})",
         "materials.m.absorption_per_m", ">= 0"},
        {"absorption on an open shape",
         R"({"type": "dielectric", "ior": 1.5, "absorption_per_m": 3})", "shapes[0].material",
         "closed", "rectangle"},
        {"dielectric on an inside sphere", R"({"type": "dielectric", "ior": 1.5})",
         "shapes[0].material", "inward", "inside_sphere"},
        {"anisotropic coated_diffuse",
         R"({"type": "coated_diffuse", "albedo": 0.5, "roughness": [0.1, 0.2]})",
         "materials.m.roughness", "isotropic"},
        {"coated albedo above 1", R"({"type": "coated_diffuse", "albedo": 1.1})",
         "materials.m.albedo", ""},
    };
    for (const Case& c : cases) {
        INFO(c.what);
        try {
            loadMaterial(c.material, c.shape);
            FAIL("no error for: " << c.what);
        } catch (const InputError& e) {
            const std::string msg = e.what();
            CHECK_THAT(msg, Contains("test.json:") && Contains(c.key) && Contains(c.also));
        }
    }
}

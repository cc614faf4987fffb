// Twin renders: pbrt-v4 scenes imported and rendered by Candela against the mean luminance that
// pbrt-v4's own numbers imply (its source read by hand, derivations in each test), and against
// the mean of a picture pbrt-v4 rendered (tests/data/scene_io/pbrt/README.md).
//
// Units (scene_io/pbrt_scene.h): pbrt-v4's int ybar L dl is Candela's luminance in cd/m2, so a
// pbrt-v4 film value Y (sensor cie1931, iso 100, exposure 1: PixelSensor::ToSensorRGB averages
// ybar(l) L(l) / pdf(l), with no 1 / int ybar) is the expected Candela luminance directly.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "mean_luminance.h"
#include "picture_io/image_file.h"
#include "scene_io/pbrt_scene.h"
#include "scene_io/scene_loader.h"
#include "support/exr_test_writer.h"
#include "support/scratch_dir.h"
#include "transport/light.h"
#include "transport/renderer.h"

using namespace candela;
namespace fs = std::filesystem;

namespace {

const fs::path kDir = fs::path(CANDELA_TEST_DATA_DIR) / "scene_io" / "pbrt";

LoadedScene loadText(const std::string& text);
using test::MeanLuminance;
MeanLuminance renderMean(const LoadedScene& s, int spp) {
    return test::renderMeanLuminance(s, spp);
}

// Mean luminance of a centred camera's picture over a floor lit on axis: the mean over pixel
// centres of cos^3 theta (E = I cos^3 theta / h^2 on the plane) for the given horizontal fov.
double meanCos3(double fov_h_deg, int w, int h) {
    const double t = std::tan(fov_h_deg * M_PI / 360.0);
    double sum = 0;
    for (int j = 0; j < h; ++j)
        for (int i = 0; i < w; ++i) {
            const double x = (2 * (i + 0.5) / w - 1) * t;
            const double y = (2 * (j + 0.5) / h - 1) * t * h / w;
            sum += std::pow(1.0 / std::sqrt(1 + x * x + y * y), 3);
        }
    return sum / (w * h);
}

void checkTwin(const std::string& text, double expected_cd_m2, int spp) {
    const LoadedScene s = loadText(text);
    const MeanLuminance ours = renderMean(s, spp);
    INFO("expected " << expected_cd_m2 << " cd/m2, Candela " << ours.mean << " +- "
                     << ours.standard_error);
    CHECK(std::abs(ours.mean - expected_cd_m2) < 0.02 * expected_cd_m2);
    CHECK(ours.standard_error < 0.005 * expected_cd_m2);
}

LoadedScene loadText(const std::string& text) {
    const PbrtImport imported = importPbrtText(text, "twin.pbrt", kDir.string());
    return loadSceneFromDocument(imported.document(), kDir.string());
}

}  // namespace

TEST_CASE("pbrt twin: the pbrt-v4 Cornell fixture renders to the mean of pbrt-v4's own EXR",
          "[pbrt][twin]") {
    // pbrt-v4 wrote R, G, B (linear sRGB primaries: Y = 0.2126 R + 0.7152 G + 0.0722 B exactly,
    // the sRGB luminance row) from its cie1931 sensor, i.e. Y = int ybar L dl per pixel; that is
    // the expected luminance in cd/m2 (16 spp, so its mean has a Monte Carlo error of its own).
    const ImageFile pbrt = readImageFile((kDir / "pbrt-v4_cornell_spectral.exr").string());
    REQUIRE(pbrt.width == 48);
    REQUIRE(pbrt.height == 32);
    double sum = 0, sum2 = 0;
    const int n = pbrt.width * pbrt.height;
    for (int y = 0; y < pbrt.height; ++y)
        for (int x = 0; x < pbrt.width; ++x) {
            const float* p = pbrt.at(x, y);
            const double Y = 0.2126 * p[0] + 0.7152 * p[1] + 0.0722 * p[2];
            sum += Y, sum2 += Y * Y;
        }
    const double pbrt_mean = sum / n;
    const double pbrt_se = std::sqrt((sum2 / n - pbrt_mean * pbrt_mean) / (n - 1));

    const LoadedScene s = loadScene((kDir / "pbrt-v4_cornell_spectral.pbrt").string());
    const MeanLuminance ours = renderMean(s, 256);
    const double sigma = std::hypot(pbrt_se, ours.standard_error);
    INFO("pbrt-v4 " << pbrt_mean << " +- " << pbrt_se << " cd/m2, Candela " << ours.mean << " +- "
                    << ours.standard_error);
    CHECK(std::abs(ours.mean - pbrt_mean) < std::max(0.02 * pbrt_mean, 3 * sigma));
}

TEST_CASE("pbrt twin: a closed diffuse box of emitters (power per triangle) is a furnace",
          "[pbrt][twin]") {
    // Six inward faces, each a 2 x 2 m quad of two 2 m2 triangles, diffuse 0.5, every one an
    // area light with "power" 2 pi. pbrt-v4 (DiffuseAreaLight::Create) makes one light per
    // triangle: L_e = scale / int(ybar D65) x power / (pi A) with A = 2 m2, i.e. int ybar L_e =
    // 2 pi / (2 pi) = 1 (cd/m2 in Candela's reading). In a closed box of albedo rho = 0.5 the
    // radiance everywhere is L_e (1 + rho + rho^2 + ... + rho^maxdepth) = 2 L_e for maxdepth 60
    // (to 1e-18): mean luminance 2 cd/m2.
    const std::string quad =
        "Shape \"trianglemesh\" \"integer indices\" [0 1 2 0 2 3] \"point3 P\" ";
    const std::string text =
        "LookAt 0 0 0  0 0 1  0 1 0\nCamera \"perspective\" \"float fov\" 60\n"
        "Film \"rgb\" \"integer xresolution\" 16 \"integer yresolution\" 16\n"
        "Integrator \"path\" \"integer maxdepth\" 60\nWorldBegin\n"
        "Material \"diffuse\" \"float reflectance\" 0.5\n"
        "AreaLightSource \"diffuse\" \"float power\" 6.283185307179586\n"
        // Wound so that cross(p1 - p0, p2 - p0) points out of the box; ReverseOrientation
        // turns every emitting side in.
        "ReverseOrientation\n" +
        quad + "[-1 -1 -1  1 -1 -1  1 -1 1  -1 -1 1]\n" +  // floor, outward -y
        quad + "[-1 1 -1  -1 1 1  1 1 1  1 1 -1]\n" +      // ceiling, +y
        quad + "[-1 -1 -1  -1 -1 1  -1 1 1  -1 1 -1]\n" +  // x = -1, -x
        quad + "[1 -1 -1  1 1 -1  1 1 1  1 -1 1]\n" +      // x = +1, +x
        quad + "[-1 -1 -1  -1 1 -1  1 1 -1  1 -1 -1]\n" +  // z = -1, -z
        quad + "[-1 -1 1  1 -1 1  1 1 1  -1 1 1]\n";       // z = +1, +z
    checkTwin(text, 2.0, 64);
}

TEST_CASE("pbrt twin: a matte quad under a uniform infinite light with illuminance",
          "[pbrt][twin]") {
    // "infinite" with "illuminance" E = 2 lx: pbrt-v4 sets scale = E / pi (lights.cpp, k_e = pi
    // for a uniform sky), so L = 2 / pi cd/m2. A Lambertian quad of reflectance 0.5 filling the
    // picture (100 m wide, seen from 1 m with a 30 deg fov) reflects 0.5 L = 1 / pi cd/m2.
    const std::string text =
        "LookAt 0 1 0  0 0 0  0 0 1\nCamera \"perspective\" \"float fov\" 30\n"
        "Film \"rgb\" \"integer xresolution\" 16 \"integer yresolution\" 16\nWorldBegin\n"
        "LightSource \"infinite\" \"float illuminance\" 2\n"
        "Material \"diffuse\" \"rgb reflectance\" [0.5 0.5 0.5]\n"
        "Shape \"bilinearmesh\" \"point3 P\" [-50 0 -50  50 0 -50  -50 0 50  50 0 50]\n";
    checkTwin(text, 1.0 / M_PI, 256);
}

TEST_CASE("pbrt twin: a textured quad under a uniform infinite light", "[pbrt][twin]") {
    // grey.png is sRGB code 188 everywhere: linear ((188/255 + 0.055) / 1.055)^2.4 = 0.50289
    // (IEC 61966-2-1), a grey, which pbrt-v4's RGBAlbedoSpectrum (and Candela's fit) turn into
    // that flat reflectance. Under L = 1 cd/m2 (scale 1, D65) the quad reflects 0.50289 cd/m2.
    const double rho = std::pow((188.0 / 255 + 0.055) / 1.055, 2.4);
    const std::string text =
        "LookAt 0 1 0  0 0 0  0 0 1\nCamera \"perspective\" \"float fov\" 30\n"
        "Film \"rgb\" \"integer xresolution\" 16 \"integer yresolution\" 16\nWorldBegin\n"
        "LightSource \"infinite\"\n"
        "Texture \"g\" \"spectrum\" \"imagemap\" \"string filename\" \"grey.png\"\n"
        "Material \"diffuse\" \"texture reflectance\" \"g\"\n"
        "Shape \"trianglemesh\" \"point3 P\" [-50 0 -50  50 0 -50  50 0 50  -50 0 50]\n"
        "  \"point2 uv\" [0 0 1 0 1 1 0 1] \"integer indices\" [0 1 2 0 2 3]\n";
    checkTwin(text, rho, 256);
}

TEST_CASE("pbrt twin: a spot with power lights the floor below it as I / h^2", "[pbrt][twin]") {
    // spot, "power" 100 lm, coneangle 30, conedeltaangle 10: pbrt-v4 (SpotLight::Create) sets
    // I = 100 / k_e, k_e = 2 pi ((1 - cos 20) + (cos 20 - cos 30) / 2) = 0.610355 sr, so
    // I = 163.839 cd inside 20 deg. On a floor of reflectance 0.5 at h = 2 m: E = I cos^3 theta /
    // h^2 and L = 0.5 E / pi. The camera at the spot looks straight down with fov 4 deg (all
    // within the full cone).
    const double c20 = std::cos(20 * M_PI / 180), c30 = std::cos(30 * M_PI / 180);
    const double I = 100 / (2 * M_PI * ((1 - c20) + (c20 - c30) / 2));
    const double expected = 0.5 * I / 4 / M_PI * meanCos3(4, 16, 16);
    const std::string text =
        "LookAt 0 2 0  0 0 0  0 0 1\nCamera \"perspective\" \"float fov\" 4\n"
        "Film \"rgb\" \"integer xresolution\" 16 \"integer yresolution\" 16\nWorldBegin\n"
        "LightSource \"spot\" \"float power\" 100 \"float coneangle\" 30 "
        "\"float conedeltaangle\" 10 \"point3 from\" [0 2 0] \"point3 to\" [0 0 0]\n"
        "Material \"diffuse\" \"float reflectance\" 0.5\n"
        "Shape \"bilinearmesh\" \"point3 P\" [-50 0 -50  50 0 -50  -50 0 50  50 0 50]\n";
    checkTwin(text, expected, 16);
}

TEST_CASE("pbrt twin: a smooth conductor mirrors a uniform sky by its normal-incidence Fresnel",
          "[pbrt][twin]") {
    // conductor eta 0.2, k 3, roughness 0: seen straight down (fov 2 deg, so within 1.5 deg of
    // normal incidence, where F changes by < 1e-4) it reflects F0 L with
    // F0 = ((n - 1)^2 + k^2) / ((n + 1)^2 + k^2) = (0.64 + 9) / (1.44 + 9) = 0.923372 and the sky's
    // L = 1 cd/m2 (infinite, scale 1).
    const double F0 = (0.64 + 9) / (1.44 + 9);
    const std::string text =
        "LookAt 0 1 0  0 0 0  0 0 1\nCamera \"perspective\" \"float fov\" 2\n"
        "Film \"rgb\" \"integer xresolution\" 8 \"integer yresolution\" 8\nWorldBegin\n"
        "LightSource \"infinite\"\n"
        "Material \"conductor\" \"float eta\" 0.2 \"float k\" 3\n"
        "Shape \"bilinearmesh\" \"point3 P\" [-50 0 -50  50 0 -50  -50 0 50  50 0 50]\n";
    checkTwin(text, F0, 16);
}

TEST_CASE("pbrt twin: a smooth dielectric sphere vanishes in a uniform sky", "[pbrt][twin]") {
    // A closed, non-absorbing dielectric (eta 1.5) in a uniform radiance field L leaves the
    // field uniform (every path out of it ends on the sky, each splitting conserving energy:
    // R + T = 1), so every pixel - glass or not - sees L = 1 cd/m2, with enough bounces
    // (maxdepth 100: the light trapped after 100 internal reflections is < 1e-6).
    const std::string text =
        "LookAt 0 0 -3  0 0 0  0 1 0\nCamera \"perspective\" \"float fov\" 40\n"
        "Film \"rgb\" \"integer xresolution\" 16 \"integer yresolution\" 16\n"
        "Integrator \"path\" \"integer maxdepth\" 100\nWorldBegin\n"
        "LightSource \"infinite\"\n"
        "Material \"dielectric\" \"float eta\" 1.5\nShape \"sphere\"\n";
    checkTwin(text, 1.0, 64);
}

namespace {

// A 3 x 3 single-channel ("Y") EXR, rows from the top: 1 2 1 / 1 3 1 / 1 4 1 (sum 15).
std::string writeNineExr() {
    const fs::path& dir = test::processScratchDir("candela-test-pbrt-goniometric");
    ExrTestPart part;
    part.width = part.height = 3;
    part.channels = {{"Y", {1, 2, 1, 1, 3, 1, 1, 4, 1}, false}};
    writeTestExr((dir / "nine.exr").string(), {part});
    return (dir / "nine.exr").string();
}

}  // namespace

TEST_CASE("pbrt twin: a goniometric light with power, its image's y/z swap and transform",
          "[pbrt][twin]") {
    // pbrt-v4 (GoniometricLight::Create, lights.cpp): scale /= SpectrumToPhotometric(I), then
    // with "power" P: scale *= P / k_e, k_e = 4 pi sum(pixels) / (w h) = 4 pi 15 / 9 = 20 pi / 3
    // sr. I(w) = scale I(lambda) pixel(uv), uv = EqualAreaSphereToSquare(w'), w' the direction in
    // the light's frame after swapYZ, (x, y, z) -> (x, z, y); the pixel is LookupNearest's
    // (int(u w), int(v h)), rows from the top of the file. So the luminous intensity toward w is
    // pixel(uv) P / k_e cd (int ybar I dl = 1 per unit scale), and a floor of reflectance 0.5 at
    // distance h seen from the light has L = 0.5 I cos^3 theta / (pi h^2).
    const std::string image = writeNineExr();
    const double k_e = 4 * M_PI * 15 / 9;
    SECTION("untransformed: +z in the world is w' = (0, 1, 0), uv = (1/2, 1): the bottom row") {
        // EqualAreaSphereToSquare(0, 1, 0) = (0.5, 1) -> pixel (int(1.5), int(3)) = (1, 3),
        // clamped to (1, 2), value 4. A wall at z = 2 seen from the light along +z (fov 4 deg,
        // all within that pixel).
        const double I = 4 * 100 / k_e;
        const std::string text =
            "LookAt 0 0 0  0 0 1  0 1 0\nCamera \"perspective\" \"float fov\" 4\n"
            "Film \"rgb\" \"integer xresolution\" 16 \"integer yresolution\" 16\nWorldBegin\n"
            "LightSource \"goniometric\" \"string filename\" \"" +
            image +
            "\" \"float power\" 100\n"
            "Material \"diffuse\" \"float reflectance\" 0.5\n"
            "Shape \"bilinearmesh\" \"point3 P\" [-50 -50 2  50 -50 2  -50 50 2  50 50 2]\n";
        checkTwin(text, 0.5 * I / (M_PI * 4) * meanCos3(4, 16, 16), 16);
    }
    SECTION("Translate 0 2 0, Rotate 180 about x, scale 2: the image centre points down") {
        // renderFromLight = T R, R = diag(1, -1, -1): straight down, world (0, -1, 0), is light
        // (0, 1, 0), w' = (0, 0, 1), uv = (1/2, 1/2): the centre pixel, value 3; I = 2 x 3 P / k_e.
        const double I = 2 * 3 * 100 / k_e;
        const std::string text =
            "LookAt 0 2 0  0 0 0  0 0 1\nCamera \"perspective\" \"float fov\" 4\n"
            "Film \"rgb\" \"integer xresolution\" 16 \"integer yresolution\" 16\nWorldBegin\n"
            "AttributeBegin\nTranslate 0 2 0\nRotate 180 1 0 0\n"
            "LightSource \"goniometric\" \"string filename\" \"" +
            image +
            "\" \"float power\" 100 \"float scale\" 2\nAttributeEnd\n"
            "Material \"diffuse\" \"float reflectance\" 0.5\n"
            "Shape \"bilinearmesh\" \"point3 P\" [-50 0 -50  50 0 -50  -50 0 50  50 0 50]\n";
        checkTwin(text, 0.5 * I / (M_PI * 4) * meanCos3(4, 16, 16), 16);
    }
}

namespace {

// One shape of a loaded scene as data, independent of how it was split into triangles: its
// distinct corners (sorted), its face normals (sorted) and area; or a sphere's centre and radius;
// with what it reflects and emits at a few wavelengths.
struct Piece {
    std::vector<Vec3> corners, normals;  // a sphere: {center, (radius, inside, 0)}, no normals
    double area_m2 = 0;
    std::vector<double> albedo, emitted;
};

// 380 and 750 nm: the tile's spectrum is zero outside 400-700 nm in both files.
constexpr double kProbe_nm[] = {380, 405, 455, 505, 555, 605, 655, 695, 750};

bool lexLess(const Vec3& a, const Vec3& b) {
    if (a.x != b.x) return a.x < b.x;
    if (a.y != b.y) return a.y < b.y;
    return a.z < b.z;
}

// Sorted, with points closer than 1e-9 m (or normals closer than 1e-9) taken as one.
std::vector<Vec3> distinct(std::vector<Vec3> v) {
    std::sort(v.begin(), v.end(), lexLess);
    std::vector<Vec3> out;
    for (const Vec3& p : v) {
        const bool seen = std::any_of(out.begin(), out.end(),
                                      [&](const Vec3& q) { return length(p - q) < 1e-9; });
        if (!seen) out.push_back(p);
    }
    return out;
}

std::vector<Piece> pieces(const Scene& scene) {
    std::vector<Piece> out;
    for (unsigned id = 0; id < scene.shapeCount(); ++id) {
        const Scene::ShapeEntry& e = scene.shape(id);
        Piece p;
        Vec3 center, n(0, 1, 0);
        double radius = 0;
        bool inside = false;
        if (const TriangleMesh* mesh = e.shape->triangles()) {
            std::vector<Vec3> normals;
            for (size_t t = 0; t + 2 < mesh->indices.size(); t += 3) {
                const Vec3& a = mesh->positions[mesh->indices[t]];
                const Vec3 c = cross(mesh->positions[mesh->indices[t + 1]] - a,
                                     mesh->positions[mesh->indices[t + 2]] - a);
                p.area_m2 += 0.5 * length(c);
                normals.push_back(normalize(c));
            }
            p.corners = distinct(mesh->positions);
            p.normals = distinct(normals);
            n = normals.front();
        } else if (e.shape->sphere(&center, &radius, &inside)) {
            p.corners = {center, Vec3(radius, inside ? 1 : 0, 0)};
        }
        REQUIRE(!p.corners.empty());  // neither triangles nor a sphere: not in these scenes
        for (double nm : kProbe_nm) {
            const SampledWavelengths wl = SampledWavelengths::fixed(nm);
            const Vec3 z(0, 0, 1);
            p.albedo.push_back(
                e.material ? M_PI * e.material->eval(ShadingPoint{p.corners[0]}, z, z, wl)[0]
                           : 0.0);
            p.emitted.push_back(e.light ? e.light->emitted(n, n, wl)[0] : 0.0);
            // One-sided emitters give nothing out of their back in both scenes.
            if (e.light) CHECK(e.light->emitted(n, -n, wl)[0] == 0.0f);
        }
        out.push_back(p);
    }
    return out;
}

bool close(const std::vector<Vec3>& a, const std::vector<Vec3>& b) {
    if (a.size() != b.size()) return false;
    for (size_t i = 0; i < a.size(); ++i)
        if (length(a[i] - b[i]) > 1e-9) return false;
    return true;
}

}  // namespace

TEST_CASE("pbrt twin: bench/scenes/cornell_pbrt.pbrt is data/scenes/cornell.json's scene",
          "[pbrt][twin]") {
    // bench_equal_error compares Candela's render of cornell.json with pbrt-v4's of this file; the
    // comparison means something only if they are the same scene: the same view, the same
    // surfaces facing the same way, albedos and relative emission spectrum.
    const LoadedScene json = loadScene(CANDELA_SOURCE_DIR "/data/scenes/cornell.json");
    const LoadedScene pbrt = loadScene(CANDELA_SOURCE_DIR "/bench/scenes/cornell_pbrt.pbrt");
    REQUIRE(json.camera);
    REQUIRE(pbrt.camera);
    CHECK(length(json.camera->from - pbrt.camera->from) < 1e-12);
    CHECK(length(normalize(json.camera->to - json.camera->from) -
                 normalize(pbrt.camera->to - pbrt.camera->from)) < 1e-12);
    CHECK(length(json.camera->up - pbrt.camera->up) < 1e-12);
    CHECK(json.camera->fov_deg == Approx(pbrt.camera->fov_deg).epsilon(1e-12));
    CHECK(json.camera->width * pbrt.camera->height == json.camera->height * pbrt.camera->width);

    const std::vector<Piece> a = pieces(*json.scene), b = pieces(*pbrt.scene);
    // 5 walls, the box, the sphere and the light.
    CHECK(a.size() == 8);
    REQUIRE(a.size() == b.size());
    int emitters = 0;
    for (const Piece& p : a) {
        const auto match = std::find_if(
            b.begin(), b.end(), [&](const Piece& q) { return close(p.corners, q.corners); });
        INFO("the shape with the corner " << p.corners[0].x << " " << p.corners[0].y << " "
                                          << p.corners[0].z);
        REQUIRE(match != b.end());
        CHECK(close(p.normals, match->normals));
        CHECK(p.area_m2 == Approx(match->area_m2).epsilon(1e-12));
        for (size_t i = 0; i < p.albedo.size(); ++i)
            CHECK(p.albedo[i] == Approx(match->albedo[i]).epsilon(1e-6));
        if (p.emitted[4] > 0) {
            ++emitters;
            // The units differ (1700 lm against pbrt's 1-nit D65): the spectra agree in shape.
            for (size_t i = 0; i < p.emitted.size(); ++i)
                CHECK(p.emitted[i] / p.emitted[4] ==
                      Approx(match->emitted[i] / match->emitted[4]).epsilon(1e-5));
        } else {
            CHECK(match->emitted[4] == 0.0);
        }
    }
    CHECK(emitters == 1);
    CHECK(pbrt.warnings.empty());  // nothing in the pbrt file was left out
}

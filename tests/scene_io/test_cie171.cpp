// The analytic test cases of CIE 171:2006 "Test cases to assess the accuracy of lighting computer
// programs" that Candela's features allow, each a scene file in data/scenes/cie171/ (runnable
// with `build/candela measure data/scenes/cie171/<file>`) run here through loadScene +
// evaluateSensors with the scene's own spp, seed and max_depth, and compared with its closed form.
//
// Section numbers: we do not have the report at hand. 5.2 (point source) and 5.3 (area source)
// we are fairly sure of; Ashdown's published errata of CIE 171 name 5.7 "diffuse reflections with
// internal obstructions"; every other number below is "as we recall it". Dimensions, reflectances
// and sensor positions are ours, chosen to exercise the same physics, not the report's tables.
//
// Tolerances: the direct light of point, spot and distant sources is computed exactly by the
// sensors (zero standard error), so those cases are checked to 1e-6 relative. Everything path
// traced (area sources, the sky, interreflections) is checked within 4 of its own standard errors
// (SPEC.md section 5), and the standard error itself must be small enough for the check to mean
// something. CIE171_REPORT=1 prints every comparison.
//
// Configuration factors used (Howell, "A catalog of radiation heat transfer configuration factors",
// cases for a differential planar element to a rectangle; also Lambert's polygon formula):
//   parallel, element below a corner of an a x b rectangle at height h, A = a/h, B = b/h:
//     Fc(A, B) = 1/(2 pi) [A/sqrt(1+A^2) atan(B/sqrt(1+A^2)) + B/sqrt(1+B^2) atan(A/sqrt(1+B^2))];
//     Fc is odd in A and in B, so any position is the signed sum of four corner terms:
//     F = Fc(x1, z1) - Fc(x0, z1) - Fc(x1, z0) + Fc(x0, z0)  (coordinates relative to the point).
//   perpendicular, rectangle in a plane at distance b from the element, perpendicular to the
//     element's plane, spanning [0, a] along the line of intersection and [0, c] out of the
//     element's plane:  G(a, c) = 1/(2 pi) [atan(a/b) - b/sqrt(b^2+c^2) atan(a/sqrt(b^2+c^2))],
//     odd in a and zero at c = 0, so [a0, a1] x [c0, c1] (c0 >= 0) is again a signed sum of four.
//   Lambert: E / L = 1/2 sum_i theta_i n . (v_i x v_i+1)/|v_i x v_i+1| for a polygon wholly above
//     the element's plane (v_i unit vectors to the vertices, theta_i the angle between them);
//     used here only to cross-check the two closed forms above.
// A Lambertian emitter of luminance L gives E = pi L F; a uniform sky of luminance L gives pi L
// on an unobstructed plane, so through an opening E / E_out = F (the sky component).
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <complex>
#include <cstdio>
#include <cstdlib>
#include <iterator>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include "scene_io/ies_file.h"
#include "scene_io/scene_loader.h"
#include "spectral/constants.h"
#include "spectral/error.h"
#include "transport/ies_distribution.h"
#include "transport/intensity_distribution.h"
#include "transport/sensor.h"
#include "validation/closed_forms.h"

using namespace candela;

namespace {

const std::string kCases = CANDELA_SOURCE_DIR "/data/scenes/cie171/";
constexpr double kDeg = kPi / 180.0;

std::vector<SensorResult> measureCase(const std::string& file) {
    const LoadedScene s = loadScene(kCases + file);
    SensorSettings settings;
    settings.path.max_depth = s.max_depth;
    settings.spp = s.spp;
    settings.seed = s.seed;
    settings.bin_nm = s.outputs.spectral_bin_nm;
    return evaluateSensors(*s.scene, s.sensors, settings);
}

void report(const std::string& what, double value, double stderr_value, double reference) {
    if (!std::getenv("CIE171_REPORT")) return;
    std::printf("%-58s %12.6g  stderr %10.4g  closed form %12.6g  (%+.3f sigma, %+.2e rel)\n",
                what.c_str(), value, stderr_value, reference,
                stderr_value > 0 ? (value - reference) / stderr_value : 0.0,
                (value - reference) / reference);
}

// Path-traced value within 4 standard errors of the closed form, with a meaningful stderr.
void checkStatistical(const std::string& what, double value, double stderr_value, double reference,
                      double max_relative_stderr) {
    report(what, value, stderr_value, reference);
    INFO(what << ": " << value << " +- " << stderr_value << " vs " << reference);
    CHECK(stderr_value > 0);
    CHECK(stderr_value <= max_relative_stderr * reference);
    CHECK(std::abs(value - reference) <= 4 * stderr_value);
}

void checkExact(const std::string& what, double value, double stderr_value, double reference) {
    report(what, value, stderr_value, reference);
    INFO(what << ": " << value << " vs " << reference);
    CHECK(value == Approx(reference).epsilon(1e-6).margin(1e-9));
    CHECK(stderr_value == 0.0);
}

std::string at(const Vec3& p) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "(%g, %g, %g)", p.x, p.y, p.z);
    return buf;
}

// Howell's configuration factors (validation/closed_forms.h).
using validation::cornerParallel;
using validation::factorParallel;
using validation::factorPerpendicular;

// Lambert's formula for a polygon seen from p with unit normal n (polygon wholly above the plane).
double factorPolygon(const Vec3& p, const Vec3& n, const std::vector<Vec3>& vertices) {
    double sum = 0;
    for (size_t i = 0; i < vertices.size(); ++i) {
        const Vec3 a = normalize(vertices[i] - p),
                   b = normalize(vertices[(i + 1) % vertices.size()] - p);
        const Vec3 g = cross(a, b);
        const double theta = std::acos(std::clamp(dot(a, b), -1.0, 1.0));
        if (length(g) > 0) sum += theta * dot(n, g) / length(g);
    }
    return std::abs(sum) / (2 * kPi);
}

double smoothstep(double a, double b, double x) {
    const double t = std::clamp((x - a) / (b - a), 0.0, 1.0);
    return t * t * (3 - 2 * t);
}

// The sky-component cases (roof, facade and glazed roof openings) accept at most 4 standard
// errors, and the standard error itself must stay below 0.5% of the sky component: the window is
// then at most 2% of the value (1.6-1.7% at the sample counts chosen; the old cap of 5% allowed
// 20%, and the 2-4% standard errors of 16384-32768 samples let a 10% error pass). The sky is a
// dome seen through a hole, so each sample is pi L or 0 (times the glass's T): a Bernoulli trial
// with relative standard error sqrt((1 - SC) / (SC N)). SC here is 0.02-0.12, so N runs from 0.4
// to 2.6 million per point: each point is its own sensor with its own "spp" in the scene file,
// sized for about 0.42% (e.g. SC = 0.0208 at (3, 0, 2) behind the facade: 2621440 samples).
// Measured in Release on one core: 2.0 s (roof), 5.5 s (facade), 2.6 s (glazed roof).
constexpr double kOpeningStderr = 0.005;

// CIE 171:2006's tabulated sky components for its sections 5.9 and 5.10 (their room, opening,
// sky and points) are not checked here: the report was not at hand, and no citable copy of those
// tables was found (searched: Ashdown's "CIE 171:2006 - Errata" at lightinganalysts.com, whose
// analyses cover test cases 5.7, 5.8 and 5.11; Dau's Iray validation against CIE 171:2006; Maamari
// and Fontoynont on the test cases). Our rooms are ours, so the closed forms above are the
// reference. Should the tables turn up, a scene with the report's geometry belongs next to these.

}  // namespace

TEST_CASE("configuration factors: corner sums agree with Lambert's polygon formula", "[analytic]") {
    // Parallel: rectangle [0.5, 2.5] x [-0.5, 0.5] at height 2 over points in general position.
    const std::vector<Vec3> rect = {{0.5, 2, -0.5}, {2.5, 2, -0.5}, {2.5, 2, 0.5}, {0.5, 2, 0.5}};
    for (const Vec3 p : {Vec3(1.5, 0, 0), Vec3(0.5, 0, -0.5), Vec3(3.5, 0, 1), Vec3(-1, 1, 2)}) {
        const double h = 2 - p.y;
        CHECK(factorParallel(0.5 - p.x, 2.5 - p.x, -0.5 - p.z, 0.5 - p.z, h) ==
              Approx(factorPolygon(p, {0, 1, 0}, rect)).epsilon(1e-12));
    }
    // Perpendicular: the same rectangle from points on the plane x = 0 (normal +x).
    for (const Vec3 p : {Vec3(0, 0, 0), Vec3(0, 1.5, 0.5), Vec3(0, 1.8, 1)}) {
        CHECK(factorPerpendicular(-0.5 - p.z, 0.5 - p.z, 0.5, 2.5, 2 - p.y) ==
              Approx(factorPolygon(p, {1, 0, 0}, rect)).epsilon(1e-12));
    }
    // Limits: an infinite parallel plane gives F = 1; a unit square at h = 1 under its corner
    // (A = B = 1) gives (1/pi) (1/sqrt 2) atan(1/sqrt 2) = 0.138532.
    CHECK(factorParallel(-1e6, 1e6, -1e6, 1e6, 1) == Approx(1).epsilon(1e-5));
    CHECK(cornerParallel(1, 1) == Approx(0.138532).epsilon(1e-5));
}

TEST_CASE("CIE 171 5.2 point source: E = I cos / d^2 on the floor and walls of a room",
          "[analytic]") {
    // Black room 4 x 3 x 4 m (x, y, z), isotropic source of I = 1000 cd at (2, 2.8, 2); sensor
    // grids of cell centres on the floor (8 x 8), the wall x = 0 (8 x 6) and the wall z = 0 (8 x
    // 6). E(p) = I n.(s - p) / |s - p|^3. The flux variant gives Phi = 4 pi 1000 lm: I = Phi / (4
    // pi). Walls of reflectance 0 leave only the direct component, which sensors compute exactly.
    for (const char* file : {"point_source.json", "point_source_flux.json"}) {
        const Vec3 s(2, 2.8, 2);
        for (const SensorResult& r : measureCase(file)) {
            REQUIRE(r.spec.points.size() == (r.spec.name == "floor" ? 64u : 48u));
            for (size_t i = 0; i < r.spec.points.size(); ++i) {
                const Vec3 d = s - r.spec.points[i];
                const double e = 1000 * dot(r.spec.normal, d) / std::pow(length(d), 3);
                checkExact(std::string(file) + " " + r.spec.name + " " + at(r.spec.points[i]),
                           r.photometric[i], r.photometric_stderr[i], e);
            }
        }
    }
}

// Also a regression test: when shadow rays left the offset origin parallel to the un-offset
// direction, they met the emitter's plane up to offset / cos(theta) too early and counted as
// occluded at grazing angles ((3, 1, -1) read 2 lx instead of 155 lx, (3.5, 0, 1) 44 instead of
// 110). Shadow rays now aim at the light point; every point agrees within 2.1 sigma.
TEST_CASE("CIE 171 5.3 area source: Lambertian rectangle on parallel and perpendicular planes",
          "[statistical]") {
    // Rectangle 2 m x 1 m, x in [0.5, 2.5], z in [-0.5, 0.5] at y = 2, emitting downwards with
    // L = 1000 cd/m2 (nothing else in the scene). E = pi L F with F the configuration factor:
    // parallel planes y = 0 and y = 1 (h = 2 - y), and the perpendicular plane x = 0 facing +x
    // (b = 2 - y, c in [0.5, 2.5], a in [-0.5 - z, 0.5 - z]).
    const double L = 1000;
    for (const SensorResult& r : measureCase("area_source.json")) {
        for (size_t i = 0; i < r.spec.points.size(); ++i) {
            const Vec3 p = r.spec.points[i];
            const double F =
                r.spec.normal.y > 0.5
                    ? factorParallel(0.5 - p.x, 2.5 - p.x, -0.5 - p.z, 0.5 - p.z, 2 - p.y)
                    : factorPerpendicular(-0.5 - p.z, 0.5 - p.z, 0.5, 2.5, 2 - p.y);
            checkStatistical("5.3 " + r.spec.name + " " + at(p), r.photometric[i],
                             r.photometric_stderr[i], kPi * L * F, 0.02);
        }
    }
}

TEST_CASE("distant light: E = E_perp cos(theta) on horizontal, vertical and tilted planes",
          "[analytic]") {
    // Not a CIE 171 case number we can vouch for (the direct sun of its daylight cases, as we
    // recall it): a distant source of 1000 lx on a plane facing it, travelling along (-1, -2,
    // -0.5).
    const Vec3 to_light = -normalize(Vec3(-1, -2, -0.5));
    for (const SensorResult& r : measureCase("distant.json"))
        for (size_t i = 0; i < r.spec.points.size(); ++i)
            checkExact("distant " + r.spec.name, r.photometric[i], r.photometric_stderr[i],
                       1000 * std::max(0.0, dot(r.spec.normal, to_light)));
}

TEST_CASE("CIE 171 light reflected by a diffuse plane: L = rho E / pi", "[statistical]") {
    // After the diffuse-reflection case of CIE 171 section 5 (5.5 as we recall it): an isotropic
    // 1000 cd source 2 m above an (effectively infinite, 40 x 40 m) plane of reflectance 0.5;
    // luminance meters aimed at floor points from several directions. Lambertian reflection:
    // L = rho E / pi with E = I h / d^3, independent of the viewing direction. The only noise is
    // the wavelength sampling of the photometric estimate.
    const double rho = 0.5, I = 1000, h = 2;
    for (const SensorResult& r : measureCase("diffuse_luminance.json")) {
        // The floor point the meter sees: position + t direction with y = 0.
        const Vec3 p =
            r.spec.position + r.spec.direction * (-r.spec.position.y / r.spec.direction.y);
        const double d = length(Vec3(0, h, 0) - p);
        checkStatistical("diffuse plane " + r.spec.name + " sees " + at(p), r.photometric[0],
                         r.photometric_stderr[0], rho * I * h / (d * d * d) / kPi, 0.01);
    }
}

TEST_CASE(
    "CIE 171 interreflections: integrating sphere, E_ind = rho Phi / (A (1 - rho)) everywhere",
    "[statistical]") {
    // After CIE 171 section 5.8 (as we recall it: the internally reflected component in a room of
    // uniform reflectance). In a sphere every point sees every area element with the same
    // configuration factor dA / A, so the reflected component is uniform and exact:
    // E_ind = rho Phi / (A (1 - rho)), A = 4 pi R^2, for any source position; the direct part
    // I cos / d^2 is computed exactly. R = 1 m, rho = 0.5, isotropic Phi = 1000 lm at (0.3, 0.1,
    // -0.2); max_depth 200 so truncation (rho^200) is nil.
    const double rho = 0.5, phi = 1000, A = 4 * kPi, I = phi / (4 * kPi);
    const Vec3 s(0.3, 0.1, -0.2);
    for (const SensorResult& r : measureCase("integrating_sphere.json")) {
        const Vec3 p = r.spec.points[0], d = s - p;
        const double e =
            I * dot(r.spec.normal, d) / std::pow(length(d), 3) + rho * phi / (A * (1 - rho));
        checkStatistical("sphere " + r.spec.name + " " + at(p), r.photometric[0],
                         r.photometric_stderr[0], e, 0.01);
    }
}

TEST_CASE("CIE 171 interreflections: cube of uniform reflectance, mean E = Phi / (A (1 - rho))",
          "[statistical]") {
    // After CIE 171 section 5.8 (as we recall it). Cube of 3 m, rho = 0.5 on all six faces,
    // isotropic 1000 lm at the centre. Flux balance on a closed enclosure of uniform reflectance:
    // the flux reaching the walls is Phi_in = Phi + rho Phi_in, so the mean (direct + reflected)
    // illuminance is Phi / (A (1 - rho)), A = 54 m2, exactly. Sampled here by 10 x 10 cell
    // centres per face, a midpoint rule; its quadrature error is checked separately on the direct
    // part (known exactly at every point) and allowed for.
    const double rho = 0.5, phi = 1000, A = 54, I = phi / (4 * kPi);
    const Vec3 s(1.5, 1.5, 1.5);
    double sum = 0, var = 0, direct = 0;
    size_t n = 0;
    for (const SensorResult& r : measureCase("cube_interreflection.json")) {
        for (size_t i = 0; i < r.spec.points.size(); ++i, ++n) {
            const Vec3 d = s - r.spec.points[i];
            sum += r.photometric[i];
            var += r.photometric_stderr[i] * r.photometric_stderr[i];
            direct += I * dot(r.spec.normal, d) / std::pow(length(d), 3);
        }
    }
    REQUIRE(n == 600);
    const double mean = sum / n, se = std::sqrt(var) / n, direct_mean = direct / n;
    // Midpoint rule on the direct part: within 0.3 % of Phi / A for 10 x 10 cells.
    report("cube: mean direct at cell centres vs Phi / A", direct_mean, 0, phi / A);
    CHECK(direct_mean == Approx(phi / A).epsilon(3e-3));
    // The reflected part: mean - exact direct mean against rho Phi / (A (1 - rho)). The reflected
    // field is far smoother than the direct one, so its quadrature error is smaller still.
    checkStatistical("cube: mean reflected component", mean - direct_mean, se,
                     rho * phi / (A * (1 - rho)), 0.01);
    // And the total as the flux balance states it, with the direct part's quadrature error added.
    report("cube: mean total illuminance", mean, se, phi / (A * (1 - rho)));
    CHECK(std::abs(mean - phi / (A * (1 - rho))) <= 4 * se + std::abs(direct_mean - phi / A));
}

TEST_CASE("CIE 171 uniform sky: unobstructed E = pi L on any plane", "[statistical]") {
    // Uniform sky (our dome: the same luminance over the whole sphere) of L = 1000 cd/m2. Any
    // unobstructed plane receives E = int L cos dw = pi L; the estimate is exact per wavelength, so
    // only the wavelength sampling of the photometric value is noise.
    for (const SensorResult& r : measureCase("sky_unobstructed.json"))
        checkStatistical("sky " + r.spec.name, r.photometric[0], r.photometric_stderr[0],
                         kPi * 1000, 0.01);
}

TEST_CASE("CIE 171 sky component through a roof opening: SC = F_parallel", "[statistical]") {
    // After CIE 171 section 5.9 (as we recall it: sky component for a roof unglazed opening), under
    // a uniform sky. Black room 4 x 3 x 4 m; a 2 x 2 m opening x, z in [1, 3] in the roof at y = 3.
    // Floor points: SC = E / E_out = F (parallel configuration factor of the opening, h = 3),
    // E_out = pi L. Interior reflectance 0: no internally reflected component. Sample counts and
    // the report's own tables: see kOpeningStderr and the note after it.
    const double L = 1000;
    for (const SensorResult& r : measureCase("sky_roof_opening.json"))
        for (size_t i = 0; i < r.spec.points.size(); ++i) {
            const Vec3 p = r.spec.points[i];
            const double F = factorParallel(1 - p.x, 3 - p.x, 1 - p.z, 3 - p.z, 3);
            checkStatistical("roof opening SC at " + at(p), r.photometric[i] / (kPi * L),
                             r.photometric_stderr[i] / (kPi * L), F, kOpeningStderr);
        }
}

TEST_CASE("CIE 171 sky component through a facade opening: SC = F_perpendicular", "[statistical]") {
    // After CIE 171 section 5.10 (as we recall it: sky component for a facade unglazed opening),
    // under a uniform sky. Black room 4 x 3 x 4 m; a window 2 m wide x 1 m high, z in [1, 3],
    // y in [1, 2], in the wall x = 0. Floor points (normal +y): the window is perpendicular to the
    // floor at distance b = x, spanning c = y in [1, 2] and a in [1 - z, 3 - z]; SC = F. There is
    // no ground outside (no externally reflected component) and the window lies wholly above
    // every floor point's horizon.
    const double L = 1000;
    for (const SensorResult& r : measureCase("sky_facade_opening.json"))
        for (size_t i = 0; i < r.spec.points.size(); ++i) {
            const Vec3 p = r.spec.points[i];
            const double F = factorPerpendicular(1 - p.z, 3 - p.z, 1, 2, p.x);
            checkStatistical("facade opening SC at " + at(p), r.photometric[i] / (kPi * L),
                             r.photometric_stderr[i] / (kPi * L), F, kOpeningStderr);
        }
}

TEST_CASE("spot light with an IES file: I = I_file(theta) x spot(theta)", "[analytic][io]") {
    // data/ies/downlight_c_rotational.ies (2400 cos^3 theta cd) behind a spot cone of 20 degrees
    // with falloff to 30, 2 m above the floor pointing down, no amount key: the file's candela
    // times the spot profile. Floor points at angle theta: E = I_file(theta) spot(theta) cos^3 /
    // h^2.
    const auto ies =
        loadIesDistribution(CANDELA_SOURCE_DIR "/data/ies/downlight_c_rotational.ies", {0, -1, 0});
    const double h = 2;
    const SensorResult r = measureCase("spot_ies.json").at(0);
    for (size_t i = 0; i < r.spec.points.size(); ++i) {
        const double theta = std::atan(r.spec.points[i].x / h), c = std::cos(theta);
        const double spot = smoothstep(std::cos(30 * kDeg), std::cos(20 * kDeg), c);
        checkExact("spot x IES at theta " + std::to_string(theta / kDeg), r.photometric[i],
                   r.photometric_stderr[i],
                   ies->intensityAtAngles_cd(theta / kDeg, 0) * spot * c * c * c / (h * h));
    }
}

TEST_CASE("spot light with a distribution: intensity is the product's peak, flux integrates it",
          "[analytic][io]") {
    auto scene = [](const std::string& light) {
        return R"({"format": "candela/1", "lights": [)" + light +
               R"(], "sensors": [{"name": "below", "type": "irradiance", "normal": [0, 1, 0], "points": [[0, 0, 0]]}]})";
    };
    auto below = [&](const std::string& light) {
        const LoadedScene s = loadSceneFromText(scene(light), "spot.json", kCases);
        SensorSettings settings;
        settings.spp = 1;
        return evaluateSensors(*s.scene, s.sensors, settings).at(0).photometric.at(0);
    };
    // IES x spot with `intensity`: 500 cd on the axis (the product's peak), E = 500 / 2^2.
    CHECK(below(R"({"type": "spot", "position": [0, 2, 0], "direction": [0, -1, 0], "cone_deg": 20,
                    "falloff_deg": 30, "spectrum": "D65", "distribution": {"ies": "../../ies/downlight_c_rotational.ies"},
                    "intensity": {"value": 500, "unit": "cd"}})") == Approx(125).epsilon(1e-6));
    // cosine x hard-edged spot of half angle 40: int cos dw over the cap = pi sin^2(40 deg), so
    // flux 1000 lm gives I0 = 1000 / (pi sin^2 40) and E below = I0 / 4.
    const double s40 = std::sin(40 * kDeg);
    CHECK(below(R"({"type": "spot", "position": [0, 2, 0], "direction": [0, -1, 0], "cone_deg": 40,
                    "falloff_deg": 40, "spectrum": "D65", "distribution": "cosine", "flux": {"value": 1000, "unit": "lm"}})") ==
          Approx(1000 / (kPi * s40 * s40) / 4).epsilon(1e-6));
    // isotropic x spot is the spot alone.
    CHECK(
        below(
            R"({"type": "spot", "position": [0, 2, 0], "direction": [0, -1, 0], "cone_deg": 20, "falloff_deg": 30,
                    "spectrum": "D65", "distribution": "isotropic", "flux": {"value": 1000, "unit": "lm"}})") ==
        Approx(
            below(
                R"({"type": "spot", "position": [0, 2, 0], "direction": [0, -1, 0], "cone_deg": 20,
                          "falloff_deg": 30, "spectrum": "D65", "flux": {"value": 1000, "unit": "lm"}})"))
            .epsilon(1e-6));
    // The product's flux integral against a 1-D Simpson integral of the same interpolated web:
    // int shape dw = 2 pi int_0^30deg I_file(theta)/2400 spot(theta) sin(theta) dtheta.
    const std::string file = CANDELA_SOURCE_DIR "/data/ies/downlight_c_rotational.ies";
    const auto ies = loadIesDistribution(file, {0, -1, 0});
    const ProductDistribution product(loadIesDistribution(file, {0, -1, 0}),
                                      makeSpotDistribution({0, -1, 0}, 20, 30), {0, -1, 0}, 30);
    CHECK(product.peak() == Approx(1.0));
    const int n = 20000;
    double sum = 0;
    for (int i = 0; i <= n; ++i) {
        const double t = 30 * kDeg * i / n, w = (i == 0 || i == n) ? 1 : (i % 2 ? 4 : 2);
        sum += w * ies->intensityAtAngles_cd(t / kDeg, 0) / 2400 *
               smoothstep(std::cos(30 * kDeg), std::cos(20 * kDeg), std::cos(t)) * std::sin(t);
    }
    CHECK(product.fluxPerIntensity_sr() ==
          Approx(2 * kPi * sum * (30 * kDeg / n) / 3).epsilon(1e-6));
}

// ---- Glazing and specular reflection ----------------------------------------------------------
//
// Written out here from the Fresnel equations, independently of materials/ (thin_dielectric.cpp,
// fresnel.cpp), so the cases below check the product against the textbook, not against itself.
//
// Pane of index n and thickness d in air, incidence angle theta, refraction angle theta_t
// (sin theta_t = sin theta / n). Single-interface reflectances
//   r_s = ((cos theta - n cos theta_t) / (cos theta + n cos theta_t))^2,
//   r_p = ((n cos theta - cos theta_t) / (n cos theta + cos theta_t))^2,
// internal transmittance of one crossing tau = exp(-sigma d / cos theta_t), and every internal
// reflection summed (incoherently) for each polarisation:
//   T_pol = (1 - r)^2 tau / (1 - r^2 tau^2)   (= (1 - r) / (1 + r) when tau = 1),
//   T = (T_s + T_p) / 2 for unpolarised light; at normal incidence, lossless: T = 2n / (n^2 + 1).
//
// CIE 171's glass. We have not seen the report's own table of T(theta). A user quoting it
// (Radiance-general mailing list, "Glass transmittance", 6 March 2017) says its glazed-opening
// test ("5.10 Sky Component under a roof glazed opening": a 1 x 1 m opening with 6 mm clear glass
// over a 4 x 4 x 3 m room) defines the directional transmittance of clear glass as Tregenza and
// Sharples' "Daylight Algorithms" 2.34, a fit in c = cos theta:
//   T(c) = -0.028378 + 3.156075 c - 3.058376 c^2 - 1.428919 c^3 + 4.014235 c^4 - 1.775827 c^5,
// which gives 0.87881 at 0 deg, 0.87590 at 30, 0.85855 at 45, 0.80185 at 60 and 0.57478 at 75.
// That glass absorbs: Greg Ward's reply in the same thread gives the internal transmittance 0.95712
// at normal incidence for n = 1.52 (Radiance's trans.cal, normal transmittance 0.88), i.e.
// sigma = -ln(0.95712) / 6 mm = 7.3044 /m. With that sigma the exact formula above reproduces the
// fit within 0.42 % at 0-75 deg (checked below); the fit is not used as a reference for Candela.
namespace {

constexpr double kGlassIor = validation::kCieGlassIor;
constexpr double kGlassThickness_m = validation::kCieGlassThickness_m;
const double kCieGlassAbsorption_per_m = validation::cieGlassAbsorption_per_m();
constexpr double kGlazingAngles_deg[] = {0, 30, 45, 60, 75};

double square(double x) { return x * x; }

// Born and Wolf's pane, incoherent multiple reflections (validation/closed_forms.h).
using validation::paneTransmittance;

double cieClearGlassFit(double c) {
    return -0.028378 +
           c * (3.156075 + c * (-3.058376 + c * (-1.428919 + c * (4.014235 - 1.775827 * c))));
}

// Fresnel reflectance of a smooth conductor (validation/closed_forms.h).
using validation::conductorReflectance;

// Elements of the form w(cos theta) cos theta_1 cos theta_2 / d^2 dA over a region in a plane at
// distance H parallel to the receiving element: both cosines are H / d, so the integrand is
// w(H / d) H^2 / d^4. With w = 1 the integrals are pi times the configuration factor; a
// Lambertian emitter of luminance L seen through w (a pane's T, a mirror's rho) gives E = L times
// them. Simpson's rule radially / along x, the periodic trapezoid rule in angle; the integrands are
// smooth (H > 0), so a few hundred nodes give 1e-10.
template <class Weight>
double diskIntegral(double a, double H, double r, Weight w) {
    const int ns = 400, nphi = 256;
    double sum = 0;
    for (int i = 0; i <= ns; ++i) {
        const double s = a * i / ns, simpson = (i == 0 || i == ns) ? 1 : (i % 2 ? 4 : 2);
        double ring = 0;
        for (int j = 0; j < nphi; ++j) {
            const double phi = 2 * kPi * j / nphi;
            const double d2 = H * H + s * s + r * r - 2 * s * r * std::cos(phi);
            ring += w(H / std::sqrt(d2)) * H * H / (d2 * d2);
        }
        sum += simpson * s * ring * (2 * kPi / nphi);
    }
    return sum * (a / ns) / 3;
}

template <class Weight>
double rectangleIntegral(double x0, double x1, double z0, double z1, double H, Weight w) {
    const int n = 400;
    double sum = 0;
    for (int i = 0; i <= n; ++i) {
        const double x = x0 + (x1 - x0) * i / n, wi = (i == 0 || i == n) ? 1 : (i % 2 ? 4 : 2);
        for (int j = 0; j <= n; ++j) {
            const double z = z0 + (z1 - z0) * j / n, wj = (j == 0 || j == n) ? 1 : (j % 2 ? 4 : 2);
            const double d2 = H * H + x * x + z * z;
            sum += wi * wj * w(H / std::sqrt(d2)) * H * H / (d2 * d2);
        }
    }
    return sum * ((x1 - x0) / n / 3) * ((z1 - z0) / n / 3);
}

// Howell's element-to-parallel-disk factor (validation/closed_forms.h).
using validation::factorParallelDisk;

const SensorResult& sensorNamed(const std::vector<SensorResult>& results, const std::string& name) {
    for (const SensorResult& r : results)
        if (r.spec.name == name) return r;
    FAIL("no sensor named " << name);
    return results.front();
}

}  // namespace

TEST_CASE("glazing and mirror references: Fresnel identities, quadratures against closed forms",
          "[analytic]") {
    // The pane: (1 - r)^2 / (1 - r^2) = (1 - r) / (1 + r); 2n / (n^2 + 1) at normal incidence.
    const double n = kGlassIor, r0 = square((n - 1) / (n + 1));
    CHECK(paneTransmittance(0, n, 0, kGlassThickness_m) ==
          Approx(2 * n / (n * n + 1)).epsilon(1e-12));
    CHECK(paneTransmittance(0, n, 0, kGlassThickness_m) ==
          Approx((1 - r0) / (1 + r0)).epsilon(1e-12));
    CHECK(paneTransmittance(0, n, 0, kGlassThickness_m) == Approx(0.918318).epsilon(1e-6));
    // With CIE 171's glass (sigma = 7.3044 /m) the exact form reproduces the report's fit.
    for (double deg : kGlazingAngles_deg) {
        const double theta = deg * kDeg;
        const double exact =
            paneTransmittance(theta, n, kCieGlassAbsorption_per_m, kGlassThickness_m);
        report("CIE glass: exact T vs CIE 171 fit at " + std::to_string(int(deg)) + " deg", exact,
               0, cieClearGlassFit(std::cos(theta)));
        CHECK(exact == Approx(cieClearGlassFit(std::cos(theta))).epsilon(5e-3));
    }
    // The conductor: normal incidence in closed form; k -> infinity is a perfect mirror.
    const std::complex<double> al(0.96, 6.69);
    CHECK(conductorReflectance(1, al) ==
          Approx((square(0.96 - 1) + square(6.69)) / (square(0.96 + 1) + square(6.69)))
              .epsilon(1e-12));
    CHECK(conductorReflectance(std::cos(60 * kDeg), {1, 1e6}) == Approx(1).epsilon(1e-9));
    // A dielectric is the k = 0 conductor: its (r_s + r_p) / 2 against the pane's interface.
    const double c45 = std::cos(45 * kDeg), ct = std::sqrt(1 - 0.5 / (n * n));
    CHECK(conductorReflectance(c45, {n, 0}) ==
          Approx(0.5 * (square((c45 - n * ct) / (c45 + n * ct)) +
                        square((n * c45 - ct) / (n * c45 + ct))))
              .epsilon(1e-12));
    // Quadratures with weight 1 against the configuration factors.
    auto one = [](double) { return 1.0; };
    for (double r : {0.0, 0.5, 1.0, 1.5, 3.0})
        CHECK(diskIntegral(1, 1.25, r, one) / kPi ==
              Approx(factorParallelDisk(1, 1.25, r)).epsilon(1e-9));
    CHECK(factorParallelDisk(1, 1.25, 0) == Approx(1 / (1.5625 + 1)).epsilon(1e-12));
    CHECK(rectangleIntegral(-1, 1, -1, 1, 3, one) / kPi ==
          Approx(factorParallel(-1, 1, -1, 1, 3)).epsilon(1e-9));
    CHECK(rectangleIntegral(0.5, 2.5, -1, 1, 3, one) / kPi ==
          Approx(factorParallel(0.5, 2.5, -1, 1, 3)).epsilon(1e-9));
}

TEST_CASE("CIE 171 glazing: directional transmittance of a 6 mm pane under the sun", "[analytic]") {
    // The sun (a distant source of 1000 lx, travelling along -y) through 2 x 2 m panes of n = 1.52,
    // 6 mm, tilted by theta = 0, 30, 45, 60, 75 deg about z, 10 m apart; a horizontal sensor 1 m
    // under each pane's centre and one beside them all, unglazed. E_behind / E_unglazed = T(theta):
    // the clear pane (no absorption) and CIE 171's glass (sigma = 7.3044 /m). The sensors compute
    // the sun's direct light exactly, through the pane, so the check is to 1e-6.
    const auto results = measureCase("glazing_distant.json");
    const SensorResult& open = sensorNamed(results, "unglazed");
    const double e_open = open.photometric.at(0);
    checkExact("glazing: unglazed sun", e_open, open.photometric_stderr.at(0), 1000);
    for (const auto& [name, sigma] :
         {std::pair<std::string, double>{"clear", 0.0}, {"cie glass", kCieGlassAbsorption_per_m}}) {
        const SensorResult& r = sensorNamed(results, name);
        REQUIRE(r.spec.points.size() == std::size(kGlazingAngles_deg));
        for (size_t i = 0; i < r.spec.points.size(); ++i) {
            const double deg = kGlazingAngles_deg[i];
            checkExact("glazing: " + name + " pane T at " + std::to_string(int(deg)) + " deg",
                       r.photometric[i] / e_open, r.photometric_stderr[i] / e_open,
                       paneTransmittance(deg * kDeg, kGlassIor, sigma, kGlassThickness_m));
        }
    }
}

// The pane's transmittance is taken at the angle of the true direction to the light, not of the
// shadow ray (which leaves from an offset origin and is tilted by offset / distance): exact to
// 1e-6 even at 75 degrees.
TEST_CASE("CIE 171 glazing: point source over an absorbing pane, E = I cos^3 / h^2 x T(theta)",
          "[analytic]") {
    // Isotropic 1000 cd at (0, 2, 0) over a horizontal 20 x 20 m pane of CIE 171's glass at y = 1;
    // floor points at x = 2 tan(theta) for theta = 0, 30, 45, 60, 75 deg: the ray to the source
    // crosses the pane at theta, E = I cos^3(theta) / h^2 T(theta) with h = 2.
    const double I = 1000, h = 2;
    const SensorResult r = measureCase("glazing_point.json").at(0);
    REQUIRE(r.spec.points.size() == std::size(kGlazingAngles_deg));
    for (size_t i = 0; i < r.spec.points.size(); ++i) {
        const double theta = std::atan(r.spec.points[i].x / h), c = std::cos(theta);
        checkExact(
            "glazing: point source through CIE glass at " +
                std::to_string(int(std::lround(theta / kDeg))) + " deg",
            r.photometric[i], r.photometric_stderr[i],
            I * c * c * c / (h * h) *
                paneTransmittance(theta, kGlassIor, kCieGlassAbsorption_per_m, kGlassThickness_m));
    }
}

TEST_CASE("CIE 171 sky component through a glazed roof opening: SC = (1/pi) int T cos^2 / d^2 dA",
          "[statistical]") {
    // The roof-opening case above (black room 4 x 3 x 4 m, 2 x 2 m opening x, z in [1, 3] at
    // y = 3, uniform sky of L = 1000 cd/m2) with the opening glazed with CIE 171's 6 mm glass (as
    // the report's glazed roof opening, per the quote above; our opening is 2 x 2 m). Floor points:
    // SC = E / (pi L) = (1/pi) int_opening T(theta) H^2 / d^4 dA, H = 3, cos theta = H / d.
    const double L = 1000, H = 3;
    auto T = [](double c) {
        return paneTransmittance(std::acos(std::min(1.0, c)), kGlassIor, kCieGlassAbsorption_per_m,
                                 kGlassThickness_m);
    };
    for (const SensorResult& r : measureCase("sky_roof_glazed_opening.json"))
        for (size_t i = 0; i < r.spec.points.size(); ++i) {
            const Vec3 p = r.spec.points[i];
            const double sc = rectangleIntegral(1 - p.x, 3 - p.x, 1 - p.z, 3 - p.z, H, T) / kPi;
            checkStatistical("glazed roof opening SC at " + at(p), r.photometric[i] / (kPi * L),
                             r.photometric_stderr[i] / (kPi * L), sc, kOpeningStderr);
        }
}

TEST_CASE("CIE 171 specular mirror: E = rho x the illuminance from the source's mirror image",
          "[statistical]") {
    // Two setups 50 m apart, each a Lambertian disk (radius a = 1 m, L = 1000 cd/m2) 1 m above a
    // 10 x 10 m smooth conductor at y = 0, emitting down onto it; sensors at y = 0.25 facing down
    // (the mirror), so the disk lies behind the sensors' plane and only its reflection reaches
    // them. The mirror image is a disk at distance H = 1 + 0.25 parallel to the sensor plane:
    //   E = L int_image rho(cos theta) H^2 / d^4 dA  (= rho pi L F for a constant rho),
    // with the incidence angle on the mirror equal to the angle at the sensor (parallel planes).
    // "ideal mirror": eta = 1, k = 1e6, rho = 1 - 4e-12 at normal incidence, so E = pi L F (F =
    // factorParallelDisk, reported alongside);
    // "aluminium-like mirror": eta = 0.96, k = 6.69 (about Al at 550 nm), rho from 0.921 at
    // normal incidence, varying with the angle, integrated over the image.
    const double L = 1000, a = 1, disk_y = 1;
    const auto results = measureCase("specular_mirror.json");
    for (const auto& [name, N, x0] :
         {std::tuple<std::string, std::complex<double>, double>{"ideal mirror", {1, 1e6}, 0},
          {"aluminium-like mirror", {0.96, 6.69}, 50}}) {
        const SensorResult& r = sensorNamed(results, name);
        for (size_t i = 0; i < r.spec.points.size(); ++i) {
            const Vec3 p = r.spec.points[i];
            const double H = disk_y + p.y, off = std::hypot(p.x - x0, p.z);
            const std::complex<double> index = N;
            const double e = L * diskIntegral(a, H, off, [index](double c) {
                                 return conductorReflectance(c, index);
                             });
            if (name == "ideal mirror")  // the quadrature of rho ~ 1 against the closed form
                report("mirror: quadrature vs pi L F at " + at(p), e, 0,
                       kPi * L * factorParallelDisk(a, H, off));
            checkStatistical("mirror: " + name + " at " + at(p), r.photometric[i],
                             r.photometric_stderr[i], e, 0.01);
        }
    }
}

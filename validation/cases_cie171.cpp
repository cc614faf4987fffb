// The CIE 171:2006 test cases Candela supports, as scene files in data/scenes/cie171/ (run as the
// user runs them, with the scene's own spp, seed and max_depth), against the closed forms of
// tests/scene_io/test_cie171.cpp; that file says which section numbers we are sure of and why our
// rooms are ours. Direct light of point, spot and distant sources is computed exactly (checked
// to 1e-6); everything path traced within 4 standard errors, the window capped.
#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdio>
#include <string>
#include <tuple>
#include <vector>

#include "scene_io/scene_loader.h"
#include "spectral/constants.h"
#include "transport/sensor.h"
#include "validation/cases.h"
#include "validation/closed_forms.h"

namespace candela::validation {

namespace {

constexpr double kDeg = kPi / 180.0;

std::vector<SensorResult> measureScene(const std::string& file, const RunContext& ctx) {
    const LoadedScene s = loadScene(std::string(CANDELA_DATA_DIR) + "/scenes/cie171/" + file);
    SensorSettings settings;
    settings.path = pathSettings(s);
    settings.spp = s.spp;
    settings.seed = s.seed;
    settings.threads = ctx.threads;
    settings.bin_nm = s.outputs.spectral_bin_nm;
    return evaluateSensors(*s.scene, s.sensors, settings);
}

std::string at(const std::string& sensor, const Vec3& p) {
    char buf[96];
    std::snprintf(buf, sizeof buf, "%s (%g, %g, %g)", sensor.c_str(), p.x, p.y, p.z);
    return buf;
}

const SensorResult& named(const std::vector<SensorResult>& rs, const std::string& name) {
    for (const SensorResult& r : rs)
        if (r.spec.name == name) return r;
    throw std::runtime_error("no sensor named " + name);
}

Outcome pointSource(const std::string& file, const RunContext& ctx) {
    const Vec3 s(2, 2.8, 2);  // 1000 cd (or 4 pi 1000 lm), black room 4 x 3 x 4 m
    Outcome o;
    o.unit = "lx";
    for (const SensorResult& r : measureScene(file, ctx))
        for (size_t i = 0; i < r.spec.points.size(); ++i) {
            const Vec3 d = s - r.spec.points[i];
            o.points.push_back({at(r.spec.name, r.spec.points[i]),
                                1000 * dot(r.spec.normal, d) / std::pow(length(d), 3),
                                r.photometric[i], r.photometric_stderr[i]});
        }
    return o;
}

Outcome areaSource(const RunContext& ctx) {
    const double L = 1000;  // 2 x 1 m rectangle x in [0.5, 2.5], z in [-0.5, 0.5] at y = 2
    Outcome o;
    o.unit = "lx";
    for (const SensorResult& r : measureScene("area_source.json", ctx))
        for (size_t i = 0; i < r.spec.points.size(); ++i) {
            const Vec3 p = r.spec.points[i];
            const double F =
                r.spec.normal.y > 0.5
                    ? factorParallel(0.5 - p.x, 2.5 - p.x, -0.5 - p.z, 0.5 - p.z, 2 - p.y)
                    : factorPerpendicular(-0.5 - p.z, 0.5 - p.z, 0.5, 2.5, 2 - p.y);
            o.points.push_back({at(r.spec.name, p), kPi * L * F, r.photometric[i],
                                r.photometric_stderr[i]});
        }
    return o;
}

Outcome distant(const RunContext& ctx) {
    const Vec3 to_light = -normalize(Vec3(-1, -2, -0.5));  // 1000 lx perpendicular
    Outcome o;
    o.unit = "lx";
    for (const SensorResult& r : measureScene("distant.json", ctx))
        for (size_t i = 0; i < r.spec.points.size(); ++i)
            o.points.push_back({at(r.spec.name, r.spec.points[i]),
                                1000 * std::max(0.0, dot(r.spec.normal, to_light)),
                                r.photometric[i], r.photometric_stderr[i]});
    return o;
}

Outcome diffuseLuminance(const RunContext& ctx) {
    const double rho = 0.5, I = 1000, h = 2;
    Outcome o;
    o.unit = "cd/m2";
    for (const SensorResult& r : measureScene("diffuse_luminance.json", ctx)) {
        const Vec3 p = r.spec.position + r.spec.direction * (-r.spec.position.y / r.spec.direction.y);
        const double d = length(Vec3(0, h, 0) - p);
        o.points.push_back({at(r.spec.name, p), rho * I * h / (d * d * d) / kPi, r.photometric[0],
                            r.photometric_stderr[0]});
    }
    return o;
}

Outcome sphere(const RunContext& ctx) {
    const double rho = 0.5, phi = 1000, A = 4 * kPi, I = phi / (4 * kPi);
    const Vec3 s(0.3, 0.1, -0.2);
    Outcome o;
    o.unit = "lx";
    for (const SensorResult& r : measureScene("integrating_sphere.json", ctx)) {
        const Vec3 p = r.spec.points[0], d = s - p;
        o.points.push_back({at(r.spec.name, p),
                            I * dot(r.spec.normal, d) / std::pow(length(d), 3) +
                                rho * phi / (A * (1 - rho)),
                            r.photometric[0], r.photometric_stderr[0]});
    }
    return o;
}

// Mean reflected component over the 600 cell centres: mean - exact direct mean against
// rho Phi / (A (1 - rho)) (the flux balance of a closed enclosure of uniform reflectance).
Outcome cube(const RunContext& ctx) {
    const double rho = 0.5, phi = 1000, A = 54, I = phi / (4 * kPi);
    const Vec3 s(1.5, 1.5, 1.5);
    double sum = 0, var = 0, direct = 0;
    size_t n = 0;
    for (const SensorResult& r : measureScene("cube_interreflection.json", ctx))
        for (size_t i = 0; i < r.spec.points.size(); ++i, ++n) {
            const Vec3 d = s - r.spec.points[i];
            sum += r.photometric[i];
            var += r.photometric_stderr[i] * r.photometric_stderr[i];
            direct += I * dot(r.spec.normal, d) / std::pow(length(d), 3);
        }
    Outcome o;
    o.unit = "lx";
    o.summary = {"mean reflected component over " + std::to_string(n) + " points",
                 rho * phi / (A * (1 - rho)), (sum - direct) / n, std::sqrt(var) / n};
    return o;
}

Outcome skyUnobstructed(const RunContext& ctx) {
    Outcome o;
    o.unit = "lx";
    for (const SensorResult& r : measureScene("sky_unobstructed.json", ctx))
        o.points.push_back({r.spec.name, kPi * 1000, r.photometric[0], r.photometric_stderr[0]});
    return o;
}

double cieGlassWeight(double c, const void*) {
    return paneTransmittance(std::acos(std::min(1.0, c)), kCieGlassIor, cieGlassAbsorption_per_m(),
                             kCieGlassThickness_m);
}

// Sky component SC = E / (pi L) through an opening of a black room 4 x 3 x 4 m, L = 1000 cd/m2.
Outcome skyOpening(const std::string& file, const RunContext& ctx) {
    const double L = 1000;
    Outcome o;
    o.unit = "";  // sky component
    for (const SensorResult& r : measureScene(file, ctx))
        for (size_t i = 0; i < r.spec.points.size(); ++i) {
            const Vec3 p = r.spec.points[i];
            double sc = 0;
            if (file == "sky_roof_opening.json")
                sc = factorParallel(1 - p.x, 3 - p.x, 1 - p.z, 3 - p.z, 3);
            else if (file == "sky_facade_opening.json")
                sc = factorPerpendicular(1 - p.z, 3 - p.z, 1, 2, p.x);
            else
                sc = rectangleIntegral(1 - p.x, 3 - p.x, 1 - p.z, 3 - p.z, 3, cieGlassWeight,
                                       nullptr) / kPi;
            o.points.push_back({at(r.spec.name, p), sc, r.photometric[i] / (kPi * L),
                                r.photometric_stderr[i] / (kPi * L)});
        }
    return o;
}

constexpr double kGlazingAngles_deg[] = {0, 30, 45, 60, 75};

Outcome glazingDistant(const RunContext& ctx) {
    const auto results = measureScene("glazing_distant.json", ctx);
    const double e_open = named(results, "unglazed").photometric.at(0);
    Outcome o;
    o.unit = "";  // transmittance
    o.points.push_back({"unglazed sun / 1000 lx", 1.0, e_open / 1000, 0});
    for (const auto& [name, sigma] :
         {std::pair<std::string, double>{"clear", 0.0}, {"cie glass", cieGlassAbsorption_per_m()}}) {
        const SensorResult& r = named(results, name);
        for (size_t i = 0; i < r.spec.points.size() && i < std::size(kGlazingAngles_deg); ++i) {
            const double deg = kGlazingAngles_deg[i];
            o.points.push_back({name + " T at " + std::to_string(int(deg)) + " deg",
                                paneTransmittance(deg * kDeg, kCieGlassIor, sigma,
                                                  kCieGlassThickness_m),
                                r.photometric[i] / e_open, r.photometric_stderr[i] / e_open});
        }
    }
    return o;
}

Outcome glazingPoint(const RunContext& ctx) {
    const double I = 1000, h = 2;
    const SensorResult r = measureScene("glazing_point.json", ctx).at(0);
    Outcome o;
    o.unit = "lx";
    for (size_t i = 0; i < r.spec.points.size(); ++i) {
        const double theta = std::atan(r.spec.points[i].x / h), c = std::cos(theta);
        o.points.push_back(
            {"theta " + std::to_string(int(std::lround(theta / kDeg))) + " deg",
             I * c * c * c / (h * h) *
                 paneTransmittance(theta, kCieGlassIor, cieGlassAbsorption_per_m(),
                                   kCieGlassThickness_m),
             r.photometric[i], r.photometric_stderr[i]});
    }
    return o;
}

Outcome spotIes(const RunContext& ctx) {
    // data/ies/downlight_c_rotational.ies tabulates I = 2400 cos^3(theta) cd every 5 degrees
    // (its [MORE] line; the table rounds to 0.1 cd). On the floor 2 m below a spot with cone 20
    // and falloff 30 degrees: E = I(theta) cos^3(theta) / h^2 inside the cone, and 0 beyond the
    // falloff angle (SPEC.md section 3). The points between 20 and 30 degrees, where the spot's
    // falloff shape (not part of SPEC.md) applies, are left out.
    const double h = 2;
    const SensorResult r = measureScene("spot_ies.json", ctx).at(0);
    Outcome o;
    o.unit = "lx";
    for (size_t i = 0; i < r.spec.points.size(); ++i) {
        const double theta = std::atan(r.spec.points[i].x / h), c = std::cos(theta);
        const double deg = theta / kDeg;
        if (deg > 20 + 1e-9 && deg < 30) continue;
        const double expected = deg >= 30 ? 0.0 : 2400 * c * c * c * c * c * c / (h * h);
        o.points.push_back({"theta " + std::to_string(int(std::lround(deg))) + " deg", expected,
                            r.photometric[i], r.photometric_stderr[i]});
    }
    return o;
}

double mirrorWeight(double c, const void* param) {
    return conductorReflectance(c, *static_cast<const std::complex<double>*>(param));
}

Outcome specularMirror(const RunContext& ctx) {
    const double L = 1000, a = 1, disk_y = 1;
    const auto results = measureScene("specular_mirror.json", ctx);
    Outcome o;
    o.unit = "lx";
    for (const auto& [name, N, x0] :
         {std::tuple<std::string, std::complex<double>, double>{"ideal mirror", {1, 1e6}, 0},
          {"aluminium-like mirror", {0.96, 6.69}, 50}}) {
        const SensorResult& r = named(results, name);
        for (size_t i = 0; i < r.spec.points.size(); ++i) {
            const Vec3 p = r.spec.points[i];
            const double H = disk_y + p.y, off = std::hypot(p.x - x0, p.z);
            const std::complex<double> index = N;
            o.points.push_back({at(name, p), L * diskIntegral(a, H, off, mirrorWeight, &index),
                                r.photometric[i], r.photometric_stderr[i]});
        }
    }
    return o;
}

}  // namespace

std::vector<Case> cie171Cases() {
    const std::string g = "cie171";
    const std::string howell = "Howell's configuration factors (planar element to rectangle): ";
    // Sky openings: stderr sized for about 0.42 % per point (a Bernoulli trial per sample); the
    // window is capped at 2 %, as tests/scene_io/test_cie171.cpp explains.
    const Tolerance exact = Tolerance::relative(1e-6), traced = Tolerance::statistical(0.01),
                    opening = Tolerance::statistical(0.02);
    auto file = [](const char* f) {
        return [f](const RunContext& ctx) { return pointSource(f, ctx); };
    };
    auto sky = [](const char* f) {
        return [f](const RunContext& ctx) { return skyOpening(f, ctx); };
    };
    return {
        {g, "5.2 point source, floor and walls (point_source.json)",
         "closed form: E = I cos / d^2", exact, true, file("point_source.json")},
        {g, "5.2 point source given by flux (point_source_flux.json)",
         "closed form: E = Phi / (4 pi) cos / d^2", exact, true, file("point_source_flux.json")},
        {g, "5.3 area source, parallel and perpendicular planes (area_source.json)",
         howell + "E = pi L F", Tolerance::statistical(0.02), true, areaSource},
        {g, "distant source on tilted planes (distant.json)", "closed form: E = E_perp cos theta",
         exact, true, distant},
        {g, "diffuse plane luminance (diffuse_luminance.json)",
         "closed form: L = rho E / pi, E = I h / d^3", traced, true, diffuseLuminance},
        {g, "integrating sphere (integrating_sphere.json)",
         "closed form: E = I cos / d^2 + rho Phi / (A (1 - rho))", traced, true, sphere},
        {g, "5.8 cube interreflections (cube_interreflection.json)",
         "flux balance: mean reflected E = rho Phi / (A (1 - rho))", traced, true, cube},
        {g, "uniform sky, unobstructed planes (sky_unobstructed.json)",
         "closed form: E = pi L", traced, true, skyUnobstructed},
        {g, "glazing under the sun, 6 mm panes (glazing_distant.json)",
         "Born and Wolf Fresnel with incoherent multiple reflections; CIE 171 glass sigma from "
         "G. Ward (Radiance-general, 2017)",
         exact, true, glazingDistant},
        {g, "glazing, point source over CIE glass (glazing_point.json)",
         "closed form: E = I cos^3 / h^2 T(theta)", exact, true, glazingPoint},
        {g, "spot light with an IES distribution (spot_ies.json)",
         "the file's own definition I = 2400 cos^3 theta (tabulated to 0.1 cd): E = I cos^3 / h^2 "
         "in the cone, 0 beyond the falloff",
         Tolerance::relative(1e-4), true, spotIes},
        {g, "specular mirror, disk image (specular_mirror.json)",
         "mirror image: E = L int rho(theta) H^2 / d^4 dA (Fresnel of eta + ik)", traced, false,
         specularMirror},  // 5.6 s on one core: full run only
        {g, "5.9 sky component, roof opening (sky_roof_opening.json)", howell + "SC = F_parallel",
         opening, false, sky("sky_roof_opening.json")},
        {g, "5.10 sky component, facade opening (sky_facade_opening.json)",
         howell + "SC = F_perpendicular", opening, false, sky("sky_facade_opening.json")},
        {g, "sky component, glazed roof opening (sky_roof_glazed_opening.json)",
         "SC = (1/pi) int T(theta) cos^2 / d^2 dA with CIE 171's glass", opening, false,
         sky("sky_roof_glazed_opening.json")},
    };
}

}  // namespace candela::validation

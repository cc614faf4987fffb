#include "picture_io/sensor_json.h"

#include <algorithm>
#include <limits>
#include <string>

#include "spectral/human_response.h"

namespace candela {

namespace {

// What a lighting engineer reads off a set of points: mean, min, max and uniformity Emin/Emean.
nlohmann::json summary(const std::vector<double>& values) {
    double mn = std::numeric_limits<double>::infinity(), mx = -mn, sum = 0;
    for (double v : values) mn = std::min(mn, v), mx = std::max(mx, v), sum += v;
    const double mean = values.empty() ? 0.0 : sum / values.size();
    if (values.empty()) mn = mx = 0;
    return {{"mean", mean},
            {"min", mn},
            {"max", mx},
            {"uniformity_min_mean", mean > 0 ? mn / mean : 0.0}};
}

std::vector<double> scaled(const std::vector<double>& v, double f) {
    std::vector<double> out;
    for (double x : v) out.push_back(x * f);
    return out;
}

// SPEC.md section 6: scotopic, alpha-opic (and their D65-equivalent values), photon quantities.
// `field` is "illuminance"/"irradiance" (irradiance sensors) or "luminance"/"radiance".
void addWeighted(const SensorResult& r, bool irradiance, nlohmann::json& j) {
    using nlohmann::json;
    auto values = [&](Weighting q) { return r.weighted[static_cast<int>(q)]; };
    auto errors = [&](Weighting q) { return r.weighted_stderr[static_cast<int>(q)]; };
    const std::string photo = irradiance ? "illuminance" : "luminance";
    const std::string photo_unit = irradiance ? "lx" : "cd_m2";
    const std::string radio = irradiance ? "irradiance" : "radiance";
    const std::string radio_unit = irradiance ? "W_m2" : "W_m2_sr";
    const std::string edi = irradiance ? "edi" : "edl";  // equivalent daylight ill./luminance
    const std::string per = irradiance ? "umol_m2_s" : "umol_m2_sr_s";

    j["scotopic_" + photo + "_" + photo_unit] = values(Weighting::Scotopic);
    j["scotopic_" + photo + "_stderr_" + photo_unit] = errors(Weighting::Scotopic);
    json alpha = json::object(), alpha_err = json::object(), eq = json::object(),
         eq_err = json::object();
    for (AlphaOpic a : kAlphaOpics) {
        const Weighting q =
            static_cast<Weighting>(static_cast<int>(Weighting::SCone) + static_cast<int>(a));
        const double k = 1.0 / alphaOpicD65Efficacy_W_lm(a);  // alpha-opic W -> D65-equivalent lm
        alpha[alphaOpicKey(a)] = values(q);
        alpha_err[alphaOpicKey(a)] = errors(q);
        eq[alphaOpicKey(a)] = scaled(values(q), k);
        eq_err[alphaOpicKey(a)] = scaled(errors(q), k);
    }
    j["alpha_opic_" + radio + "_" + radio_unit] = alpha;
    j["alpha_opic_" + radio + "_stderr_" + radio_unit] = alpha_err;
    j["alpha_opic_" + edi + "_" + photo_unit] = eq;
    j["alpha_opic_" + edi + "_stderr_" + photo_unit] = eq_err;
    j["melanopic_" + edi + "_" + photo_unit] = eq["mel"];
    j["melanopic_" + edi + "_stderr_" + photo_unit] = eq_err["mel"];
    if (irradiance) {
        j["ppfd_umol_m2_s"] = values(Weighting::Ppf);
        j["ppfd_stderr_umol_m2_s"] = errors(Weighting::Ppf);
        j["photon_irradiance_umol_m2_s"] = values(Weighting::Photons);
        j["photon_irradiance_stderr_umol_m2_s"] = errors(Weighting::Photons);
    } else {
        j["ppf_radiance_" + per] = values(Weighting::Ppf);
        j["ppf_radiance_stderr_" + per] = errors(Weighting::Ppf);
        j["photon_radiance_" + per] = values(Weighting::Photons);
        j["photon_radiance_stderr_" + per] = errors(Weighting::Photons);
        j["mesopic_luminance_cd_m2"] = r.mesopic;
        j["mesopic_luminance_stderr_cd_m2"] = r.mesopic_stderr;
    }
}

}  // namespace

nlohmann::json sensorToJson(const SensorResult& r) {
    using nlohmann::json;
    json j;
    j["name"] = r.spec.name;
    j["spp"] = r.spp;
    j["wavelengths_nm"] = r.bin_centres_nm;
    j["bin_width_nm"] = r.bin_width_nm;
    if (r.spec.type == SensorSpec::Type::Irradiance) {
        j["type"] = "irradiance";
        j["normal"] = {r.spec.normal.x, r.spec.normal.y, r.spec.normal.z};
        json pts = json::array();
        for (const Vec3& p : r.spec.points) pts.push_back({p.x, p.y, p.z});
        j["points"] = pts;
        if (r.spec.grid) {
            const SensorGrid& g = *r.spec.grid;
            j["grid"] = {{"origin", {g.origin.x, g.origin.y, g.origin.z}},
                         {"edge_u", {g.edge_u.x, g.edge_u.y, g.edge_u.z}},
                         {"edge_v", {g.edge_v.x, g.edge_v.y, g.edge_v.z}},
                         {"nu", g.nu},
                         {"nv", g.nv},
                         {"cell_area_m2", length(cross(g.edge_u, g.edge_v)) / (g.nu * g.nv)}};
        }
        j["irradiance_W_m2"] = r.radiometric;
        j["irradiance_stderr_W_m2"] = r.radiometric_stderr;
        j["illuminance_lx"] = r.photometric;
        j["illuminance_stderr_lx"] = r.photometric_stderr;
        j["spectral_irradiance_W_m2_nm"] = r.spectral;
        j["summary"]["illuminance_lx"] = summary(r.photometric);
        j["summary"]["irradiance_W_m2"] = summary(r.radiometric);
        addWeighted(r, true, j);
        j["summary"]["scotopic_illuminance_lx"] =
            summary(r.weighted[static_cast<int>(Weighting::Scotopic)]);
        j["summary"]["melanopic_edi_lx"] =
            summary(j["melanopic_edi_lx"].get<std::vector<double>>());
        j["summary"]["ppfd_umol_m2_s"] = summary(r.weighted[static_cast<int>(Weighting::Ppf)]);
    } else {
        j["type"] = "radiance";
        j["position"] = {r.spec.position.x, r.spec.position.y, r.spec.position.z};
        j["direction"] = {r.spec.direction.x, r.spec.direction.y, r.spec.direction.z};
        j["radiance_W_m2_sr"] = r.radiometric;
        j["radiance_stderr_W_m2_sr"] = r.radiometric_stderr;
        j["luminance_cd_m2"] = r.photometric;
        j["luminance_stderr_cd_m2"] = r.photometric_stderr;
        j["spectral_radiance_W_m2_sr_nm"] = r.spectral;
        addWeighted(r, false, j);
    }
    return j;
}

nlohmann::json sensorsToJson(const std::vector<SensorResult>& results, int spp) {
    nlohmann::json j;
    j["format"] = "candela-sensors/1";
    j["spp"] = spp;
    j["sensors"] = nlohmann::json::array();
    for (const auto& r : results) j["sensors"].push_back(sensorToJson(r));
    return j;
}

}  // namespace candela

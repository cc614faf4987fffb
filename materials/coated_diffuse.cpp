#include "materials/coated_diffuse.h"

#include <algorithm>
#include <cmath>

#include "geometry/sampling.h"
#include "materials/fresnel.h"
#include "materials/lane_average.h"
#include "spectral/constants.h"

namespace candela {
namespace {

constexpr double kTableStep_nm = 5.0;
constexpr int kAlbedoStrata = 48;  // VNDF strata per axis for the rough specular albedo

}  // namespace

CoatedDiffuseMaterial::CoatedDiffuseMaterial(SpectrumTextureRef albedo, SpectrumTextureRef ior,
                                             double roughness, std::optional<ThinFilm> film,
                                             double min_nm, double max_nm,
                                             SpectrumTextureRef optical_depth)
    : albedo_(std::move(albedo)),
      ior_(std::move(ior)),
      optical_depth_(std::move(optical_depth)),
      distribution_(roughness, roughness),
      film_(film),
      min_nm_(min_nm),
      step_nm_(kTableStep_nm) {
    if (!distribution_.effectivelySmooth()) {
        // The visible-normal strata of every tabulated cosine: the same at every wavelength, so
        // drawn once (only the Fresnel factor of each depends on lambda).
        facets_.resize(kCosines);
        for (int j = 0; j < kCosines; ++j) {
            const double mu = std::max(1e-4, static_cast<double>(j) / (kCosines - 1));
            const Vec3 wo(std::sqrt(std::max(0.0, 1.0 - mu * mu)), 0.0, mu);
            for (int a = 0; a < kAlbedoStrata; ++a)
                for (int b = 0; b < kAlbedoStrata; ++b) {
                    const Vec3 wm = distribution_.sampleVisibleNormal(wo, (a + 0.5) / kAlbedoStrata,
                                                                      (b + 0.5) / kAlbedoStrata);
                    const Vec3 wi = reflect(wo, wm);
                    if (!(wi.z > 0)) continue;
                    facets_[j].push_back(
                        {dot(wo, wm), distribution_.G(wo, wi) / distribution_.G1(wo)});
                }
        }
    }
    if (ior_->isConstantInWavelength()) constant_eta_ = ior_->evaluate(ShadingPoint{}, min_nm);
    if (!optical_depth_)
        constant_tau_ = 0.0;
    else if (optical_depth_->isConstantInWavelength())
        constant_tau_ = optical_depth_->evaluate(ShadingPoint{}, min_nm);
    if (!film_ && !std::isnan(constant_eta_) && !std::isnan(constant_tau_)) {
        tables_.push_back(tabulate(0.5 * (min_nm + max_nm)));
        return;
    }
    const int n = std::max(2, static_cast<int>(std::ceil((max_nm - min_nm) / step_nm_)) + 1);
    for (int i = 0; i < n; ++i) tables_.push_back(tabulate(min_nm + i * step_nm_));
}

unsigned CoatedDiffuseMaterial::flags() const {
    return kBsdfReflection | kBsdfDiffuse |
           (distribution_.effectivelySmooth() ? kBsdfSpecular : kBsdfGlossy);
}

double CoatedDiffuseMaterial::coatingReflectance(double cos, double eta, double lambda_nm) const {
    if (film_) return thinFilmReflectance(std::abs(cos), 1.0, *film_, eta, lambda_nm);
    return fresnelDielectric(std::abs(cos), eta);
}

double CoatedDiffuseMaterial::inverseRefractedCos(double mu, double eta) {
    const double cos_t2 = 1.0 - (1.0 - mu * mu) / (eta * eta);
    return cos_t2 > 0 ? 1.0 / std::sqrt(cos_t2) : INFINITY;  // none beyond the critical angle
}

double CoatedDiffuseMaterial::coatingTransmittance(double mu, double lambda_nm) const {
    const Coating c = coatingAt(lambda_nm);
    return transmittance(c.tau, c.eta, mu);
}
double CoatedDiffuseMaterial::transmittance(double tau, double eta, double mu) {
    if (tau == 0) return 1.0;
    return std::exp(-tau * inverseRefractedCos(mu, eta));
}

CoatedDiffuseMaterial::Table CoatedDiffuseMaterial::tabulate(double lambda_nm) const {
    Table t;
    const double eta = ior_->evaluate(ShadingPoint{}, lambda_nm);
    for (int j = 0; j < kCosines; ++j) {
        const double mu = std::max(1e-4, static_cast<double>(j) / (kCosines - 1));
        if (distribution_.effectivelySmooth()) {
            t.e.push_back(coatingReflectance(mu, eta, lambda_nm));
            continue;
        }
        // E(wo) = int f_spec cos dwi = mean over visible normals of F(wo.wm) G(wo, wi) / G1(wo),
        // the strata below the surface counting 0.
        double sum = 0;
        for (const Facet& f : facets_[j])
            sum += coatingReflectance(f.cos_om, eta, lambda_nm) * f.g_over_g1;
        t.e.push_back(sum / (kAlbedoStrata * kAlbedoStrata));
    }
    // K, X and Fbar (header) from the smooth interface, by the midpoint rule on a fine grid (E
    // linear between the tabulated cosines). With no absorption T = 1, X = 1 - Fbar and A = 1.
    const int m = 2048;
    double k = 0, escape = 0, escape_twice = 0, a = 0;
    const double tau = optical_depth_ ? optical_depth_->evaluate(ShadingPoint{}, lambda_nm) : 0.0;
    for (int i = 0; i < m; ++i) {
        const double mu = (i + 0.5) / m;
        const double x = mu * (kCosines - 1);
        const int j = std::min(static_cast<int>(x), kCosines - 2);
        // E as specularAlbedo returns it: F itself for a smooth coating, so that K = eta^2 X.
        const double f = coatingReflectance(mu, eta, lambda_nm);
        const double e =
            distribution_.effectivelySmooth() ? f : t.e[j] + (x - j) * (t.e[j + 1] - t.e[j]);
        const double tr = transmittance(tau, eta, mu);
        k += 2.0 * (1.0 - e) * tr * mu / m;
        escape += 2.0 * (1.0 - f) * tr * mu / m;
        escape_twice += 2.0 * (1.0 - f) * tr * tr * mu / m;
        // A = 2 int exp(-2 tau / m) m dm over inside cosines m (here the grid's mu).
        a += tau > 0 ? 2.0 * std::exp(-2.0 * tau / mu) * mu / m : 2.0 * mu / m;
    }
    t.k = k;
    t.escape = escape / (eta * eta);
    t.fbar = (tau > 0 ? a : 1.0) - escape_twice / (eta * eta);
    return t;
}

CoatedDiffuseMaterial::Coating CoatedDiffuseMaterial::coatingAt(double lambda_nm) const {
    // constant_tau_ is NaN only when optical_depth_ varies (it is 0 without one).
    return coatingAt(
        lambda_nm,
        std::isnan(constant_eta_) ? ior_->evaluate(ShadingPoint{}, lambda_nm) : constant_eta_,
        std::isnan(constant_tau_) ? optical_depth_->evaluate(ShadingPoint{}, lambda_nm)
                                  : constant_tau_);
}

CoatedDiffuseMaterial::Coating CoatedDiffuseMaterial::coatingAt(double lambda_nm, double eta,
                                                                double tau) const {
    Coating c;
    c.lambda_nm = lambda_nm;
    c.eta = eta;
    c.tau = tau;
    if (tables_.size() == 1) {
        c.a = c.b = &tables_[0];
        c.t = 0;
    } else {
        const double x = std::clamp((lambda_nm - min_nm_) / step_nm_, 0.0,
                                    static_cast<double>(tables_.size() - 1));
        const size_t i = std::min(static_cast<size_t>(x), tables_.size() - 2);
        c.t = x - i;
        c.a = &tables_[i];
        c.b = &tables_[i + 1];
    }
    c.k = (1 - c.t) * c.a->k + c.t * c.b->k;
    c.fbar = (1 - c.t) * c.a->fbar + c.t * c.b->fbar;
    c.escape = (1 - c.t) * c.a->escape + c.t * c.b->escape;
    return c;
}

CoatedDiffuseMaterial::Lanes CoatedDiffuseMaterial::lanesAt(const SampledWavelengths& wl) const {
    // A varying index or optical depth at all lanes at once, from the textures' 1 nm tables.
    const bool eta_varies = std::isnan(constant_eta_), tau_varies = std::isnan(constant_tau_);
    const SampledSpectrum eta = eta_varies ? ior_->valueAt(ShadingPoint{}, wl) : SampledSpectrum();
    const SampledSpectrum tau =
        tau_varies ? optical_depth_->valueAt(ShadingPoint{}, wl) : SampledSpectrum();
    Lanes lanes;
    for (int i = 0; i < SampledWavelengths::N; ++i)
        lanes[i] = coatingAt(wl.lambda_nm(i), eta_varies ? eta[i] : constant_eta_,
                             tau_varies ? tau[i] : constant_tau_);
    return lanes;
}

double CoatedDiffuseMaterial::specularAlbedo(const Coating& c, double mu) const {
    // A smooth coating's E is F, taken exactly: the specular lobe reflects exactly F, and the
    // table's linear interpolation between 32 cosines would leave rho(wo) of a white base short of
    // 1 by E_table - F (1.4e-3 at 80 degrees, 4e-3 at 89 for ior 1.5).
    if (distribution_.effectivelySmooth()) return coatingReflectance(mu, c.eta, c.lambda_nm);
    const double x = std::clamp(mu, 0.0, 1.0) * (kCosines - 1);
    const int j = std::min(static_cast<int>(x), kCosines - 2);
    auto at = [&](const Table& tab) { return tab.e[j] + (x - j) * (tab.e[j + 1] - tab.e[j]); };
    return (1 - c.t) * at(*c.a) + c.t * at(*c.b);
}

double CoatedDiffuseMaterial::specularAlbedo(double mu, double lambda_nm) const {
    return specularAlbedo(coatingAt(lambda_nm), mu);
}
double CoatedDiffuseMaterial::escapeNormalisation(double lambda_nm) const {
    return coatingAt(lambda_nm).k;
}
double CoatedDiffuseMaterial::internalReflectance(double lambda_nm) const {
    return coatingAt(lambda_nm).fbar;
}
double CoatedDiffuseMaterial::escapingFraction(double lambda_nm) const {
    return coatingAt(lambda_nm).escape;
}

SampledSpectrum CoatedDiffuseMaterial::specularF(double cos, const Lanes& lanes) const {
    SampledSpectrum f;
    for (int i = 0; i < SampledWavelengths::N; ++i)
        f[i] = static_cast<float>(coatingReflectance(cos, lanes[i].eta, lanes[i].lambda_nm));
    return f;
}

SampledSpectrum CoatedDiffuseMaterial::diffuse(const Outgoing& o, double mu_i) const {
    SampledSpectrum f;
    for (int i = 0; i < SampledWavelengths::N; ++i) {
        const Coating& c = o.lanes[i];
        double value = o.diffuse_factor[i] * (1.0 - specularAlbedo(c, mu_i));
        // T(mu_i) T(mu_o) in one exponential.
        if (c.tau > 0)
            value *= std::exp(-c.tau * (inverseRefractedCos(mu_i, c.eta) + o.inverse_cos_t_o[i]));
        f[i] = static_cast<float>(value);
    }
    return f;
}

CoatedDiffuseMaterial::Outgoing CoatedDiffuseMaterial::outgoing(
    const ShadingPoint& at, double mu_o, const SampledWavelengths& wl) const {
    Outgoing o;
    o.lanes = lanesAt(wl);
    const SampledSpectrum rho = albedo_->valueAt(at, wl);
    SampledSpectrum e;
    for (int i = 0; i < SampledWavelengths::N; ++i) {
        const Coating& c = o.lanes[i];
        const double e_o = specularAlbedo(c, mu_o);
        o.diffuse_factor[i] =
            rho[i] * (1.0 - e_o) * c.escape / (kPi * c.k * (1.0 - rho[i] * c.fbar));
        o.inverse_cos_t_o[i] = c.tau > 0 ? inverseRefractedCos(mu_o, c.eta) : 0.0;
        e[i] = static_cast<float>(e_o);
    }
    // The specular lobe is chosen with its albedo's share of E + (1 - E) rho (lane means).
    const double es = activeLaneMean(e, wl), rho_mean = activeLaneMean(rho, wl);
    const double total = es + (1.0 - es) * rho_mean;
    o.p_specular = total > 0 ? es / total : 1.0;
    return o;
}

SampledSpectrum CoatedDiffuseMaterial::eval(const Outgoing& o, const Vec3& wo,
                                            const Vec3& wi) const {
    SampledSpectrum f = diffuse(o, wi.z);
    if (!distribution_.effectivelySmooth()) {
        Vec3 wm = wo + wi;
        const double len = length(wm);
        if (len > 0) {
            wm = wm / len;
            const double g = distribution_.D(wm) * distribution_.G(wo, wi) / (4.0 * wo.z * wi.z);
            f += specularF(dot(wo, wm), o.lanes) * static_cast<float>(g);
        }
    }
    return f;
}

double CoatedDiffuseMaterial::pdf(const Outgoing& o, const Vec3& wo, const Vec3& wi) const {
    double pdf = (1.0 - o.p_specular) * cosineHemispherePdf(wi.z);
    if (!distribution_.effectivelySmooth()) {
        Vec3 wm = wo + wi;
        const double len = length(wm);
        if (len > 0) {
            wm = wm / len;
            pdf += o.p_specular * distribution_.visibleD(wo, wm) / (4.0 * std::abs(dot(wo, wm)));
        }
    }
    return pdf;
}

SampledSpectrum CoatedDiffuseMaterial::eval(const ShadingPoint& at, const Vec3& wo, const Vec3& wi,
                                            const SampledWavelengths& wl) const {
    if (!(wo.z > 0) || !(wi.z > 0)) return {};
    return eval(outgoing(at, wo.z, wl), wo, wi);
}

double CoatedDiffuseMaterial::pdf(const ShadingPoint& at, const Vec3& wo, const Vec3& wi,
                                  const SampledWavelengths& wl) const {
    if (!(wo.z > 0) || !(wi.z > 0)) return 0.0;
    return pdf(outgoing(at, wo.z, wl), wo, wi);
}

BsdfEval CoatedDiffuseMaterial::evalAndPdf(const ShadingPoint& at, const Vec3& wo, const Vec3& wi,
                                           const SampledWavelengths& wl) const {
    if (!(wo.z > 0) || !(wi.z > 0)) return {};
    const Outgoing o = outgoing(at, wo.z, wl);
    return {eval(o, wo, wi), pdf(o, wo, wi)};
}

BsdfSample CoatedDiffuseMaterial::sample(const ShadingPoint& at, const Vec3& wo,
                                         const SampledWavelengths& wl, double uc, double u1,
                                         double u2) const {
    BsdfSample s;
    if (!(wo.z > 0)) return s;
    const Outgoing o = outgoing(at, wo.z, wl);
    if (uc < o.p_specular) {
        if (distribution_.effectivelySmooth()) {
            s.wi = Vec3(-wo.x, -wo.y, wo.z);
            s.f = specularF(wo.z, o.lanes) * static_cast<float>(1.0 / wo.z);
            s.pdf = o.p_specular;
            s.flags = kBsdfReflection | kBsdfSpecular;
            return s;
        }
        const Vec3 wm = distribution_.sampleVisibleNormal(wo, u1, u2);
        s.wi = reflect(wo, wm);
        if (!(s.wi.z > 0)) return BsdfSample{};
        s.flags = kBsdfReflection | kBsdfGlossy;
    } else {
        s.wi = sampleCosineHemisphere(u1, u2);
        if (!(s.wi.z > 0)) return BsdfSample{};
        s.flags = kBsdfReflection | kBsdfDiffuse;
    }
    s.pdf = pdf(o, wo, s.wi);
    if (!(s.pdf > 0) || !std::isfinite(s.pdf)) return BsdfSample{};
    s.f = eval(o, wo, s.wi);
    return s;
}

}  // namespace candela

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
    const bool varies = film_.has_value() || !ior_->isConstantInWavelength() ||
                        (optical_depth_ && !optical_depth_->isConstantInWavelength());
    if (!varies) {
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

double CoatedDiffuseMaterial::coatingReflectance(double cos, double lambda_nm) const {
    const double eta = ior_->evaluate(ShadingPoint{}, lambda_nm);
    if (film_) return thinFilmReflectance(std::abs(cos), 1.0, *film_, eta, lambda_nm);
    return fresnelDielectric(std::abs(cos), eta);
}

double CoatedDiffuseMaterial::coatingTransmittance(double mu, double lambda_nm) const {
    if (!optical_depth_) return 1.0;
    const double tau = optical_depth_->evaluate(ShadingPoint{}, lambda_nm);
    if (tau == 0) return 1.0;
    const double eta = ior_->evaluate(ShadingPoint{}, lambda_nm);
    const double cos_t2 = 1.0 - (1.0 - mu * mu) / (eta * eta);
    if (!(cos_t2 > 0)) return 0.0;  // no refracted ray (eta < 1 beyond the critical angle)
    return std::exp(-tau / std::sqrt(cos_t2));
}

CoatedDiffuseMaterial::Table CoatedDiffuseMaterial::tabulate(double lambda_nm) const {
    Table t;
    const double eta = ior_->evaluate(ShadingPoint{}, lambda_nm);
    for (int j = 0; j < kCosines; ++j) {
        const double mu = std::max(1e-4, static_cast<double>(j) / (kCosines - 1));
        if (distribution_.effectivelySmooth()) {
            t.e.push_back(coatingReflectance(mu, lambda_nm));
            continue;
        }
        // E(wo) = int f_spec cos dwi = mean over visible normals of F(wo.wm) G(wo, wi) / G1(wo),
        // the strata below the surface counting 0.
        double sum = 0;
        for (const Facet& f : facets_[j])
            sum += coatingReflectance(f.cos_om, lambda_nm) * f.g_over_g1;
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
        // E as lookupE returns it: F itself for a smooth coating, so that K = eta^2 X.
        const double e = distribution_.effectivelySmooth()
                             ? coatingReflectance(mu, lambda_nm)
                             : t.e[j] + (x - j) * (t.e[j + 1] - t.e[j]);
        const double tr = coatingTransmittance(mu, lambda_nm);
        const double f = coatingReflectance(mu, lambda_nm);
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

const CoatedDiffuseMaterial::Table& CoatedDiffuseMaterial::tableAt(double lambda_nm, double* t,
                                                                   const Table** next) const {
    if (tables_.size() == 1) {
        *t = 0;
        *next = &tables_[0];
        return tables_[0];
    }
    const double x =
        std::clamp((lambda_nm - min_nm_) / step_nm_, 0.0, static_cast<double>(tables_.size() - 1));
    const size_t i = std::min(static_cast<size_t>(x), tables_.size() - 2);
    *t = x - i;
    *next = &tables_[i + 1];
    return tables_[i];
}

double CoatedDiffuseMaterial::lookupE(double mu, double lambda_nm) const {
    // A smooth coating's E is F, taken exactly: the specular lobe reflects exactly F, and the
    // table's linear interpolation between 32 cosines would leave rho(wo) of a white base short of
    // 1 by E_table - F (1.4e-3 at 80 degrees, 4e-3 at 89 for ior 1.5).
    if (distribution_.effectivelySmooth()) return coatingReflectance(mu, lambda_nm);
    auto at = [mu](const Table& tab) {
        const double x = std::clamp(mu, 0.0, 1.0) * (kCosines - 1);
        const int j = std::min(static_cast<int>(x), kCosines - 2);
        return tab.e[j] + (x - j) * (tab.e[j + 1] - tab.e[j]);
    };
    double t;
    const Table* b;
    const Table& a = tableAt(lambda_nm, &t, &b);
    return (1 - t) * at(a) + t * at(*b);
}

double CoatedDiffuseMaterial::specularAlbedo(double mu, double lambda_nm) const {
    return lookupE(mu, lambda_nm);
}
double CoatedDiffuseMaterial::escapeNormalisation(double lambda_nm) const {
    double t;
    const Table* b;
    const Table& a = tableAt(lambda_nm, &t, &b);
    return (1 - t) * a.k + t * b->k;
}
double CoatedDiffuseMaterial::internalReflectance(double lambda_nm) const {
    double t;
    const Table* b;
    const Table& a = tableAt(lambda_nm, &t, &b);
    return (1 - t) * a.fbar + t * b->fbar;
}
double CoatedDiffuseMaterial::escapingFraction(double lambda_nm) const {
    double t;
    const Table* b;
    const Table& a = tableAt(lambda_nm, &t, &b);
    return (1 - t) * a.escape + t * b->escape;
}

SampledSpectrum CoatedDiffuseMaterial::specularF(double cos, const SampledWavelengths& wl) const {
    SampledSpectrum f;
    for (int i = 0; i < SampledWavelengths::N; ++i)
        f[i] = static_cast<float>(coatingReflectance(cos, wl.lambda_nm(i)));
    return f;
}

SampledSpectrum CoatedDiffuseMaterial::diffuse(const ShadingPoint& at, double mu_o, double mu_i,
                                               const SampledWavelengths& wl) const {
    const SampledSpectrum rho = albedo_->valueAt(at, wl);
    SampledSpectrum f;
    for (int i = 0; i < SampledWavelengths::N; ++i) {
        const double l = wl.lambda_nm(i);
        const double fbar = internalReflectance(l), k = escapeNormalisation(l);
        const double x = escapingFraction(l);
        double value = rho[i] * (1.0 - lookupE(mu_i, l)) * (1.0 - lookupE(mu_o, l)) * x /
                       (kPi * k * (1.0 - rho[i] * fbar));
        if (optical_depth_) value *= coatingTransmittance(mu_i, l) * coatingTransmittance(mu_o, l);
        f[i] = static_cast<float>(value);
    }
    return f;
}

double CoatedDiffuseMaterial::specularProbability(const ShadingPoint& at, double mu_o,
                                                  const SampledWavelengths& wl) const {
    SampledSpectrum e;
    for (int i = 0; i < SampledWavelengths::N; ++i)
        e[i] = static_cast<float>(lookupE(mu_o, wl.lambda_nm(i)));
    const double es = activeLaneMean(e, wl);
    const double rho = activeLaneMean(albedo_->valueAt(at, wl), wl);
    const double total = es + (1.0 - es) * rho;
    return total > 0 ? es / total : 1.0;
}

SampledSpectrum CoatedDiffuseMaterial::eval(const ShadingPoint& at, const Vec3& wo, const Vec3& wi,
                                            const SampledWavelengths& wl) const {
    if (!(wo.z > 0) || !(wi.z > 0)) return {};
    SampledSpectrum f = diffuse(at, wo.z, wi.z, wl);
    if (!distribution_.effectivelySmooth()) {
        Vec3 wm = wo + wi;
        const double len = length(wm);
        if (len > 0) {
            wm = wm / len;
            const double g = distribution_.D(wm) * distribution_.G(wo, wi) / (4.0 * wo.z * wi.z);
            f += specularF(dot(wo, wm), wl) * static_cast<float>(g);
        }
    }
    return f;
}

double CoatedDiffuseMaterial::pdf(const ShadingPoint& at, const Vec3& wo, const Vec3& wi,
                                  const SampledWavelengths& wl) const {
    if (!(wo.z > 0) || !(wi.z > 0)) return 0.0;
    const double p_spec = specularProbability(at, wo.z, wl);
    double pdf = (1.0 - p_spec) * cosineHemispherePdf(wi.z);
    if (!distribution_.effectivelySmooth()) {
        Vec3 wm = wo + wi;
        const double len = length(wm);
        if (len > 0) {
            wm = wm / len;
            pdf += p_spec * distribution_.visibleD(wo, wm) / (4.0 * std::abs(dot(wo, wm)));
        }
    }
    return pdf;
}

BsdfSample CoatedDiffuseMaterial::sample(const ShadingPoint& at, const Vec3& wo,
                                         const SampledWavelengths& wl, double uc, double u1,
                                         double u2) const {
    BsdfSample s;
    if (!(wo.z > 0)) return s;
    const double p_spec = specularProbability(at, wo.z, wl);
    if (uc < p_spec) {
        if (distribution_.effectivelySmooth()) {
            s.wi = Vec3(-wo.x, -wo.y, wo.z);
            s.f = specularF(wo.z, wl) * static_cast<float>(1.0 / wo.z);
            s.pdf = p_spec;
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
    s.pdf = pdf(at, wo, s.wi, wl);
    if (!(s.pdf > 0) || !std::isfinite(s.pdf)) return BsdfSample{};
    s.f = eval(at, wo, s.wi, wl);
    return s;
}

}  // namespace candela

#include "transport/path_tracer.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "spectral/constants.h"

namespace candela {
namespace {

thread_local uint64_t t_rays_traced = 0;
thread_local PathTracer::RayLog* t_ray_log = nullptr;

// A ray crosses at most this many panes in a row (a facade of double glazing is 4); beyond, it is
// taken as blocked, which only a scene of hundreds of stacked panes would notice.
constexpr int kMaxPaneCrossings = 64;

inline void logShadow(const Ray& r) {
    if (t_ray_log) t_ray_log->shadow.push_back(r);
}
inline void logClosest(const Ray& r) {
    if (t_ray_log) t_ray_log->closest.push_back(r);
}

double powerHeuristic(double a, double b) {
    const double a2 = a * a, b2 = b * b;
    return a2 + b2 > 0 ? a2 / (a2 + b2) : 0.0;
}

Ray spawnRay(const Vec3& p, const Vec3& n, const Vec3& dir, double distance) {
    Ray r;
    r.origin = offsetRayOrigin(p, n, dir);
    r.direction = dir;
    r.t_min = 0;
    if (std::isfinite(distance)) {
        // Shadow ray to a point on a light: aim from the offset origin at the target itself (the
        // parallel ray from the offset origin meets the light's surface up to one offset early)
        // and stop short of it by the same offset offsetRayOrigin uses at the target, so the
        // light's own surface never occludes it, even kilometres from the world origin.
        const Vec3 target = p + dir * distance;
        const Vec3 to_target = target - r.origin;
        const double len = length(to_target);
        if (len > 0) r.direction = to_target / len;
        r.t_max = std::max(0.0, len * (1.0 - 1e-5) - rayOffset_m(target));
    }
    return r;
}

// exp(-sigma_a(lambda) d): the internal transmittance of a path of length d in a medium.
SampledSpectrum beerLambert(const SpectrumTexture& sigma_per_m, const Vec3& p, double distance_m,
                            const SampledWavelengths& wl) {
    const SampledSpectrum sigma = sigma_per_m.evaluate(ShadingPoint{p}, wl);
    SampledSpectrum t;
    for (int i = 0; i < SampledSpectrum::N; ++i)
        t[i] = static_cast<float>(std::exp(-static_cast<double>(sigma[i]) * distance_m));
    return t;
}

// Only lane 0 carries on after dispersion: zero the others so roulette sees the live lane alone.
void keepHeroLane(SampledSpectrum& beta) {
    for (int i = 1; i < SampledSpectrum::N; ++i) beta[i] = 0.0f;
}

// With shading normals, a direction can be on one side of the shading frame and the other of the
// geometric surface. Reflection (wo, wi on the same side in the shading frame) must then also
// stay on wo's side of the geometric surface, transmission must cross it (pbrt-v3's BSDF::f
// rule): otherwise light would leak through the surface or come from below it.
bool sidesAgree(const Vec3& wo_local, const Vec3& wi_local, double wo_dot_ng, double wi_dot_ng) {
    const bool shading_reflects = wo_local.z * wi_local.z > 0;
    const bool geometric_reflects = wo_dot_ng * wi_dot_ng > 0;
    return shading_reflects == geometric_reflects;
}

// The light sampling at a vertex of `material` where the path's rule says `how`: a transmitting
// material receives light from both sides of its shading normal, so Product weighs the light's
// corners by |cos| there (LightSampling::ProductTwoSided). Opaque ones receive on the side the
// path is on, which their shading normal faces (makeVertex).
LightSampling receivingSampling(const Material& material, LightSampling how) {
    return how == LightSampling::Product && material.transmits() ? LightSampling::ProductTwoSided
                                                                 : how;
}

}  // namespace

PathTracer::PathTracer(const Scene& scene, const PathSettings& settings)
    : scene_(scene),
      settings_(settings),
      sensor_white_(constantTexture(1.0, scene.spectral().min_nm, scene.spectral().max_nm)) {
    // A sensor's own point (no bounce before it) samples lights as a camera's first vertex does
    // (before_diffuse): the rule below must agree.
    if (settings_.behind_diffuse_bounces < 1)
        throw std::logic_error("PathSettings::behind_diffuse_bounces must be at least 1");
}

LightSampling PathTracer::lightSamplingAt(int diffuse_bounces) const {
    return diffuse_bounces >= settings_.behind_diffuse_bounces ? settings_.behind_diffuse
                                                               : settings_.before_diffuse;
}

PathTracer::Vertex PathTracer::makeVertex(const SurfaceHit& hit, const Material* material,
                                          const Vec3& wo_world, double cone_width_m) const {
    Vertex v;
    v.p = hit.point;
    v.ng = hit.normal;
    v.wo_dot_ng = dot(hit.normal, wo_world);
    const Shape& shape = *scene_.shape(hit.shape_id).shape;
    // The shading normal (interpolated corner normals of a mesh, else the geometric normal), on
    // the geometric normal's side.
    const ShadingDetail detail = shape.shadingAt(hit.point, hit.prim_id, hit.b1, hit.b2);
    Vec3 n = detail.normal;
    // Opaque materials reflect on whichever side the path is; transmissive ones need to know
    // outside (+z, the geometric normal's side) from inside.
    if (!material->transmits() && v.wo_dot_ng < 0) n = -n;
    const Vec3 tangent = shape.tangentAt(hit.point, hit.prim_id);
    Vec3 s = tangent - n * dot(n, tangent);
    const double len = length(s);
    v.shading = len > 1e-9 ? Frame{s / len, cross(n, s / len), n} : Frame::fromNormal(n);
    v.material = material;
    v.at.p = hit.point;
    v.at.u = detail.u;
    v.at.v = detail.v;
    v.at.uv_width = footprintUvWidth(cone_width_m, std::abs(v.wo_dot_ng), detail.uv_per_m);
    v.wo = v.shading.toLocal(wo_world);
    return v;
}

bool PathTracer::unoccluded(Ray shadow, const Vec3& wi, const SampledWavelengths* wl,
                            SampledSpectrum* t, std::vector<PaneCrossing>* panes) const {
    ++t_rays_traced;
    logShadow(shadow);
    if (!scene_.embree().occluded(shadow)) return true;
    if (!scene_.hasPanes()) return false;
    // Through panes: find each surface in turn; a pane multiplies by its transmittance at the
    // crossing's angle and the ray goes on from just beyond it, anything else blocks.
    for (int crossing = 0; crossing <= kMaxPaneCrossings; ++crossing) {
        SurfaceHit hit;
        ++t_rays_traced;
        logClosest(shadow);
        if (!scene_.embree().intersect(shadow, &hit)) return true;
        const Material* m = scene_.shape(hit.shape_id).material;
        if (!m || !m->passesShadowRays()) return false;
        // The crossing angle of the light's true direction: the shadow ray is aimed from an offset
        // origin and is tilted by up to offset / distance, which a pane at 75 degrees would feel.
        const double cos_theta = std::abs(dot(wi, hit.normal));
        if (t && wl) *t *= m->shadowTransmittance(cos_theta, *wl);
        if (panes) panes->push_back({m, cos_theta});
        Ray next;
        next.origin = offsetRayOrigin(hit.point, hit.normal, shadow.direction);
        next.direction = shadow.direction;
        next.t_max = shadow.t_max - hit.t - 2.0 * rayOffset_m(hit.point);
        if (!(next.t_max > 0)) return true;
        shadow = next;
    }
    return false;
}

SampledSpectrum PathTracer::directLight(const Vertex& v, const SpectrumTexture* medium,
                                        const SampledWavelengths& wl, Sampler& sampler,
                                        bool skip_delta, LightSampling how) const {
    SampledSpectrum ld(0.0f);
    for (const auto& light : scene_.lights()) {
        const Sample2D u = sampler.get2D();  // drawn always: dimensions stay aligned
        if (skip_delta && light->isDelta()) continue;
        const LightSample s = light->sample(v.p, v.shading.n, wl, u.u, u.v, how);
        if (!(s.pdf > 0) || s.radiance.isZero()) continue;
        const Vec3 wi = v.shading.toLocal(s.wi);
        if (!sidesAgree(v.wo, wi, v.wo_dot_ng, dot(v.ng, s.wi))) continue;
        // A delta light needs no MIS weight, so no pdf.
        const BsdfEval bsdf = s.delta ? BsdfEval{v.material->eval(v.at, v.wo, wi, wl), 0.0}
                                      : v.material->evalAndPdf(v.at, v.wo, wi, wl);
        if (bsdf.f.isZero()) continue;
        SampledSpectrum transmittance(1.0f);
        if (!unoccluded(spawnRay(v.p, v.ng, s.wi, s.distance), s.wi, &wl, &transmittance, nullptr))
            continue;
        // A light inside the absorbing medium the vertex is in (a shadow ray that reached it
        // without crossing the medium's boundary, which blocks shadow rays).
        if (medium) {
            if (!std::isfinite(s.distance)) continue;
            transmittance *= beerLambert(*medium, v.p, s.distance, wl);
        }
        const double w = s.delta ? 1.0 : powerHeuristic(s.pdf, bsdf.pdf);
        ld += bsdf.f * s.radiance * transmittance * static_cast<float>(std::abs(wi.z) / s.pdf * w);
    }
    return ld;
}

SampledSpectrum PathTracer::trace(Ray ray, SampledSpectrum beta, int depth, const Vertex* from,
                                  double from_pdf, bool from_specular, LightSampling from_how,
                                  int diffuse_bounces, SampledWavelengths& wl, Sampler& sampler,
                                  RayCone cone) const {
    SampledSpectrum L(0.0f);
    // The last scattering vertex (the MIS partner of emitters the path hits): its position, the
    // pdf of the direction it sampled, and whether that was a delta lobe (then no MIS).
    bool have_prev = from != nullptr;
    Vec3 prev_p = from ? from->p : Vec3();
    Vec3 prev_n = from ? from->shading.n : Vec3();
    double prev_pdf = from_pdf;
    bool prev_specular = from_specular;
    LightSampling prev_how = from_how;  // the light sampling at the previous vertex
    double eta_scale = 1.0;             // product of eta'^2 over refractions, undone for roulette
    int pane_crossings = 0;
    // The absorbing medium the path travels in (set on refracting into a dielectric with
    // absorption_per_m, cleared on refracting out of it), or null.
    const SpectrumTexture* medium = from ? from->medium : nullptr;
    for (;;) {
        SurfaceHit hit;
        ++t_rays_traced;
        logClosest(ray);
        if (!scene_.embree().intersect(ray, &hit)) {
            // Domes are never light-sampled (DomeLight::pdf is 0): escaping rays count fully.
            // Environment maps are, so an escaped ray takes its MIS weight against them. A ray
            // that escapes from inside an absorbing medium (a leak in a closed mesh) is absorbed.
            if (medium) return L;
            for (const DomeLight* dome : scene_.domes()) L += beta * dome->radiance(wl);
            for (const EnvironmentLight* env : scene_.environments()) {
                const double w = have_prev && !prev_specular
                                     ? powerHeuristic(prev_pdf, env->pdf(ray.direction))
                                     : 1.0;
                L += beta * env->radiance(ray.direction, wl) * static_cast<float>(w);
            }
            return L;
        }
        const Scene::ShapeEntry& entry = scene_.shape(hit.shape_id);
        const Material* m = entry.material;
        const Vec3 wo = -ray.direction;

        // Beer-Lambert over the segment just travelled if it ran inside an absorbing dielectric,
        // whatever it ends on (the dielectric's boundary, an object or emitter inside it, a pane).
        if (medium) beta *= beerLambert(*medium, hit.point, hit.t, wl);

        if (entry.light) {
            const SampledSpectrum le = entry.light->emitted(hit.normal, wo, wl);
            if (!le.isZero()) {
                const double w =
                    have_prev && !prev_specular
                        ? powerHeuristic(prev_pdf, entry.light->pdf(prev_p, prev_n, hit.point,
                                                                    hit.normal, prev_how))
                        : 1.0;
                L += beta * le * static_cast<float>(w);
            }
        }
        if (!m) return L;

        cone = cone.after(hit.t);  // where it meets this surface, and where the next ray starts
        const Vertex vertex = makeVertex(hit, m, wo, cone.width_m);
        const LightSampling how = receivingSampling(*m, lightSamplingAt(diffuse_bounces));
        BsdfSample bs;
        double u_rr;
        if (m->passesShadowRays()) {
            // A pane: straight through is a filter, not a scattering event (see the header).
            u_rr = sampler.get1D();
            bs = m->sample(vertex.at, vertex.wo, wl, sampler.get1D(), 0.0, 0.0);
            if (!bs.valid()) return L;
            if (isTransmission(bs.flags)) {
                if (++pane_crossings > kMaxPaneCrossings) return L;
                beta *= bs.weight();
                if (beta.isZero()) return L;
                ray = spawnRay(hit.point, hit.normal, ray.direction, INFINITY);
                continue;
            }
            if (depth >= settings_.max_depth) return L;
        } else {
            if (depth >= settings_.max_depth) return L;
            if (m->flags() & kBsdfDispersive) {
                wl.terminateSecondary();
                keepHeroLane(beta);
            }
            if (m->hasNonDeltaLobe())
                L += beta * directLight(vertex, medium, wl, sampler, false, how);
            const double uc = sampler.get1D();
            const Sample2D u = sampler.get2D();
            u_rr = sampler.get1D();
            bs = m->sample(vertex.at, vertex.wo, wl, uc, u.u, u.v);
            if (!bs.valid()) return L;
        }

        const Vec3 wi_world = vertex.shading.toWorld(bs.wi);
        if (!sidesAgree(vertex.wo, bs.wi, vertex.wo_dot_ng, dot(vertex.ng, wi_world))) return L;
        beta *= bs.weight();
        if (isTransmission(bs.flags)) eta_scale *= bs.eta * bs.eta;
        if (beta.isZero()) return L;
        if (depth + 1 > settings_.roulette_depth) {
            // Russian roulette: survive with q, reweight by 1/q (unbiased). q = throughput / w
            // (w = settings_.roulette_throughput) keeps survivors at weight about w. A path is
            // only gambled with once its throughput is below w: killing one that still carries
            // most of its light (glass, mirrors, white walls) at 5% a bounce made rare dark
            // outliers, and standard errors blind to them in runs that drew none (a sensor
            // behind n = 2.4 glass read +7 of its errors in a quarter of the seeds). Deep in a
            // path (lossless_roulette_depth) a 5% gamble ends lossless enclosures, unbiased.
            const double q = beta.maxValue() * eta_scale / settings_.roulette_throughput;
            const double survive =
                q < 1.0 ? q : (depth + 1 > settings_.lossless_roulette_depth ? 0.95 : 1.0);
            if (survive < 1.0) {
                if (u_rr >= survive) return L;
                beta = beta * static_cast<float>(1.0 / survive);
            }
        }
        if (isTransmission(bs.flags) && m->absorption_per_m()) {
            // Into the dielectric (wo outside, wi inside) or out of it.
            if (vertex.wo.z > 0 && bs.wi.z < 0) medium = m->absorption_per_m();
            if (vertex.wo.z < 0 && bs.wi.z > 0) medium = nullptr;
        }
        ray = spawnRay(hit.point, hit.normal, wi_world, INFINITY);
        have_prev = true;
        prev_p = hit.point;
        prev_n = vertex.shading.n;
        prev_pdf = bs.pdf;
        prev_specular = isSpecular(bs.flags);
        prev_how = how;
        if (bs.flags & kBsdfDiffuse) ++diffuse_bounces;
        ++depth;
    }
}

double PathTracer::deltaDirectFactor(const Light& light, const Vec3& p, const Vec3& n,
                                     std::vector<PaneCrossing>* panes) const {
    Vec3 wi;
    double distance = 0;
    const double g = light.deltaFactor(p, &wi, &distance);
    const double cos_i = dot(n, wi);
    if (!(g > 0) || cos_i <= 0) return 0.0;
    // Offset like a real surface: sensors are often placed right on a wall or floor.
    std::vector<PaneCrossing> crossed;
    if (!unoccluded(spawnRay(p, n, wi, distance), wi, nullptr, nullptr, &crossed)) return 0.0;
    if (panes) panes->insert(panes->end(), crossed.begin(), crossed.end());
    return g * cos_i;  // Lambert's cosine law on the receiving plane
}

uint64_t PathTracer::raysTracedOnThisThread() { return t_rays_traced; }
void PathTracer::setRayLogForThisThread(RayLog* log) { t_ray_log = log; }

SampledSpectrum PathTracer::radiance(const Ray& ray, SampledWavelengths& wl, Sampler& sampler,
                                     const RayCone& cone) const {
    return trace(ray, SampledSpectrum(1.0f), 0, nullptr, 0.0, false, LightSampling::SolidAngle, 0,
                 wl, sampler, cone);
}
SampledSpectrum PathTracer::radiance(const Ray& ray, const SampledWavelengths& wl, Sampler& sampler,
                                     const RayCone& cone) const {
    SampledWavelengths copy = wl;
    return radiance(ray, copy, sampler, cone);
}

SampledSpectrum PathTracer::irradiance(const Vec3& p, const Vec3& n, SampledWavelengths& wl,
                                       Sampler& sampler, bool skip_delta_direct) const {
    // Virtual white Lambertian at p: Lo = int (1/pi) L cos dw = E / pi.
    // Rays leave with the usual surface offset, so a sensor lying on a wall does not hit it.
    Vertex v;
    v.p = p;
    v.ng = n;
    v.shading = Frame::fromNormal(n);
    v.material = &sensor_white_;
    v.at.p = p;
    v.wo = Vec3(0, 0, 1);
    // The sensor's own point has no bounce before it; the vertices its cosine-distributed rays
    // find are behind one diffuse bounce (the virtual white's).
    const LightSampling how = lightSamplingAt(0);
    SampledSpectrum lo = directLight(v, nullptr, wl, sampler, skip_delta_direct, how);
    const Sample2D u = sampler.get2D();
    const BsdfSample bs = sensor_white_.sample(v.at, v.wo, wl, 0.0, u.u, u.v);
    if (bs.valid()) {
        const Ray ray = spawnRay(p, n, v.shading.toWorld(bs.wi), INFINITY);
        lo += trace(ray, bs.weight(), 1, &v, bs.pdf, false, how, 1, wl, sampler);
    }
    return lo * static_cast<float>(kPi);
}
SampledSpectrum PathTracer::irradiance(const Vec3& p, const Vec3& n, const SampledWavelengths& wl,
                                       Sampler& sampler, bool skip_delta_direct) const {
    SampledWavelengths copy = wl;
    return irradiance(p, n, copy, sampler, skip_delta_direct);
}

}  // namespace candela

// Unidirectional spectral path tracer (Veach 1997; pbrt-v4's PathIntegrator) over the materials
// of materials/: next-event estimation from every light at every vertex with a non-delta lobe,
// combined with BSDF sampling by multiple importance sampling (power heuristic); delta lobes skip
// light sampling and their hits count fully; Russian roulette on the throughput (with the
// radiance scaling of refraction taken out) once it is below PathSettings::roulette_throughput,
// after a few bounces (and, deep in a path, at any throughput); a maximum number of bounces.
//
// - Refraction: paths enter and leave closed shapes through dielectric boundaries; after a
//   refraction into a dielectric with absorption_per_m the path is in that medium until it
//   refracts out, and the throughput falls by exp(-sigma_a t) (Beer-Lambert) over every segment
//   (and every shadow ray to a light inside it) meanwhile.
// - Dispersion: at a vertex whose material disperses (kBsdfDispersive) the path keeps its hero
//   wavelength alone (SampledWavelengths::terminateSecondary), before any sampling there.
// - Thin panes (thin_dielectric) neither bend nor displace rays. Shadow rays pass through them
//   weighted by the pane's transmittance at their angle and wavelengths; a BSDF-sampled path that
//   goes straight through a pane continues as if the pane were a filter (its previous vertex stays
//   the MIS partner of whatever it hits), so both strategies count the same paths once.
//   Any other material blocks shadow rays.
//
// All lanes of a path follow the same directions unless the path was made hero-only.
#pragma once

#include <vector>

#include "geometry/vec3.h"
#include "materials/diffuse.h"
#include "spectral/sampled_spectrum.h"
#include "spectral/sampled_wavelengths.h"
#include "transport/ray_cone.h"
#include "transport/sampler.h"
#include "transport/scene.h"

namespace candela {

struct PathSettings {
    int max_depth = 64;      // maximum number of scattering events
    int roulette_depth = 3;  // Russian roulette from this bounce on
    // Throughput below which roulette plays, survivors carrying about this weight. 1 would
    // gamble with every path (survivors at weight 1); 0.1 costs more rays per path and less
    // noise per ray: on the CIE 171 4 m cube (rho = 0.5) 2.5x less variance x time for sensors,
    // neutral on the Cornell camera (bench/; README Benchmarks).
    double roulette_throughput = 0.1;
    // From this bounce on, paths at or above that throughput play too, surviving with 0.95, so
    // that paths in lossless enclosures (mirror boxes, white furnaces) end before max_depth
    // without bias. Far beyond the bounces any ordinary path reaches with such a throughput.
    int lossless_roulette_depth = 32;
    // How camera and sensor samples draw their numbers (sampler.h). The path tracer itself takes
    // whatever Sampler it is given.
    SamplerKind sampler = SamplerKind::Sobol;
    // How lights are sampled at vertices behind at least behind_diffuse_bounces (>= 1) diffuse
    // bounces (geometry/shape.h; a sensor's own point counts as one, so the first vertex a
    // sensor's ray finds is one bounce in, a camera's second vertex too), and at the vertices
    // before them (the camera's and sensors' own, those one bounce in, those reached through
    // delta or glossy lobes only). Before, the light reaches the image or the sensor directly:
    // Product (the receiver's cosine and the light's d^2 / cos in the density) or solid angle,
    // whose flat integrands Sobol' points integrate fast. Two bounces in, the path's other
    // dimensions dominate the noise and the cheaper plain area samples of small lights win
    // (geometry/rectangle.cpp has the measurements). SolidAngle for both is
    // render.light_sampling "solid_angle".
    LightSampling behind_diffuse = LightSampling::Economical;
    LightSampling before_diffuse = LightSampling::Product;
    int behind_diffuse_bounces = 2;
};

// One pane a shadow ray crossed, with the cosine of the crossing.
struct PaneCrossing {
    const Material* pane;
    double cos_theta;
};

class PathTracer {
  public:
    PathTracer(const Scene& scene, const PathSettings& settings);

    // Radiance arriving at ray.origin from ray.direction, W/m2/sr/nm at the lanes of wl. wl may be
    // made hero-only by dispersion: estimate with the wl it leaves. The const overload works on a
    // copy (for callers that read lane 0 only). `cone` is the ray's footprint for texture
    // filtering (ray_cone.h): a camera pixel's spread, or a point (sensors, the default).
    SampledSpectrum radiance(const Ray& ray, SampledWavelengths& wl, Sampler& sampler,
                             const RayCone& cone = {}) const;
    SampledSpectrum radiance(const Ray& ray, const SampledWavelengths& wl, Sampler& sampler,
                             const RayCone& cone = {}) const;

    // Irradiance E = int L cos dw over the hemisphere around unit normal n at point p, W/m2/nm.
    // Computed as pi times the radiance reflected by a virtual white Lambertian (f = 1/pi) at p,
    // which is not part of the scene. With skip_delta_direct, the direct light of point, spot
    // and distant lights is left out (the sensor code adds it exactly, not by sampling).
    SampledSpectrum irradiance(const Vec3& p, const Vec3& n, SampledWavelengths& wl,
                               Sampler& sampler, bool skip_delta_direct) const;
    SampledSpectrum irradiance(const Vec3& p, const Vec3& n, const SampledWavelengths& wl,
                               Sampler& sampler, bool skip_delta_direct) const;

    // Rays (closest-hit and shadow) traced so far by the calling thread, for rays-per-second.
    static uint64_t raysTracedOnThisThread();

    // For bench/: while set on a thread, every ray that thread traces is appended to the log, so
    // the same rays can be replayed through Embree alone. Null (the default) records nothing.
    struct RayLog {
        std::vector<Ray> closest, shadow;
    };
    static void setRayLogForThisThread(RayLog* log);

    // Whether the direct light of delta lights reaches p (shadow ray) and with what factor:
    // E_direct(lambda) = factor * T(lambda) * S(lambda), S the light's spectral amount
    // (Light::deltaSpectrum) and T the product of the transmittances of the panes crossed, which
    // are appended to *panes (T = 1 if none).
    double deltaDirectFactor(const Light& light, const Vec3& p, const Vec3& n,
                             std::vector<PaneCrossing>* panes) const;

  private:
    struct Vertex {
        Vec3 p;
        Vec3 ng;  // geometric normal (offsets ray origins to the right side)
        // dot(ng, wo) in world space: which side of the geometric surface the path is on. The
        // shading frame (interpolated normals) may disagree; directions whose side of ng does
        // not match the lobe the shading frame implies carry nothing (no light leaks).
        double wo_dot_ng = 1;
        Frame shading;  // local frame of the material: z = normal as the material expects
        const Material* material;
        ShadingPoint at;
        Vec3 wo;                                  // local
        const SpectrumTexture* medium = nullptr;  // absorbing medium the vertex is in, if any
    };
    // The light sampling of a vertex behind `diffuse_bounces` diffuse bounces (PathSettings).
    LightSampling lightSamplingAt(int diffuse_bounces) const;
    // cone_width_m: the ray cone's width at the hit (0: a point), which sets at.uv_width.
    Vertex makeVertex(const SurfaceHit& hit, const Material* material, const Vec3& wo_world,
                      double cone_width_m = 0) const;
    // Direct light at a non-delta vertex, including MIS weights; `medium` (may be null) is the
    // absorbing medium the vertex is in; `how` the light sampling strategy at this vertex.
    SampledSpectrum directLight(const Vertex& v, const SpectrumTexture* medium,
                                const SampledWavelengths& wl, Sampler& sampler, bool skip_delta,
                                LightSampling how) const;
    // Shadow ray toward a light in direction wi (unit, from the unoffset point): false if
    // blocked; else *t (if non-null) is multiplied by the transmittance of the panes crossed, at
    // wi's angle, and they are appended to *panes (if non-null).
    bool unoccluded(Ray shadow, const Vec3& wi, const SampledWavelengths* wl, SampledSpectrum* t,
                    std::vector<PaneCrossing>* panes) const;
    // The loop shared by camera rays and continuations from a first vertex (`from`, or none for a
    // camera ray, which has met no diffuse bounce yet); `from_how` is the light sampling `from`
    // used (the MIS partner of a light the ray hits), `diffuse_bounces` the diffuse lobes the
    // path has left so far; `cone` is the first ray's.
    SampledSpectrum trace(Ray ray, SampledSpectrum beta, int depth, const Vertex* from,
                          double from_pdf, bool from_specular, LightSampling from_how,
                          int diffuse_bounces, SampledWavelengths& wl, Sampler& sampler,
                          RayCone cone = {}) const;

    const Scene& scene_;
    PathSettings settings_;
    DiffuseMaterial sensor_white_;  // the virtual white Lambertian of irradiance sensors
};

}  // namespace candela

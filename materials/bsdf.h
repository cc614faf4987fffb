// What a material returns to the path tracer (pbrt-v4's BSDFSample and BxDFFlags, Nori's
// contract written out). All directions are unit vectors in the local shading frame: z is the
// shading normal, x the surface's u tangent. For a material that transmits (dielectric,
// thin_dielectric) +z is the side the shape's geometric normal faces ("outside"; the exterior
// medium); for opaque materials the path tracer orients +z toward wo, so they are two-sided.
//
//   wo: toward where the light goes (the previous vertex or the camera)
//   wi: toward where the light comes from (the sampled continuation)
//   f(wo, wi, lambda): the BSDF in 1/sr (delta lobes have no finite value; see BsdfSample)
//   pdf(wo, wi): solid-angle density (1/sr) with which sample() produces wi, summed over lobes
//   sample(): wi, f, pdf and weight = f |cos theta_i| / pdf, the throughput factor. For a delta
//   lobe, f is the delta's coefficient divided by |cos theta_i| and pdf the probability of
//   choosing that lobe, so the weight formula stays the same (pbrt-v4's convention).
#pragma once

#include <cmath>

#include "geometry/vec3.h"
#include "spectral/sampled_spectrum.h"

namespace candela {

enum BsdfFlags : unsigned {
    kBsdfNone = 0,
    kBsdfReflection = 1u << 0,
    kBsdfTransmission = 1u << 1,
    kBsdfDiffuse = 1u << 2,
    kBsdfGlossy = 1u << 3,
    kBsdfSpecular = 1u << 4,  // a delta lobe: never in MIS, no light sampling
    // The sampled direction holds for the hero wavelength (lane 0) only: an index that varies with
    // lambda refracted it. The path tracer then carries lane 0 on alone.
    kBsdfDispersive = 1u << 5,
};
inline bool isSpecular(unsigned flags) { return (flags & kBsdfSpecular) != 0; }
inline bool isTransmission(unsigned flags) { return (flags & kBsdfTransmission) != 0; }

struct BsdfSample {
    Vec3 wi;            // local frame
    SampledSpectrum f;  // 1/sr (see above for delta lobes)
    double pdf = 0;     // 1/sr, or a lobe probability for delta lobes; 0 = no sample
    unsigned flags = kBsdfNone;
    // Relative index of refraction n_i / n_o across the boundary for a refraction (1 otherwise):
    // radiance is scaled by 1 / eta^2 on crossing, which f already includes.
    double eta = 1.0;

    bool valid() const { return pdf > 0; }
    // The throughput factor f |cos theta_i| / pdf.
    SampledSpectrum weight() const {
        return pdf > 0 ? f * static_cast<float>(std::abs(wi.z) / pdf) : SampledSpectrum(0.0f);
    }
};

// f and pdf of one pair of directions (Material::evalAndPdf): what a light sample's MIS needs.
struct BsdfEval {
    SampledSpectrum f;  // 1/sr
    double pdf = 0;     // 1/sr
};

// Local-frame helpers (z = normal).
inline double cosTheta(const Vec3& w) { return w.z; }
inline double absCosTheta(const Vec3& w) { return std::abs(w.z); }
inline bool sameHemisphere(const Vec3& a, const Vec3& b) { return a.z * b.z > 0; }

}  // namespace candela

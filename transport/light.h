// Light sources (SPEC.md section 3). Each holds its spectral amount per nm:
//   point, spot: intensity I0 (W/sr/nm) times an angular shape      -> E = I cos / d^2
//   distant:     irradiance E (W/m2/nm) on a plane facing the light -> E cos
//   dome:        radiance L (W/m2/sr/nm), uniform over all directions
//   area:        Lambertian radiance L (W/m2/sr/nm) leaving a shape (one or both sides)
//
// sample() is next-event estimation from a reference point p with (oriented) normal n. For delta
// lights (point, spot, distant) `radiance` is the delta's weight: I / d^2 or E, with pdf = 1, so
// in every case the direct contribution is  f * radiance * cos(theta_i) / pdf.
#pragma once

#include <limits>
#include <memory>

#include "geometry/shape.h"
#include "geometry/vec3.h"
#include "spectral/dense_spectrum.h"
#include "spectral/sampled_spectrum.h"
#include "spectral/sampled_wavelengths.h"
#include "transport/intensity_distribution.h"

namespace candela {

struct LightSample {
    Vec3 wi;  // unit direction from p toward the light
    double distance = std::numeric_limits<double>::infinity();  // to the light point, m
    SampledSpectrum radiance;                                   // see above
    double pdf = 0;  // per sr (1 for delta lights); 0 = no contribution
    bool delta = false;
};

class Light {
  public:
    virtual ~Light() = default;
    // `how`: the strategy for lights that are shapes (geometry/shape.h); pdf() of an area light
    // must be asked with the same one.
    virtual LightSample sample(const Vec3& p, const Vec3& n, const SampledWavelengths& wl,
                               double u1, double u2, LightSampling how) const = 0;
    virtual bool isDelta() const = 0;
    // For delta lights: the spectral amount S (W/sr/nm or W/m2/nm) and, for a receiver at p, the
    // factor g with E_perp(lambda) = g S(lambda) on a plane facing the light, direction wi and
    // distance. Lets sensors integrate a delta light's direct illuminance exactly.
    virtual const Spectrum* deltaSpectrum() const { return nullptr; }
    virtual double deltaFactor(const Vec3& p, Vec3* wi, double* distance) const {
        (void)p, (void)wi, (void)distance;
        return 0.0;
    }
};

class PointLight final : public Light {
  public:
    // intensity: I0 in W/sr/nm (already scaled to its amount); shape from `distribution`.
    PointLight(const Vec3& position, const Spectrum& intensity_W_sr_nm,
               std::unique_ptr<IntensityDistribution> distribution, double min_nm, double max_nm);
    LightSample sample(const Vec3& p, const Vec3& n, const SampledWavelengths& wl, double u1,
                       double u2, LightSampling how) const override;
    bool isDelta() const override { return true; }
    const Spectrum* deltaSpectrum() const override { return &intensity_W_sr_nm_spectrum_; }
    double deltaFactor(const Vec3& p, Vec3* wi, double* distance) const override;
    const Vec3& position() const { return position_; }

  private:
    Vec3 position_;
    Spectrum intensity_W_sr_nm_spectrum_;
    DenseSpectrum intensity_W_sr_nm_;
    std::unique_ptr<IntensityDistribution> distribution_;
};

class DistantLight final : public Light {
  public:
    // direction: where the light travels to; irradiance on a plane facing the light, W/m2/nm.
    DistantLight(const Vec3& direction, const Spectrum& irradiance_W_m2_nm, double min_nm,
                 double max_nm);
    LightSample sample(const Vec3& p, const Vec3& n, const SampledWavelengths& wl, double u1,
                       double u2, LightSampling how) const override;
    bool isDelta() const override { return true; }
    const Spectrum* deltaSpectrum() const override { return &irradiance_W_m2_nm_spectrum_; }
    double deltaFactor(const Vec3& p, Vec3* wi, double* distance) const override;

  private:
    Vec3 to_light_;
    Spectrum irradiance_W_m2_nm_spectrum_;
    DenseSpectrum irradiance_W_m2_nm_;
};

class DomeLight final : public Light {
  public:
    DomeLight(const Spectrum& radiance_W_m2_sr_nm, double min_nm, double max_nm);
    // A uniform dome is found by BSDF sampling alone (cosine-weighted, which is its ideal
    // importance sampling for a diffuse receiver): sample() gives nothing and pdf() is 0.
    LightSample sample(const Vec3& p, const Vec3& n, const SampledWavelengths& wl, double u1,
                       double u2, LightSampling how) const override;
    bool isDelta() const override { return false; }
    SampledSpectrum radiance(const SampledWavelengths& wl) const {
        return radiance_W_m2_sr_nm_.sample(wl);
    }
    double pdf(const Vec3& n, const Vec3& wi) const;

  private:
    DenseSpectrum radiance_W_m2_sr_nm_;
};

class AreaLight final : public Light {
  public:
    AreaLight(const Shape& shape, const Spectrum& radiance_W_m2_sr_nm, bool two_sided,
              double min_nm, double max_nm);
    LightSample sample(const Vec3& p, const Vec3& n, const SampledWavelengths& wl, double u1,
                       double u2, LightSampling how) const override;
    bool isDelta() const override { return false; }
    // Radiance leaving the surface point with geometric normal n_light toward direction w_out.
    SampledSpectrum emitted(const Vec3& n_light, const Vec3& w_out,
                            const SampledWavelengths& wl) const;
    // pdf per sr that sample(ref, ref_normal, ., ., ., how) would choose the point (p_light,
    // n_light).
    double pdf(const Vec3& ref, const Vec3& ref_normal, const Vec3& p_light, const Vec3& n_light,
               LightSampling how) const;
    const Shape& shape() const { return shape_; }

  private:
    const Shape& shape_;
    DenseSpectrum radiance_W_m2_sr_nm_;
    bool two_sided_;
    // One-sided and flat: points on or behind the plane (point, normal) get nothing from it.
    bool one_sided_plane_ = false;
    Vec3 plane_point_, plane_normal_;
};

}  // namespace candela

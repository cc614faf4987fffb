// A spectral material parameter (albedo, eta, k, absorption) as the path tracer evaluates it:
// at a surface point and the path's wavelengths. Constant spectra and image textures
// (scene_io/image_texture.h, SPEC.md section 3) implement the same interface, so every material
// parameter can be textured without touching the materials.
#pragma once

#include <memory>

#include "geometry/vec3.h"
#include "spectral/dense_spectrum.h"
#include "spectral/sampled_spectrum.h"
#include "spectral/sampled_wavelengths.h"
#include "spectral/spectrum.h"

namespace candela {

// Where a material is evaluated: world position and surface (u, v) parameters (for textures),
// and the footprint the lookup stands for.
struct ShadingPoint {
    Vec3 p;
    double u = 0, v = 0;
    // Width of the surface patch this evaluation stands for, in (u, v) units (dimensionless): the
    // ray cone's width where it meets the surface, stretched by 1 / |cos theta| and times the
    // surface's (u, v) per metre (transport/ray_cone.h). Image textures filter over it (a MIP
    // level); 0, the default, is a point: the finest level.
    double uv_width = 0;
};

class SpectrumTexture {
  public:
    virtual ~SpectrumTexture() = default;
    virtual SampledSpectrum evaluate(const ShadingPoint& at,
                                     const SampledWavelengths& wl) const = 0;
    // The same as evaluate(at, wl), without the virtual call for a spectrum that is the same
    // everywhere (the usual material parameter), for the materials' hot paths.
    SampledSpectrum valueAt(const ShadingPoint& at, const SampledWavelengths& wl) const {
        return uniform_ ? uniform_->sample(wl) : evaluate(at, wl);
    }
    // The same value at one wavelength in double precision (for closed forms and tests).
    virtual double evaluate(const ShadingPoint& at, double lambda_nm) const = 0;
    // True if the value is the same at every wavelength (an index that does not disperse).
    virtual bool isConstantInWavelength() const = 0;

  protected:
    // Set by textures whose evaluate(at, wl) is this table's sample(wl) at every point.
    const DenseSpectrum* uniform_ = nullptr;
};

// A spectrum, the same everywhere on the surface, tabulated at 1 nm for the hot loop.
class ConstantSpectrumTexture final : public SpectrumTexture {
  public:
    ConstantSpectrumTexture(const Spectrum& s, double min_nm, double max_nm,
                            bool constant_in_lambda)
        : spectrum_(s), dense_(s, min_nm, max_nm), constant_(constant_in_lambda) {
        uniform_ = &dense_;
    }
    ConstantSpectrumTexture(const ConstantSpectrumTexture&) = delete;  // uniform_ points inside
    ConstantSpectrumTexture& operator=(const ConstantSpectrumTexture&) = delete;
    SampledSpectrum evaluate(const ShadingPoint&, const SampledWavelengths& wl) const override {
        return dense_.sample(wl);
    }
    double evaluate(const ShadingPoint&, double lambda_nm) const override {
        return spectrum_(lambda_nm);
    }
    bool isConstantInWavelength() const override { return constant_; }

  private:
    Spectrum spectrum_;
    DenseSpectrum dense_;
    bool constant_;
};

using SpectrumTextureRef = std::shared_ptr<const SpectrumTexture>;

inline SpectrumTextureRef constantTexture(const Spectrum& s, double min_nm, double max_nm,
                                          bool constant_in_lambda = false) {
    return std::make_shared<ConstantSpectrumTexture>(s, min_nm, max_nm, constant_in_lambda);
}
inline SpectrumTextureRef constantTexture(double value, double min_nm, double max_nm) {
    return constantTexture(Spectrum::constant(value), min_nm, max_nm, true);
}

}  // namespace candela

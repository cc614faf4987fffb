// A scene ready to render: shapes in an Embree scene with their materials and emission, lights,
// and the spectral range the paths sample. Built by io/scene_loader from a scene file, or by
// tests directly.
#pragma once

#include <memory>
#include <optional>
#include <vector>

#include "geometry/embree_scene.h"
#include "geometry/shape.h"
#include "materials/material.h"
#include "spectral/wavelength_sampler.h"
#include "transport/environment_light.h"
#include "transport/light.h"

namespace candela {

struct SpectralSettings {
    double min_nm = 360.0;
    double max_nm = 830.0;
    int wavelengths_per_sample = 4;
};

struct Emission {
    Spectrum radiance_W_m2_sr_nm;
    bool two_sided = false;
};

class Scene {
  public:
    explicit Scene(const SpectralSettings& spectral);

    const Material* addMaterial(std::unique_ptr<Material> material);
    // Returns the shape id. The material may be null (a pure emitter that absorbs).
    unsigned addShape(std::unique_ptr<Shape> shape, const Material* material,
                      const std::optional<Emission>& emission = std::nullopt);
    void addLight(std::unique_ptr<Light> light);
    void commit();

    struct ShapeEntry {
        std::unique_ptr<Shape> shape;
        const Material* material = nullptr;
        const AreaLight* light = nullptr;
    };

    const EmbreeScene& embree() const { return embree_; }
    const ShapeEntry& shape(unsigned id) const { return shapes_[id]; }
    size_t shapeCount() const { return shapes_.size(); }
    const std::vector<std::unique_ptr<Light>>& lights() const { return lights_; }
    const std::vector<const DomeLight*>& domes() const { return domes_; }
    const std::vector<const EnvironmentLight*>& environments() const { return environments_; }
    const WavelengthSampler& wavelengthSampler() const { return sampler_; }
    // True if some shape's material lets shadow rays through (thin_dielectric panes).
    bool hasPanes() const { return has_panes_; }
    // True if some shape's material disperses (kBsdfDispersive): paths through it go on with
    // their hero wavelength alone, terminating the other lanes.
    bool terminatesLanes() const { return terminates_lanes_; }
    const SpectralSettings& spectral() const { return spectral_; }

  private:
    SpectralSettings spectral_;
    WavelengthSampler sampler_;
    EmbreeScene embree_;
    std::vector<std::unique_ptr<Material>> materials_;
    std::vector<ShapeEntry> shapes_;
    std::vector<std::unique_ptr<Light>> lights_;
    std::vector<const DomeLight*> domes_;
    std::vector<const EnvironmentLight*> environments_;
    bool has_panes_ = false;
    bool terminates_lanes_ = false;
};

}  // namespace candela

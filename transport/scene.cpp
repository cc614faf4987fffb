#include "transport/scene.h"

namespace candela {

Scene::Scene(const SpectralSettings& spectral)
    : spectral_(spectral),
      sampler_(spectral.min_nm, spectral.max_nm, spectral.wavelengths_per_sample) {}

const Material* Scene::addMaterial(std::unique_ptr<Material> material) {
    materials_.push_back(std::move(material));
    return materials_.back().get();
}

unsigned Scene::addShape(std::unique_ptr<Shape> shape, const Material* material,
                         const std::optional<Emission>& emission) {
    ShapeEntry e;
    e.material = material;
    if (material && material->passesShadowRays()) has_panes_ = true;
    if (material && (material->flags() & kBsdfDispersive)) terminates_lanes_ = true;
    if (emission) {
        auto light =
            std::make_unique<AreaLight>(*shape, emission->radiance_W_m2_sr_nm, emission->two_sided,
                                        spectral_.min_nm, spectral_.max_nm);
        e.light = light.get();
        lights_.push_back(std::move(light));
    }
    const unsigned id = embree_.add(*shape);
    e.shape = std::move(shape);
    shapes_.push_back(std::move(e));
    return id;
}

void Scene::addLight(std::unique_ptr<Light> light) {
    if (auto* dome = dynamic_cast<const DomeLight*>(light.get())) domes_.push_back(dome);
    if (auto* env = dynamic_cast<const EnvironmentLight*>(light.get()))
        environments_.push_back(env);
    lights_.push_back(std::move(light));
}

void Scene::commit() { embree_.commit(); }

}  // namespace candela

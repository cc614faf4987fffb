// The `materials` entries of a scene file (SPEC.md section 3, Materials): diffuse, conductor,
// dielectric, thin_dielectric and coated_diffuse with their keys, and `coating.thin_film`.
// Every value is checked where it is read, none is clamped; errors name the file, the key path
// and the line (InputError):
//   unknown metal or glass names (listing the known ones), roughness outside [0, 1], ior <= 0,
//   k < 0, an index formula that is negative, zero or not finite anywhere in the scene's range,
//   thin-film thickness <= 0.
// absorption_per_m needs a closed shape, and a dielectric on a closed shape needs its normals
// pointing out; the shape loader checks both (needs_closed_shape, needs_outward_normals), and
// that image textures (`"albedo": {"texture": "file.png", "encoding": "sRGB"|"linear"}`,
// scene_io/image_texture.h) sit on meshes with texture coordinates (needs_uv).
#pragma once

#include <memory>

#include "scene_io/scene_context.h"
#include "materials/material.h"

namespace candela {

struct ParsedMaterial {
    std::unique_ptr<Material> material;
    bool needs_closed_shape = false;  // it has absorption_per_m (Beer-Lambert inside)
    bool needs_outward_normals =
        false;  // a refracting boundary: inside is where normals point from
    bool needs_uv = false;  // an image texture: only on meshes with texture coordinates
};

ParsedMaterial parseMaterial(const SceneContext& ctx, const nlohmann::json& v, const JsonLoc& at,
                             double min_nm, double max_nm);

}  // namespace candela

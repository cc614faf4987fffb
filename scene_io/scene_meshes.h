// The `mesh` shape of a scene file (SPEC.md section 3, with Candela extensions):
//   {"type": "mesh", "file": "x.obj" | "x.ply" | "x.gltf" | "x.glb" | any Assimp format, ...}
//   {"type": "mesh", "positions": [x, y, z, ...], "indices": [i0, i1, i2, ...],
//    "uv": [u, v, ...] (optional, 2 per vertex), "normals": [x, y, z, ...] (optional, 3 per
//    vertex), ...}                                                  (inline form, extension)
// with an optional "transform": {"translate", "rotate_deg", "scale"} or {"matrix": [16 numbers,
// row-major, applied to column vectors]} (extension), and "material" (omitted: the file's own
// materials, scene_io/file_materials.h). Every array is checked: lengths, index range, finite
// numbers; errors name the file, the key path and the line.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "geometry/mesh_transform.h"
#include "scene_io/mesh_file.h"
#include "scene_io/scene_context.h"

namespace candela {

struct MeshShapeInput {
    std::string what;  // the resolved file path, or "inline mesh"
    MeshFile file;     // parts and the file's materials (inline: one part, no materials)
    bool from_file = false;
};

// Reads the mesh (file or inline), transform applied. `merge` joins all parts into one (when the
// scene names the material).
MeshShapeInput readMeshShape(const SceneContext& ctx, const nlohmann::json& v, const JsonLoc& at,
                             bool merge);

MeshTransform parseMeshTransform(const SceneContext& ctx, const nlohmann::json& v,
                                 const JsonLoc& at);

}  // namespace candela

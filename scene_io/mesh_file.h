// Mesh files through Assimp 5.2 (the only code that includes Assimp): Wavefront OBJ with MTL,
// PLY (ASCII and binary, pbrt's `plymesh`), glTF 2.0 (.gltf with embedded or external buffers,
// .glb) and every other format Assimp reads. Faces with more than three corners are
// triangulated; node transforms (glTF scene graphs) are baked in, then `transform` is applied.
//
// What is kept, per triangle corner: positions, the first UV set (v upward: Assimp turns glTF's
// top-left origin into the bottom-left one OBJ and pbrt use) and the file's own normals (never
// generated). Points, lines and other non-triangle primitives are dropped. The file's materials
// are read into FileMaterial (plain values, no Assimp types), for scene_io/file_materials.h.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "geometry/mesh_transform.h"
#include "geometry/shape.h"

namespace candela {

using Rgb = std::array<double, 3>;

// A material as the file states it (only what was present). Texture paths are resolved against
// the mesh file's folder. A texture embedded in the file (a .glb's images) comes as its encoded
// bytes in *_texture_data, its name then "<mesh file>[image N].<format>".
struct FileMaterial {
    std::string name;
    bool assimp_default = false;  // Assimp's stand-in for a file without materials (PLY, bare OBJ)
    bool gltf = false;            // pbrMetallicRoughness semantics; otherwise MTL / Phong semantics
    std::optional<Rgb> diffuse;   // MTL Kd
    std::string diffuse_texture;  // MTL map_Kd
    std::vector<unsigned char> diffuse_texture_data;
    std::optional<Rgb> specular;      // MTL Ks
    std::optional<Rgb> emissive;      // MTL Ke, glTF emissiveFactor
    std::optional<double> shininess;  // MTL Ns (Phong exponent)
    std::optional<double> ior;        // MTL Ni, glTF KHR_materials_ior
    std::optional<double> opacity;    // MTL d
    std::optional<int> illum;         // MTL illum
    std::optional<Rgb> base_color;    // glTF baseColorFactor (RGB; alpha ignored)
    std::string base_color_texture;   // glTF baseColorTexture
    std::vector<unsigned char> base_color_texture_data;
    std::optional<double> metallic;           // glTF metallicFactor
    std::optional<double> roughness;          // glTF roughnessFactor
    std::optional<double> transmission;       // KHR_materials_transmission
    std::optional<double> emissive_strength;  // KHR_materials_emissive_strength
    // Properties present in the file that Candela has no place for (normal maps, bump maps,
    // emissive or metallic-roughness textures, sheen, clearcoat, ...), by kind.
    std::vector<std::string> unmapped;
};

struct MeshFilePart {
    TriangleMesh mesh;
    unsigned material = 0;  // index into MeshFile::materials
};

struct MeshFile {
    std::vector<MeshFilePart> parts;  // one per file material used, in file order
    std::vector<FileMaterial> materials;
};

// InputError "<path>: ..." if the file is missing, Assimp cannot read it (malformed, truncated,
// wrong counts), or it has no triangles.
MeshFile readMeshFile(const std::string& path, const MeshTransform& transform = {});

// All parts as one mesh (for a shape whose material the scene file names).
TriangleMesh mergeParts(const MeshFile& file);

}  // namespace candela

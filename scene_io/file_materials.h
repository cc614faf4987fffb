// Materials from mesh files (MTL, glTF 2.0) mapped to Candela's, for a `mesh` shape without a
// "material" key (Candela extension). The table (also in the README):
//
//   MTL (Phong)                              Candela
//   Kd, map_Kd (x Kd)                        albedo (`rgb` uplift; texture, sRGB for 8/16-bit)
//   illum 0, 1, or Ks = 0                    diffuse
//   illum 2 with Ks > 0                      coated_diffuse: albedo Kd, ior Ni (1.5 if Ni <= 1),
//                                            roughness alpha = sqrt(2 / (Ns + 2))
//   illum 3, 5, 8 (mirror)                   conductor, F0 = Ks (below), alpha from Ns
//   illum 4, 6, 7, 9, or d < 1               dielectric, ior Ni (1.5 if Ni <= 1), alpha from Ns
//   Ke > 0                                   emission (below)
//   Ns = 0 (Assimp's "not given")            alpha = 0 (smooth)
//
//   glTF pbrMetallicRoughness                Candela
//   baseColorFactor x baseColorTexture       albedo (texture sRGB, as glTF says)
//   transmission > 0 (KHR_..._transmission)  dielectric, ior (KHR_materials_ior, default 1.5),
//                                            alpha = roughness^2
//   metallic >= 0.5                          conductor, F0 = base colour (below), alpha = r^2
//   otherwise                                coated_diffuse, albedo base colour, ior 1.5 (or
//                                            KHR_materials_ior), alpha = roughness^2
//   emissiveFactor x emissive_strength       emission (below)
//
// Conductor from a colour F0 (normal-incidence reflectance): eta = 1 and k = 2 sqrt(F0 / (1 -
// F0)) at each wavelength, F0(lambda) the `rgb` uplift of the colour (clamped to <= 0.999): the
// Fresnel equations at normal incidence, ((eta - 1)^2 + k^2) / ((eta + 1)^2 + k^2), give back
// F0 exactly; the angular shape is a conductor's, rising to 1 at grazing incidence as Schlick's.
// Emission from an RGB E (Ke, emissive): L(lambda) = m R(lambda) D65(lambda) / Y_D65, m the
// largest channel, R the reflectance uplift of E / m, Y_D65 = int D65 y-bar / int y-bar: E = (1,
// 1, 1) is D65 with the luminance of an equal-energy 1 W/m2/sr/nm (pbrt-v4's convention for RGB
// illuminants), one-sided.
// Rounded values (metallic strictly between 0 and 1, transmission < 1, tinted transmission) and
// properties without a Candela counterpart are reported through `warn`, once per kind.
#pragma once

#include <functional>
#include <optional>
#include <string>

#include "scene_io/mesh_file.h"
#include "scene_io/scene_materials.h"
#include "transport/scene.h"

namespace candela {

struct MappedMaterial {
    ParsedMaterial parsed;
    std::optional<Emission> emission;
};

// InputError "<file>: material '<name>': ..." when a value is out of range or a texture cannot
// be read.
MappedMaterial mapFileMaterial(const FileMaterial& m, const std::string& file, double min_nm,
                               double max_nm, const std::function<void(const std::string&)>& warn);

}  // namespace candela

// Lux maps: an irradiance sensor grid as a labelled false-colour picture (falsecolor.h) in lx.
// Cell (i, j) of an nu x nv grid (u fastest, SPEC.md section 5) becomes a block of pixels;
// u runs left to right and v bottom to top, so a floor grid with edge_u = +x and edge_v = -z
// reads like a plan seen from above. Blocks are at least 8 px and the picture at least 320 px
// wide where the grid allows.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "picture_io/falsecolor.h"

namespace candela {

struct GridValues {
    std::string name;
    int nu = 0, nv = 0;
    std::vector<double> values;  // nu * nv, u fastest
};

Rgb8Image renderLuxMap(const GridValues& grid, const FalseColorOptions& options);

// The grid of sensor `name` (empty: the first grid sensor) from a candela-sensors/1 document, with
// the values of `key` (e.g. "illuminance_lx"). InputError naming `source` if there is none.
GridValues gridFromSensorJson(const nlohmann::json& doc, const std::string& name,
                              const std::string& key, const std::string& source);

}  // namespace candela

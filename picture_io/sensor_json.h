// The sensor JSON document (SPEC.md section 5), "format": "candela-sensors/1": per sensor the
// values at every point in the order of `points` (grids row by row, u fastest), in W/m2 and lx
// (irradiance) or W/m2/sr and cd/m2 (radiance), standard errors of the Monte Carlo estimates,
// spectral values per bin, and for irradiance sensors the lighting summary
// (mean, min, max, uniformity Emin/Emean); and the quantities of SPEC.md section 6: scotopic,
// the five alpha-opic values and their D65-equivalent illuminances (luminances), melanopic EDI
// (EDL), photon irradiance and PPFD (radiance: photon radiance, PPF radiance, mesopic luminance),
// each with its `_stderr_` twin.
#pragma once

#include <nlohmann/json.hpp>
#include <vector>

#include "transport/sensor.h"

namespace candela {

nlohmann::json sensorsToJson(const std::vector<SensorResult>& results, int spp);
// One sensor's object (used inside candela-compare/1 runs too).
nlohmann::json sensorToJson(const SensorResult& result);

}  // namespace candela

// pbrt-v4's named spectra (src/pbrt/util/spectrum.cpp, namedSpectra) as Candela scene-file
// spectra: the CIE illuminants pbrt-v4 tabulates (stdillum-A, -D50, -D65, -F1 ... -F12) become
// Candela's own names (A, D50, D65, F1 ... F12: the same CIE tables); every other name
// (metal-<M>-eta/-k for Ag, Al, Au, Cu, CuZn, MgO, TiO2; glass-BK7, -BAF10, -FK51A, -LASF9, -F5,
// -F10, -F11; illum-acesD60) becomes {"nm": [...], "values": [...]} holding pbrt-v4's own table
// (data/pbrt/, sources in its README), interpolated linearly and zero outside as pbrt-v4 does.
#pragma once

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

namespace candela {

// nullopt for a name pbrt-v4 does not define.
std::optional<nlohmann::json> pbrtNamedSpectrum(const std::string& name);
std::vector<std::string> pbrtNamedSpectrumNames();

}  // namespace candela

#include "scene_io/pbrt_named_spectra.h"

#include <sstream>

#include "scene_io/pbrt_spectra_embedded.h"

namespace candela {

std::optional<nlohmann::json> pbrtNamedSpectrum(const std::string& name) {
    const std::string illum = "stdillum-";
    if (name.rfind(illum, 0) == 0) {
        const std::string cie = name.substr(illum.size());
        for (const char* known : {"A", "D50", "D65", "F1", "F2", "F3", "F4", "F5", "F6", "F7", "F8",
                                  "F9", "F10", "F11", "F12"})
            if (cie == known) return nlohmann::json(cie);
        return std::nullopt;
    }
    for (const auto& table : embedded::pbrtSpectraTables()) {
        if (table.name != name) continue;
        nlohmann::json nm = nlohmann::json::array(), values = nlohmann::json::array();
        std::istringstream lines{std::string(table.csv)};
        std::string line;
        while (std::getline(lines, line)) {
            if (line.empty() || line[0] == '#' || line.rfind("nm,", 0) == 0) continue;
            const size_t comma = line.find(',');
            nm.push_back(std::stod(line.substr(0, comma)));
            values.push_back(std::stod(line.substr(comma + 1)));
        }
        return nlohmann::json{{"nm", nm}, {"values", values}};
    }
    return std::nullopt;
}

std::vector<std::string> pbrtNamedSpectrumNames() {
    std::vector<std::string> names;
    for (const auto& table : embedded::pbrtSpectraTables()) names.emplace_back(table.name);
    for (const char* c : {"A", "D50", "D65", "F1", "F2", "F3", "F4", "F5", "F6", "F7", "F8", "F9",
                          "F10", "F11", "F12"})
        names.push_back(std::string("stdillum-") + c);
    return names;
}

}  // namespace candela

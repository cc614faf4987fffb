#include "picture_io/lux_map.h"

#include <algorithm>

#include "spectral/error.h"

namespace candela {

Rgb8Image renderLuxMap(const GridValues& g, const FalseColorOptions& options) {
    const int block = std::max(8, (320 + g.nu - 1) / g.nu);
    const int w = g.nu * block, h = g.nv * block;
    std::vector<float> pixels(static_cast<size_t>(w) * h);
    for (int y = 0; y < h; ++y) {
        const int j = g.nv - 1 - y / block;  // v grows upwards in the picture
        for (int x = 0; x < w; ++x)
            pixels[static_cast<size_t>(y) * w + x] =
                static_cast<float>(g.values[j * g.nu + x / block]);
    }
    return renderFalseColor(pixels, w, h, options);
}

namespace {

GridValues gridFromSensorJsonUnchecked(const nlohmann::json& doc, const std::string& name,
                                       const std::string& key, const std::string& source) {
    if (!doc.is_object() || doc.value("format", "") != "candela-sensors/1" ||
        !doc.contains("sensors"))
        throw InputError(source + ": not a candela-sensors/1 document");
    for (const auto& s : doc["sensors"]) {
        if (!s.contains("grid")) {
            if (!name.empty() && s.value("name", "") == name)
                throw InputError(source + ": sensor \"" + name +
                                 "\" is not a grid (no \"grid\" key)");
            continue;
        }
        if (!name.empty() && s.value("name", "") != name) continue;
        GridValues g;
        g.name = s.value("name", "");
        g.nu = s["grid"].value("nu", 0);
        g.nv = s["grid"].value("nv", 0);
        if (!s.contains(key))
            throw InputError(source + ": sensor \"" + g.name + "\" has no \"" + key +
                             "\" (a file from an older candela? measure or render again)");
        g.values = s[key].get<std::vector<double>>();
        if (g.nu <= 0 || g.nv <= 0 || g.values.size() != static_cast<size_t>(g.nu) * g.nv)
            throw InputError(source + ": sensor \"" + g.name + "\": " + key +
                             " does not hold nu x nv values");
        return g;
    }
    throw InputError(
        source + (name.empty() ? ": no grid sensor" : ": no grid sensor named \"" + name + "\""));
}

}  // namespace

GridValues gridFromSensorJson(const nlohmann::json& doc, const std::string& name,
                              const std::string& key, const std::string& source) {
    try {
        return gridFromSensorJsonUnchecked(doc, name, key, source);
    } catch (const nlohmann::json::exception& e) {
        // A value of the wrong type: a string where numbers belong, a grid that is not an object.
        throw InputError(source + ": not a valid candela-sensors/1 grid (" + key +
                         "): " + e.what());
    }
}

}  // namespace candela

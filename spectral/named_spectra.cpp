#include "spectral/named_spectra.h"

#include <cstdlib>

#include "spectral/cie_tables.h"
#include "spectral/daylight.h"
#include "spectral/error.h"

namespace candela {
namespace {

double parseTemperature(std::string_view text, std::string_view full) {
    std::string s(text);
    char* end = nullptr;
    const double t = std::strtod(s.c_str(), &end);
    if (s.empty() || end != s.c_str() + s.size())
        throw InputError("spectrum '" + std::string(full) + "': '" + s +
                         "' is not a temperature in K");
    if (!(t > 0))
        throw InputError("spectrum '" + std::string(full) +
                         "': temperature must be positive, got " + s + " K");
    return t;
}

}  // namespace

const std::vector<std::string>& namedSpectrumList() {
    static const std::vector<std::string> names = {"E",  "A",  "D50", "D55", "D65", "D75",
                                                   "F1", "F2", "F3",  "F4",  "F5",  "F6",
                                                   "F7", "F8", "F9",  "F10", "F11", "F12"};
    return names;
}

Spectrum namedSpectrum(std::string_view name) {
    if (name.rfind("blackbody:", 0) == 0) {
        const double t = parseTemperature(name.substr(10), name);
        try {
            return Spectrum::blackbody(t);
        } catch (const InputError& e) {  // named, as daylight's errors are
            throw InputError("spectrum '" + std::string(name) + "': " + e.what());
        }
    }
    if (name.rfind("daylight:", 0) == 0) {
        const double t = parseTemperature(name.substr(9), name);
        try {
            return daylight(t);
        } catch (const InputError& e) {
            throw InputError("spectrum '" + std::string(name) + "': " + e.what());
        }
    }
    if (name == "E") return Spectrum::constant(1.0);
    if (name == "A") return cieTableSpectrum("illuminant-a", "value");
    if (name == "D65") return cieTableSpectrum("illuminant-d65", "value");
    if (name == "D50") return daylight(daylightIlluminantCct_K(50), true);
    if (name == "D55") return daylight(daylightIlluminantCct_K(55), true);
    if (name == "D75") return daylight(daylightIlluminantCct_K(75), true);
    if (name.size() >= 2 && name[0] == 'F') {
        std::string n(name.substr(1));
        char* end = nullptr;
        long i = std::strtol(n.c_str(), &end, 10);
        if (!n.empty() && end == n.c_str() + n.size() && i >= 1 && i <= 12)
            return cieTableSpectrum("illuminant-f" + std::to_string(i), "value");
    }
    std::string list;
    for (const auto& n : namedSpectrumList()) list += n + ", ";
    throw InputError("unknown spectrum name '" + std::string(name) + "' (known: " + list +
                     "blackbody:<K>, daylight:<K>)");
}

}  // namespace candela

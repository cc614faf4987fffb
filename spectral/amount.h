// The size of a light: `{"value": v, "unit": "U"}` in the scene file (SPEC.md section 3).
//
// A light's spectrum gives its shape; the amount scales it into an absolute spectral quantity:
//  - spectral unit (.../nm): the spectrum's values are multiplied by v;
//  - radiometric unit: scaled so its integral over [min_nm, max_nm] is v;
//  - photometric unit: scaled so K_m int V s dl over 360-830 nm is v (over the part of it inside
//    [min_nm, max_nm] when the scene simulates less, so the light as simulated has that value).
// Both integrals are of the spectrum as the renderer holds it, on its 1 nm grid from min_nm
// (photometricIntegral, radiometricIntegral of photometry.h), and so must everything that
// reports them (sensors), for 1000 lm to read back as 1000 lm, whatever the spectrum's shape.
// The result is always per nm: W/nm, W/sr/nm, W/m2/nm or W/m2/sr/nm.
#pragma once

#include <string>
#include <vector>

#include "spectral/spectrum.h"

namespace candela {

enum class RadiometricQuantity { Flux, Intensity, Irradiance, Radiance };
enum class UnitKind { Spectral, Radiometric, Photometric };

struct Amount {
    double value = 0;
    std::string unit;
};

struct QuantityUnits {
    const char* spectral;     // e.g. "W/sr/nm"
    const char* radiometric;  // e.g. "W/sr"
    const char* photometric;  // e.g. "cd"
};
QuantityUnits unitsOf(RadiometricQuantity q);
const char* quantityName(RadiometricQuantity q);  // "flux", "intensity", ...

// Which kind `unit` is for quantity q; InputError listing the accepted units otherwise.
UnitKind unitKind(RadiometricQuantity q, const std::string& unit);

// The spectrum scaled to the amount; InputError if the value is negative or not finite, the unit
// is wrong for q, or the shape has zero radiometric/photometric content to scale.
Spectrum scaleToAmount(const Spectrum& shape, RadiometricQuantity q, const Amount& amount,
                       double min_nm, double max_nm);

// The factor scaleToAmount applies (so callers can rescale other representations alike).
double amountScaleFactor(const Spectrum& shape, RadiometricQuantity q, const Amount& amount,
                         double min_nm, double max_nm);

}  // namespace candela

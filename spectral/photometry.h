// Photometry: radiometric spectral quantities to photometric ones,
//   P_v = K_m * integral over 360-830 nm of V(l) P_e,l(l) dl,   K_m = 683.002 lm/W,
// with V = CIE 1931 y-bar (CIE 15:2004; SPEC.md section 1). Two rules: the CIE 15 summation for
// reports of a spectrum (photometricIntegral(s), luminousEfficacy_lm_W), and the integral of the
// spectrum as the renderer holds it for lights and what sensors read (the ranged functions and
// the one-per-quantity helpers, whose names make the unit of every call site explicit).
#pragma once

#include "spectral/constants.h"
#include "spectral/spectrum.h"

namespace candela {

// The photometric integral K_m * int V(l) s(l) dl over 360-830 nm. s per nm -> result in the
// photometric unit matching s (W/nm -> lm, W/sr/nm -> cd, W/m2/nm -> lx, W/m2/sr/nm -> cd/m2).
double photometricIntegral(const Spectrum& spectral_quantity_per_nm);
// The photometric value of a light in a scene that simulates [min_nm, max_nm], as simulated:
// V and s as the renderer holds them, linear on the 1 nm grid from min_nm, integrated exactly
// (integrate.h, integrateProductOnGrid). What lights' amounts are scaled by and sensors report
// for delta lights. Within a few 1e-5 of the above for smooth spectra over 360-830 nm (4e-5 for
// the 5 nm D65 table); for a spectrum with a step, the summation above is off by up to half its
// interval times the step.
double photometricIntegral(const Spectrum& spectral_quantity_per_nm, double min_nm, double max_nm);
// The radiometric total over [min_nm, max_nm] as simulated (the trapezoid rule on that grid).
double radiometricIntegral(const Spectrum& spectral_quantity_per_nm, double min_nm, double max_nm);

// The photometric value of a light's spectral amount as a scene of the default range (360-830
// nm) simulates it: what its amount was scaled by and what sensors read back.
inline double lumensFromSpectralFlux(const Spectrum& flux_W_nm) {
    return photometricIntegral(flux_W_nm, kVisibleMin_nm, kVisibleMax_nm);
}
inline double candelasFromSpectralIntensity(const Spectrum& intensity_W_sr_nm) {
    return photometricIntegral(intensity_W_sr_nm, kVisibleMin_nm, kVisibleMax_nm);
}
inline double luxFromSpectralIrradiance(const Spectrum& irradiance_W_m2_nm) {
    return photometricIntegral(irradiance_W_m2_nm, kVisibleMin_nm, kVisibleMax_nm);
}
inline double nitsFromSpectralRadiance(const Spectrum& radiance_W_m2_sr_nm) {
    return photometricIntegral(radiance_W_m2_sr_nm, kVisibleMin_nm, kVisibleMax_nm);
}

// Luminous efficacy of radiation, lm/W: K_m int V s dl (360-830 nm) / int s dl over
// [min_nm, max_nm], both by the CIE summation (integrate.h). SPEC.md's `candela spectrum` uses
// 360-830 for both.
double luminousEfficacy_lm_W(const Spectrum& s, double min_nm = 360.0, double max_nm = 830.0);

// Monochromatic: K_m V(lambda) lm per W at one wavelength (683.002 at 555 nm).
double monochromaticEfficacy_lm_W(double lambda_nm);

}  // namespace candela

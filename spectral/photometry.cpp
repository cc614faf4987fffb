#include "spectral/photometry.h"

#include <algorithm>

#include "spectral/constants.h"
#include "spectral/integrate.h"
#include "spectral/observer.h"

namespace candela {

double photometricIntegral(const Spectrum& s) {
    return kLuminousEfficacyMax_lm_W * integrateVisibleProduct(cie1931().y, s);
}

double photometricIntegral(const Spectrum& s, double min_nm, double max_nm) {
    // V is zero outside 360-830 nm on the grid too (but for the 1 nm ramps at its ends, as
    // the renderer's table has them).
    return kLuminousEfficacyMax_lm_W *
           integrateProductOnGrid(cie1931().y, s, min_nm, min_nm, max_nm);
}

double radiometricIntegral(const Spectrum& s, double min_nm, double max_nm) {
    return integrateOnGrid(s, min_nm, min_nm, max_nm);
}

double luminousEfficacy_lm_W(const Spectrum& s, double min_nm, double max_nm) {
    // The same summation interval as the photometric integral, so lm/W is a ratio of like sums.
    const double radiant = integrate(s, min_nm, max_nm, colorimetricStep_nm(s));
    return radiant > 0 ? photometricIntegral(s) / radiant : 0.0;
}

double monochromaticEfficacy_lm_W(double lambda_nm) {
    return kLuminousEfficacyMax_lm_W * photopicEfficiency(lambda_nm);
}

}  // namespace candela

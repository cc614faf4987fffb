// CIEDE2000's own properties. The 34 published test pairs of G. Sharma, W. Wu, E. N. Dalal, "The
// CIEDE2000 color-difference formula: implementation notes, supplementary test data, and
// mathematical observations", Color Research and Application 30(1):21-30 (2005), Table 1, are
// checked once, by the validation list (validation/cases_colorimetry.cpp), which
// tests/validation and `candela validate` run.
#include <catch2/catch.hpp>

#include "spectral/ciede2000.h"

using namespace candela;

TEST_CASE("CIEDE2000 is 0 for identical colours and scales with kL for pure lightness",
          "[analytic]") {
    const Lab c{50, 10, -20};
    CHECK(ciede2000(c, c) == 0.0);
    // With L'mean = 50, S_L = 1 (Sharma eq. 18), so a pure lightness step of 2 gives 2 / kL.
    CHECK(ciede2000({49, 0, 0}, {51, 0, 0}) == Approx(2.0).epsilon(1e-12));
    CHECK(ciede2000({49, 0, 0}, {51, 0, 0}, 2.0) == Approx(1.0).epsilon(1e-12));
    CHECK(deltaE76({0, 3, 0}, {0, 0, 4}) == Approx(5.0));
}

// Bad spectrum input is an InputError whose message names the problem (STYLE.md "Bad input").
#include <catch2/catch.hpp>

#include "spectral/csv_table.h"
#include "spectral/error.h"
#include "spectral/named_spectra.h"
#include "spectral/spectrum.h"

using namespace candela;
using Catch::Matchers::Contains;

namespace {
Spectrum fromCsv(const std::string& text, const std::string& file) {
    const CsvTable t = parseCsv(text, file);
    return Spectrum::piecewiseLinear(t.columns[0], t.columns[1], file);
}
}  // namespace

TEST_CASE("a spectrum CSV with decreasing wavelengths is rejected, naming the file", "[io]") {
    const std::string text = "# nm, value\n400, 0.1\n500, 0.2\n450, 0.3\n";
    CHECK_THROWS_AS(fromCsv(text, "lamp.csv"), InputError);
    CHECK_THROWS_WITH(fromCsv(text, "lamp.csv"),
                      Contains("lamp.csv") && Contains("strictly increase") && Contains("450"));
    // A repeated wavelength is not increasing either.
    CHECK_THROWS_WITH(fromCsv("400,1\n400,2\n", "dup.csv"), Contains("strictly increase"));
}

TEST_CASE("a malformed CSV number is rejected with file and line", "[io]") {
    CHECK_THROWS_AS(fromCsv("400, 0.1\n500, abc\n", "bad.csv"), InputError);
    CHECK_THROWS_WITH(fromCsv("400, 0.1\n500, abc\n", "bad.csv"), Contains("bad.csv:2:"));
}

TEST_CASE("a negative or zero temperature is rejected", "[io]") {
    CHECK_THROWS_AS(namedSpectrum("blackbody:-5"), InputError);
    CHECK_THROWS_WITH(namedSpectrum("blackbody:-5"),
                      Contains("blackbody:-5") && Contains("positive"));
    CHECK_THROWS_WITH(namedSpectrum("blackbody:0"), Contains("positive"));
    CHECK_THROWS_WITH(Spectrum::blackbody(-5.0), Contains("positive"));
    CHECK_THROWS_WITH(namedSpectrum("blackbody:hot"), Contains("not a temperature"));
    // CIE daylight exists only for 4000-25000 K (CIE 15:2004 section 3.1).
    CHECK_THROWS_WITH(namedSpectrum("daylight:3000"), Contains("4000-25000 K"));
}

TEST_CASE("an unknown spectrum name is rejected, listing the known ones", "[io]") {
    CHECK_THROWS_AS(namedSpectrum("nonsense"), InputError);
    CHECK_THROWS_WITH(namedSpectrum("nonsense"),
                      Contains("unknown spectrum name 'nonsense'") && Contains("D65"));
    CHECK_THROWS_WITH(namedSpectrum("F13"), Contains("unknown spectrum name 'F13'"));
}

TEST_CASE("a first CSV line that starts with a number is data and never a header", "[io]") {
    // "400;1" once passed for a header of one column, and the error came a line later as
    // "expected 1 fields, found 2".
    CHECK_THROWS_WITH(
        parseCsv("400;1\n500;2\n", "semi.csv"),
        Contains("semi.csv:1") && Contains("not a number in '400;1'") && Contains("semicolons"));
    CHECK_THROWS_WITH(parseCsv("400, x\n500, 2\n", "half.csv"),
                      Contains("half.csv:1") && Contains("not a number in '400, x'"));
    CHECK_THROWS_WITH(parseCsv("-.5 a\n", "neg.csv"), Contains("neg.csv:1"));
    // Names are a header, digits inside them or not (LED data sheets: "nm, 3000K").
    const CsvTable led = parseCsv("nm, 3000K\n400, 1\n500, 2\n", "led.csv");
    REQUIRE(led.column_names.size() == 2);
    CHECK(led.column_names[1] == "3000K");
    const CsvTable named = parseCsv("wavelength_nm, value\n400, 1\n500, 2\n", "named.csv");
    REQUIRE(named.column_names.size() == 2);
    CHECK(named.column_names[1] == "value");
    CHECK(named.columns[1] == std::vector<double>{1, 2});
}

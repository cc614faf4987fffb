// A spectrum named on the command line (`candela spectrum SPEC`, `candela compare --spectra`):
// a name of named_spectra.h (E, A, D65, F11, blackbody:3000, daylight:5000, ...), a positive
// number (a constant spectrum, as in a scene file: the shape of E) or the path of a two-column
// CSV file (nm, value; `#` comments). InputError naming the file and line otherwise.
#pragma once

#include <string>

#include "spectral/spectrum.h"

namespace candela {

Spectrum spectrumFromArgument(const std::string& spec);

}  // namespace candela

// The pbrt-v4 named spectra of data/pbrt/ (metal-*-eta/k, glass-*, illum-acesD60), compiled into
// the binary by cmake/embed_csv.cmake; names are file names without extension.
#pragma once

#include "spectral/cie_tables_embedded.h"

namespace candela::embedded {

const std::vector<EmbeddedTable>& pbrtSpectraTables();

}  // namespace candela::embedded

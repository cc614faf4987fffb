#include "spectral/csv_spectrum.h"

#include <cmath>
#include <fstream>
#include <sstream>

#include "spectral/csv_table.h"
#include "spectral/error.h"
#include "spectral/input_file.h"

namespace candela {

Spectrum spectrumFromCsvFile(const std::string& path, bool reject_negative) {
    requireInputFile(path, "spectrum file");
    std::ifstream in(path);
    if (!in) throw InputError(path + ": cannot open spectrum file");
    std::stringstream text;
    text << in.rdbuf();
    const CsvTable t = parseCsv(text.str(), path);
    if (t.columns.size() != 2)
        throw InputError(path + ": expected two columns (nm, value), found " +
                         std::to_string(t.columns.size()));
    const auto& nm = t.columns[0];
    const auto& value = t.columns[1];
    if (nm.size() < 2) throw InputError(path + ": needs at least two rows (nm, value)");
    for (size_t i = 0; i < nm.size(); ++i) {
        const std::string where = path + ":" + std::to_string(t.row_line[i]) + ": ";
        // Named by its line here (the table's own check knows only an index).
        if (!std::isfinite(nm[i]) || !std::isfinite(value[i]))
            throw InputError(where + "a value that is not a finite number");
        if (i > 0 && !(nm[i] > nm[i - 1])) {
            std::ostringstream s;
            s << where << "wavelengths must strictly increase, but " << nm[i] << " nm follows "
              << nm[i - 1] << " nm";
            throw InputError(s.str());
        }
        if (reject_negative && value[i] < 0) {
            std::ostringstream s;
            s << where << "negative spectral power " << value[i] << " at " << nm[i] << " nm";
            throw InputError(s.str());
        }
    }
    return Spectrum::piecewiseLinear(nm, value, path);
}

}  // namespace candela

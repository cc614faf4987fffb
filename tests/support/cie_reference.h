// Reference readings of the CIE tables of data/cie/ for tests, independent of the product's
// spectral/ code: a plain CSV parser, linear interpolation between rows (0 outside them, as the
// tables' own interpolation) and the trapezoid sum. Tests compute their expected values with
// these and compare them with what the product reports.
#pragma once

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace candela::test {

// Column `column` of data/cie/<file> (# comments, a header line "nm,..."), as a function of nm.
inline std::function<double(double)> cieColumn(const std::string& file, const std::string& column) {
    const std::filesystem::path path =
        std::filesystem::path(CANDELA_SOURCE_DIR) / "data" / "cie" / file;
    std::ifstream in(path);
    if (!in) throw std::runtime_error("cannot open " + path.string());
    std::vector<double> nm, value;
    size_t index = 0;
    bool have_header = false;
    for (std::string line; std::getline(in, line);) {
        if (line.empty() || line[0] == '#') continue;
        std::vector<std::string> cells;
        std::stringstream ss(line);
        for (std::string c; std::getline(ss, c, ',');) cells.push_back(c);
        if (cells[0] == "nm") {
            index =
                static_cast<size_t>(std::find(cells.begin(), cells.end(), column) - cells.begin());
            if (index >= cells.size())
                throw std::runtime_error(path.string() + ": no column " + column);
            have_header = true;
            continue;
        }
        if (!have_header) throw std::runtime_error(path.string() + ": no header row");
        nm.push_back(std::stod(cells[0]));
        value.push_back(std::stod(cells.at(index)));
    }
    if (nm.size() < 2) throw std::runtime_error(path.string() + ": fewer than two rows");
    return [nm, value](double l) {
        if (l < nm.front() || l > nm.back()) return 0.0;
        const size_t k = std::min<size_t>(
            std::upper_bound(nm.begin(), nm.end(), l) - nm.begin() - 1, nm.size() - 2);
        const double t = (l - nm[k]) / (nm[k + 1] - nm[k]);
        return value[k] * (1 - t) + value[k + 1] * t;
    };
}

// Trapezoid sum of f over [lo, hi] (nm) at step h (half weight at the two ends): the CIE 15
// summation.
inline double trapezoid(const std::function<double(double)>& f, double lo, double hi, double h) {
    const int n = static_cast<int>(std::lround((hi - lo) / h));
    double sum = 0;
    for (int k = 0; k <= n; ++k) sum += (k == 0 || k == n ? 0.5 : 1.0) * f(lo + k * h);
    return sum * h;
}

// The integral over [lo, hi] (nm, whole nanometres) of f g as the renderer holds spectra: each
// the straight line between its values at lo, lo + 1, ..., so on every 1 nm cell the product
// of two linear functions, integrated exactly: (2 f0 g0 + f0 g1 + f1 g0 + 2 f1 g1) / 6.
inline double gridProduct(const std::function<double(double)>& f,
                          const std::function<double(double)>& g, double lo, double hi) {
    const int n = static_cast<int>(std::lround(hi - lo));
    double sum = 0;
    for (int k = 0; k < n; ++k) {
        const double f0 = f(lo + k), f1 = f(lo + k + 1), g0 = g(lo + k), g1 = g(lo + k + 1);
        sum += (2 * f0 * g0 + f0 * g1 + f1 * g0 + 2 * f1 * g1) / 6;
    }
    return sum;
}

}  // namespace candela::test

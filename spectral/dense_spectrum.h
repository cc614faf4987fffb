// A spectrum tabulated at 1 nm over [min_nm, max_nm] for the hot loop: evaluating it at the
// wavelengths of a path is one multiply-add per lane, no virtual call. Linear interpolation at
// 1 nm reproduces piecewise-linear tables with knots on whole nanometres exactly, and smooth
// spectra (blackbody, daylight) to better than 1e-5 relative.
#pragma once

#include <algorithm>
#include <vector>

#include "spectral/sampled_spectrum.h"
#include "spectral/sampled_wavelengths.h"
#include "spectral/spectrum.h"

namespace candela {

class DenseSpectrum {
  public:
    DenseSpectrum() = default;
    DenseSpectrum(const Spectrum& s, double min_nm, double max_nm) : min_nm_(min_nm) {
        const int n = static_cast<int>(max_nm - min_nm) + 2;
        values_.resize(n);
        for (int i = 0; i < n; ++i) values_[i] = static_cast<float>(s(min_nm + i));
    }

    float operator()(double lambda_nm) const { return at(position(lambda_nm)); }

    // Where lambda_nm falls in the table: the cell and the fraction within it. The same for every
    // table built over the same [min_nm, max_nm], so several tables read at one wavelength (the
    // estimator's weightings) find it once.
    struct Position {
        int cell = -1;  // < 0: outside the table (the value is 0)
        float t = 0;
    };
    Position position(double lambda_nm) const {
        if (values_.empty()) return {};
        const double x = lambda_nm - min_nm_;
        if (x < 0 || x > values_.size() - 1) return {};
        const int i = std::min(static_cast<int>(x), static_cast<int>(values_.size()) - 2);
        return {i, static_cast<float>(x - i)};
    }
    float at(Position p) const {
        if (p.cell < 0) return 0.0f;
        const int i = p.cell;
        return values_[i] + p.t * (values_[i + 1] - values_[i]);
    }

    SampledSpectrum sample(const SampledWavelengths& wl) const {
        SampledSpectrum r;
        for (int i = 0; i < SampledWavelengths::N; ++i) r[i] = (*this)(wl.lambda_nm(i));
        return r;
    }

  private:
    double min_nm_ = 0;
    std::vector<float> values_;
};

}  // namespace candela

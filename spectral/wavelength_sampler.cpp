#include "spectral/wavelength_sampler.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "spectral/error.h"

namespace candela {

namespace {
constexpr double kUniformShare = 0.75;  // of the mixture pdf (see the header)
}  // namespace

WavelengthSampler::WavelengthSampler(double min_nm, double max_nm, int active_lanes)
    : min_nm_(min_nm), max_nm_(max_nm), active_lanes_(active_lanes) {
    if (!(min_nm > 0) || !(max_nm > min_nm))
        throw InputError("wavelength range must satisfy 0 < min_nm < max_nm, got [" +
                         std::to_string(min_nm) + ", " + std::to_string(max_nm) + "]");
    if (active_lanes < 1 || active_lanes > SampledWavelengths::N)
        throw InputError("wavelengths per sample must be in [1, " +
                         std::to_string(SampledWavelengths::N) + "], got " +
                         std::to_string(active_lanes));
    // Piecewise-constant density on cells of at most 0.5 nm: fine enough that the visible
    // importance shape is followed closely, cheap to invert by binary search.
    const int cells = std::max(1, static_cast<int>(std::ceil((max_nm - min_nm) / 0.5)));
    step_nm_ = (max_nm - min_nm) / cells;
    std::vector<double> visible(cells);
    double visible_sum = 0;
    for (int i = 0; i < cells; ++i) {
        const double l = min_nm + (i + 0.5) * step_nm_;
        const double c = std::cosh(0.0072 * (l - 538.0));
        visible[i] = 1.0 / (c * c);
        visible_sum += visible[i] * step_nm_;
    }
    const double uniform = 1.0 / (max_nm - min_nm);
    pdf_.resize(cells);
    cdf_.resize(cells + 1);
    cdf_[0] = 0;
    for (int i = 0; i < cells; ++i) {
        pdf_[i] = kUniformShare * uniform + (1 - kUniformShare) * visible[i] / visible_sum;
        cdf_[i + 1] = cdf_[i] + pdf_[i] * step_nm_;
    }
    for (double& c : cdf_) c /= cdf_.back();  // remove rounding
    // Each cell's share of the CDF is at least kUniformShare / cells = 0.75 / cells, more than
    // 1 / (2 cells): so with 2 cells guide entries no guide interval spans two cell boundaries
    // and sample() steps at most one cell from its guide.
    guide_.resize(2 * cells);
    int cell = 0;
    for (size_t k = 0; k < guide_.size(); ++k) {
        const double u = static_cast<double>(k) / guide_.size();
        while (cell < cells - 1 && cdf_[cell + 1] <= u) ++cell;
        guide_[k] = cell;
    }
}

SampledWavelengths WavelengthSampler::sample(double u, double lane_step) const {
    SampledWavelengths w;
    w.active_ = active_lanes_;
    const double step = lane_step > 0 ? lane_step : 1.0 / active_lanes_;
    for (int i = 0; i < SampledWavelengths::N; ++i) {
        double ui = u + i * step;
        ui -= std::floor(ui);
        // A u within about 2^-54 below 0 rounds to 1 here: keep ui in [0, 1), where the single
        // step below cannot pass the last cell.
        ui = std::min(ui, std::nextafter(1.0, 0.0));
        size_t cell = guide_[std::min(static_cast<size_t>(ui * guide_.size()), guide_.size() - 1)];
        // Every cell holds more than 1 / guide_.size() of the CDF (see the constructor), so one
        // guide interval contains at most one cell boundary: one step, taken without a branch
        // (which, taken half the time at random, mispredicted half the time).
        cell += cdf_[cell + 1] <= ui;
        const double within = (ui - cdf_[cell]) / (cdf_[cell + 1] - cdf_[cell]);
        w.lambda_nm_[i] = std::clamp(min_nm_ + (cell + within) * step_nm_, min_nm_, max_nm_);
        w.pdf_[i] = i < active_lanes_ ? static_cast<float>(pdf_[cell]) : 0.0f;
    }
    return w;
}

double WavelengthSampler::pdf_per_nm(double lambda_nm) const {
    if (lambda_nm < min_nm_ || lambda_nm > max_nm_) return 0.0;
    size_t cell =
        std::min<size_t>(static_cast<size_t>((lambda_nm - min_nm_) / step_nm_), pdf_.size() - 1);
    return pdf_[cell];
}

}  // namespace candela

#include "spectral/spectrum.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "spectral/constants.h"
#include "spectral/error.h"

namespace candela {
namespace {

class ConstantFunction final : public SpectrumFunction {
  public:
    explicit ConstantFunction(double v) : v_(v) {}
    double value(double) const override { return v_; }
    double maxValue(double, double) const override { return v_; }
    double minValue(double, double) const override { return v_; }

  private:
    double v_;
};

class PiecewiseLinearFunction final : public SpectrumFunction {
  public:
    PiecewiseLinearFunction(std::vector<double> nm, std::vector<double> v, bool clamp)
        : nm_(std::move(nm)), v_(std::move(v)), clamp_(clamp) {}
    double value(double lambda_nm) const override {
        if (lambda_nm < nm_.front()) return clamp_ ? v_.front() : 0.0;
        if (lambda_nm > nm_.back()) return clamp_ ? v_.back() : 0.0;
        auto it = std::upper_bound(nm_.begin(), nm_.end(), lambda_nm);
        if (it == nm_.end()) return v_.back();
        size_t i = static_cast<size_t>(it - nm_.begin()) - 1;
        double t = (lambda_nm - nm_[i]) / (nm_[i + 1] - nm_[i]);
        return v_[i] + t * (v_[i + 1] - v_[i]);
    }
    double maxValue(double lo, double hi) const override { return extreme(lo, hi, true); }
    double dataInterval_nm() const override {
        double d = nm_.back() - nm_.front();
        for (size_t i = 1; i < nm_.size(); ++i) d = std::min(d, nm_[i] - nm_[i - 1]);
        return d;
    }
    double minValue(double lo, double hi) const override { return extreme(lo, hi, false); }

  private:
    // Extremes of a piecewise-linear function lie at knots or at the interval ends.
    double extreme(double lo, double hi, bool want_max) const {
        double best = value(lo);
        auto consider = [&](double x) { best = want_max ? std::max(best, x) : std::min(best, x); };
        consider(value(hi));
        for (size_t i = 0; i < nm_.size(); ++i)
            if (nm_[i] >= lo && nm_[i] <= hi) consider(v_[i]);
        return best;
    }
    std::vector<double> nm_, v_;
    bool clamp_;
};

class BlackbodyFunction final : public SpectrumFunction {
  public:
    explicit BlackbodyFunction(double t) : t_(t) {}
    double value(double lambda_nm) const override { return planck_W_m2_sr_nm(lambda_nm, t_); }

  private:
    double t_;
};

class ScaledFunction final : public SpectrumFunction {
  public:
    ScaledFunction(Spectrum s, double k) : s_(std::move(s)), k_(k) {}
    double value(double lambda_nm) const override { return k_ * s_(lambda_nm); }
    double dataInterval_nm() const override { return s_.dataInterval_nm(); }
    double maxValue(double lo, double hi) const override {
        return k_ >= 0 ? k_ * s_.maxValue(lo, hi) : k_ * s_.minValue(lo, hi);
    }
    double minValue(double lo, double hi) const override {
        return k_ >= 0 ? k_ * s_.minValue(lo, hi) : k_ * s_.maxValue(lo, hi);
    }

  private:
    Spectrum s_;
    double k_;
};

class ProductFunction final : public SpectrumFunction {
  public:
    ProductFunction(Spectrum a, Spectrum b) : a_(std::move(a)), b_(std::move(b)) {}
    double value(double lambda_nm) const override { return a_(lambda_nm) * b_(lambda_nm); }
    double dataInterval_nm() const override {
        const double a = a_.dataInterval_nm(), b = b_.dataInterval_nm();
        return a == 0 ? b : (b == 0 ? a : std::min(a, b));
    }

  private:
    Spectrum a_, b_;
};

void validateTable(const std::vector<double>& nm, const std::vector<double>& values,
                   const std::string& what) {
    if (nm.size() != values.size())
        throw InputError(what + ": " + std::to_string(nm.size()) + " wavelengths but " +
                         std::to_string(values.size()) + " values");
    if (nm.size() < 2) throw InputError(what + ": needs at least two wavelengths");
    for (size_t i = 0; i < nm.size(); ++i) {
        if (!std::isfinite(nm[i]) || !std::isfinite(values[i]))
            throw InputError(what + ": non-finite entry at index " + std::to_string(i));
        if (nm[i] <= 0)
            throw InputError(what + ": wavelength " + std::to_string(nm[i]) +
                             " nm is not positive");
        if (i > 0 && nm[i] <= nm[i - 1])
            throw InputError(what + ": wavelengths must strictly increase, but " +
                             std::to_string(nm[i]) + " nm follows " + std::to_string(nm[i - 1]) +
                             " nm");
    }
}

}  // namespace

double SpectrumFunction::maxValue(double min_nm, double max_nm) const {
    // Generic bound: dense scan at 0.5 nm (exact for smooth spectra to well under 1e-4 relative).
    double best = -std::numeric_limits<double>::infinity();
    for (double l = min_nm; l <= max_nm + 1e-9; l += 0.5) best = std::max(best, value(l));
    return best;
}

double SpectrumFunction::minValue(double min_nm, double max_nm) const {
    double best = std::numeric_limits<double>::infinity();
    for (double l = min_nm; l <= max_nm + 1e-9; l += 0.5) best = std::min(best, value(l));
    return best;
}

Spectrum::Spectrum() : function_(std::make_shared<ConstantFunction>(0.0)) {}
Spectrum::Spectrum(std::shared_ptr<const SpectrumFunction> function)
    : function_(std::move(function)) {}

Spectrum Spectrum::scaled(double factor) const {
    return Spectrum(std::make_shared<ScaledFunction>(*this, factor));
}

Spectrum Spectrum::times(const Spectrum& other) const {
    return Spectrum(std::make_shared<ProductFunction>(*this, other));
}

Spectrum Spectrum::constant(double value) {
    if (!std::isfinite(value)) throw InputError("constant spectrum: value is not finite");
    return Spectrum(std::make_shared<ConstantFunction>(value));
}

Spectrum Spectrum::piecewiseLinear(std::vector<double> nm, std::vector<double> values,
                                   const std::string& what) {
    validateTable(nm, values, what);
    return Spectrum(
        std::make_shared<PiecewiseLinearFunction>(std::move(nm), std::move(values), false));
}

Spectrum Spectrum::piecewiseLinearClamped(std::vector<double> nm, std::vector<double> values,
                                          const std::string& what) {
    validateTable(nm, values, what);
    return Spectrum(
        std::make_shared<PiecewiseLinearFunction>(std::move(nm), std::move(values), true));
}

Spectrum Spectrum::blackbody(double temperature_K) {
    if (!(temperature_K > 0) || !std::isfinite(temperature_K))
        throw InputError("blackbody temperature must be positive and finite, got " +
                         std::to_string(temperature_K) + " K");
    return Spectrum(std::make_shared<BlackbodyFunction>(temperature_K));
}

double planck_W_m2_sr_nm(double lambda_nm, double temperature_K) {
    if (lambda_nm <= 0 || temperature_K <= 0) return 0.0;
    const double lambda_m = lambda_nm * 1e-9;
    const double x = kPlanck_J_s * kSpeedOfLight_m_s / (lambda_m * kBoltzmann_J_K * temperature_K);
    const double per_m = 2.0 * kPlanck_J_s * kSpeedOfLight_m_s * kSpeedOfLight_m_s /
                         std::pow(lambda_m, 5) / std::expm1(x);  // W/m2/sr per metre
    return per_m * 1e-9;                                         // W/m2/sr per nm
}

}  // namespace candela

#include "transport/spectral_estimator.h"

#include <algorithm>
#include <cmath>
#include <functional>

#include "spectral/constants.h"
#include "spectral/error.h"
#include "spectral/human_response.h"
#include "spectral/integrate.h"
#include "spectral/observer.h"

namespace candela {

SpectralBinning::SpectralBinning(double min_nm, double max_nm, double bin_nm) : min_nm_(min_nm) {
    if (!(bin_nm > 0)) throw InputError("spectral_bin_nm must be positive");
    // In double first: a bin count beyond an int wrapped around (the loader refuses such bins).
    const double count = std::round((max_nm - min_nm) / bin_nm);
    if (!(count < 1e9)) throw InputError("spectral_bin_nm gives too many bins");
    count_ = std::max(1, static_cast<int>(count));
    width_nm_ = (max_nm - min_nm) / count_;
}

int SpectralBinning::binOf(double lambda_nm) const {
    return std::clamp(static_cast<int>((lambda_nm - min_nm_) / width_nm_), 0, count_ - 1);
}

SpectralEstimator::SpectralEstimator(double min_nm, double max_nm, double bin_nm)
    : binning_(min_nm, max_nm, bin_nm),
      xbar_(cie1931().x, min_nm, max_nm),
      ybar_(cie1931().y, min_nm, max_nm),
      zbar_(cie1931().z, min_nm, max_nm),
      inv_ybar_integral_(1.0 / cie1931().y_integral_nm),
      scotopic_(scotopicEfficiency().scaled(kScotopicEfficacyMax_lm_W), min_nm, max_nm) {
    for (AlphaOpic a : kAlphaOpics)
        alpha_opic_[static_cast<int>(a)] =
            DenseSpectrum(alphaOpicActionSpectrum(a), min_nm, max_nm);
    // All tables over [min_nm, max_nm]: one DenseSpectrum::position() serves them all.
}

double weightingIntegral(Weighting q, const Spectrum& s, double min_nm, double max_nm) {
    // As weightedTotals weighs samples: the tables on the 1 nm grid from min_nm, the photon
    // count (linear in lambda) exactly, PPF cut at 400 and 700 nm.
    const auto onGrid = [&](const auto& w, double lo, double hi) {
        return integrateProductOnGrid(w, s, min_nm, std::max(lo, min_nm), std::min(hi, max_nm));
    };
    const std::function<double(double)> photons_umol_per_J = [](double l) {
        return 1e6 * photonsPerJoule_mol_J(l);
    };
    switch (q) {
        case Weighting::Scotopic:
            return kScotopicEfficacyMax_lm_W * onGrid(scotopicEfficiency(), min_nm, max_nm);
        case Weighting::Photons:
            return onGrid(photons_umol_per_J, min_nm, max_nm);
        case Weighting::Ppf:
            return onGrid(photons_umol_per_J, kPhotosyntheticMin_nm, kPhotosyntheticMax_nm);
        default:
            return onGrid(alphaOpicActionSpectrum(static_cast<AlphaOpic>(
                              static_cast<int>(q) - static_cast<int>(Weighting::SCone))),
                          min_nm, max_nm);
    }
}

void SpectralEstimator::weightedTotals(const SampledSpectrum& value, const SampledWavelengths& wl,
                                       double* out) const {
    for (int q = 0; q < kWeightingCount; ++q) out[q] = 0;
    const SampledSpectrum w = wl.estimatorWeight();
    for (int i = 0; i < SampledWavelengths::N; ++i) {
        const double wv = static_cast<double>(w[i]) * value[i];
        if (wv == 0) continue;
        const double l = wl.lambda_nm(i);
        const DenseSpectrum::Position at = scotopic_.position(l);  // all tables share the range
        out[static_cast<int>(Weighting::Scotopic)] += scotopic_.at(at) * wv;
        for (int a = 0; a < kAlphaOpicCount; ++a)
            out[static_cast<int>(Weighting::SCone) + a] += alpha_opic_[a].at(at) * wv;
        const double photons = 1e6 * photonsPerJoule_mol_J(l) * wv;  // umol per J
        out[static_cast<int>(Weighting::Photons)] += photons;
        if (l >= kPhotosyntheticMin_nm && l <= kPhotosyntheticMax_nm)
            out[static_cast<int>(Weighting::Ppf)] += photons;
    }
}

void SpectralEstimator::accumulate(const SampledSpectrum& value, const SampledWavelengths& wl,
                                   double* r) const {
    accumulateTotals(value, wl, r);
    const SampledSpectrum w = wl.estimatorWeight();
    const double inv_width = 1.0 / binning_.width_nm();
    for (int i = 0; i < SampledWavelengths::N; ++i) {
        const double wv = static_cast<double>(w[i]) * value[i];
        if (wv != 0) r[kFirstBin + binning_.binOf(wl.lambda_nm(i))] += wv * inv_width;
    }
}

void SpectralEstimator::accumulateTotals(const SampledSpectrum& value, const SampledWavelengths& wl,
                                         double* r) const {
    const SampledSpectrum w = wl.estimatorWeight();
    for (int i = 0; i < SampledWavelengths::N; ++i) {
        const double wv = static_cast<double>(w[i]) * value[i];
        if (wv == 0) continue;
        const DenseSpectrum::Position at = ybar_.position(wl.lambda_nm(i));
        const double y = ybar_.at(at);
        r[kRadiometric] += wv;
        r[kPhotometric] += kLuminousEfficacyMax_lm_W * y * wv;
        r[kX] += xbar_.at(at) * wv * inv_ybar_integral_;
        r[kY] += y * wv * inv_ybar_integral_;
        r[kZ] += zbar_.at(at) * wv * inv_ybar_integral_;
    }
}

void SpectralEstimator::accumulateBinMeans(const SampledSpectrum& value,
                                           const SampledWavelengths& wl, double* bin_sum,
                                           uint32_t* bin_count,
                                           std::vector<int>* touched) const {
    for (int i = 0; i < SampledWavelengths::N; ++i) {
        if (!(wl.pdf(i) > 0)) continue;  // an inactive or terminated lane is no sample
        const int b = binning_.binOf(wl.lambda_nm(i));
        if (touched && bin_count[b] == 0) touched->push_back(b);
        bin_sum[b] += value[i];
        ++bin_count[b];
    }
}

void SpectralEstimator::totals(const SampledSpectrum& value, const SampledWavelengths& wl,
                               double* radiometric, double* photometric) const {
    const SampledSpectrum w = wl.estimatorWeight();
    double e = 0, v = 0;
    for (int i = 0; i < SampledWavelengths::N; ++i) {
        const double wv = static_cast<double>(w[i]) * value[i];
        e += wv;
        v += kLuminousEfficacyMax_lm_W * ybar_(wl.lambda_nm(i)) * wv;
    }
    *radiometric = e;
    *photometric = v;
}

}  // namespace candela

// Turns the radiance (or irradiance) carried at a path's wavelengths into estimates of the
// quantities Candela reports, all unbiased Monte Carlo estimates with the sampler's weights
// w_i = 1 / (n pdf(lambda_i)) (sampled_wavelengths.h):
//   radiometric total  sum_i w_i L_i                          (W/m2/sr over [min_nm, max_nm])
//   photometric        K_m sum_i w_i V(l_i) L_i               (cd/m2; V = 0 outside 360-830 nm)
//   X, Y, Z            sum_i w_i {x,y,z}(l_i) L_i / int y dl  (relative, SPEC.md section 1)
//   bin b              sum_{i in b} w_i L_i / width_b          (mean spectral value over the bin)
// Layout of one record: [radiometric, photometric, X, Y, Z, bin_0 ... bin_{n-1}].
//
// The weightings of SPEC.md section 6 are estimated the same way, sum_i w_i W_q(l_i) L_i, with
//   scotopic  W = K'm V'(l)               (scotopic lm or cd from W; K'm = 1700.06 lm/W)
//   a-opic    W = s_a(l), CIE S 026        (alpha-opic W/m2 or W/m2/sr)
//   photons   W = 1e6 l / (h c N_A)        (umol/s per m2 or per m2 sr), over the scene's range
//   PPF       W = the same on 400-700 nm   (PPFD for irradiance)
#pragma once

#include <cstdint>
#include <vector>

#include "spectral/dense_spectrum.h"
#include "spectral/sampled_spectrum.h"
#include "spectral/sampled_wavelengths.h"

namespace candela {

// Bins of equal width covering [min_nm, max_nm]: n = round((max - min) / bin_nm) (at least 1),
// each (max - min) / n wide, so the bins tile the range exactly.
class SpectralBinning {
  public:
    SpectralBinning(double min_nm, double max_nm, double bin_nm);
    int count() const { return count_; }
    double width_nm() const { return width_nm_; }
    double center_nm(int i) const { return min_nm_ + (i + 0.5) * width_nm_; }
    double lower_nm(int i) const { return min_nm_ + i * width_nm_; }
    int binOf(double lambda_nm) const;

  private:
    double min_nm_, width_nm_;
    int count_;
};

// The section 6 quantities, in the order sensors store them.
enum class Weighting { Scotopic = 0, SCone, MCone, LCone, Rhodopic, Melanopic, Photons, Ppf };
inline constexpr int kWeightingCount = 8;

// The integral of a weighting over [min_nm, max_nm] as the estimator weighs samples (for delta
// lights' direct light): the weighting functions of spectral/human_response.h and s on the
// renderer's 1 nm grid from min_nm (spectral/integrate.h, integrateProductOnGrid).
double weightingIntegral(Weighting q, const Spectrum& spectral_quantity_per_nm, double min_nm,
                         double max_nm);

class SpectralEstimator {
  public:
    enum Slot { kRadiometric = 0, kPhotometric = 1, kX = 2, kY = 3, kZ = 4, kFirstBin = 5 };

    SpectralEstimator(double min_nm, double max_nm, double bin_nm);
    int recordSize() const { return kFirstBin + binning_.count(); }
    const SpectralBinning& binning() const { return binning_; }

    // Adds one sample's estimates (value at the wavelengths wl) into record[0 .. recordSize()).
    void accumulate(const SampledSpectrum& value, const SampledWavelengths& wl,
                    double* record) const;
    // Adds one sample's totals (kRadiometric .. kZ) into totals[0 .. kFirstBin).
    void accumulateTotals(const SampledSpectrum& value, const SampledWavelengths& wl,
                          double* totals) const;
    // Adds one sample's wavelengths to the per-bin means of film.h: for each lane with pdf > 0,
    // bin_sum[b] += L_i and bin_count[b] += 1, b the lane's bin. The bin's mean spectral value is
    // bin_sum / bin_count. If `touched` is given, every bin whose count was 0 before is appended
    // to it (each once), so a caller can clear or flush only those.
    void accumulateBinMeans(const SampledSpectrum& value, const SampledWavelengths& wl,
                            double* bin_sum, uint32_t* bin_count,
                            std::vector<int>* touched = nullptr) const;
    // The radiometric and photometric estimates of one sample alone (for variances).
    void totals(const SampledSpectrum& value, const SampledWavelengths& wl, double* radiometric,
                double* photometric) const;
    // The estimates of every Weighting of one sample, into out[0 .. kWeightingCount).
    void weightedTotals(const SampledSpectrum& value, const SampledWavelengths& wl,
                        double* out) const;

  private:
    SpectralBinning binning_;
    DenseSpectrum xbar_, ybar_, zbar_;
    double inv_ybar_integral_;
    DenseSpectrum scotopic_;  // K'm V'
    DenseSpectrum alpha_opic_[5];
};

}  // namespace candela

#include "transport/sensor.h"

#include <tbb/enumerable_thread_specific.h>
#include <tbb/global_control.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <limits>
#include <cstring>
#include <memory>
#include <stdexcept>

#include "spectral/constants.h"
#include "spectral/human_response.h"
#include "spectral/integrate.h"
#include "spectral/observer.h"
#include "spectral/photometry.h"
#include "transport/spectral_estimator.h"

namespace candela {
namespace {

constexpr int kSobolReplicates = 16;  // see Tally

// Integrals of a delta light's spectral amount S as the renderer holds it (linear on its 1 nm
// grid): over the scene range, photometric, bins. Through panes S times their transmittance is
// taken as linear between the grid's nodes too, where the renderer multiplies by T at the
// sampled wavelength: a difference of second order in the 1 nm spacing, not measured.
struct DeltaIntegrals {
    const Light* light;
    double radiometric, photometric;
    std::vector<double> bin_mean;
    std::array<double, kWeightingCount> weighted{};
};

DeltaIntegrals integrateDelta(const Light& light, const Spectrum& s, const Scene& scene,
                              const SpectralBinning& bins) {
    const double lo = scene.spectral().min_nm, hi = scene.spectral().max_nm;
    // The integrals of the lights' amounts (spectral/amount.h), the spectrum as the renderer holds
    // it (on its 1 nm grid), so a source of 1000 cd reads back as exactly 1000 cd x cos / d^2 lx,
    // and its bins add up to its total as every other light's do.
    DeltaIntegrals d{&light, radiometricIntegral(s, lo, hi), photometricIntegral(s, lo, hi), {}};
    for (int b = 0; b < bins.count(); ++b)
        d.bin_mean.push_back(
            integrateOnGrid(s, lo, bins.lower_nm(b), bins.lower_nm(b) + bins.width_nm()) /
            bins.width_nm());
    for (int q = 0; q < kWeightingCount; ++q)
        d.weighted[q] = weightingIntegral(static_cast<Weighting>(q), s, lo, hi);
    return d;
}

// S(lambda) times the transmittance of every pane a shadow ray crossed.
class ThroughPanes final : public SpectrumFunction {
  public:
    ThroughPanes(Spectrum s, std::vector<PaneCrossing> panes)
        : s_(std::move(s)), panes_(std::move(panes)) {}
    double value(double lambda_nm) const override {
        double v = s_(lambda_nm);
        for (const PaneCrossing& c : panes_)
            v *= c.pane->shadowTransmittance(c.cos_theta, lambda_nm);
        return v;
    }
    double dataInterval_nm() const override { return s_.dataInterval_nm(); }

  private:
    Spectrum s_;
    std::vector<PaneCrossing> panes_;
};
Spectrum throughPanes(const Spectrum& s, const std::vector<PaneCrossing>& panes) {
    return Spectrum(std::make_shared<ThroughPanes>(s, panes));
}

// One replicate's sums: photometric, radiometric and the section 6 weightings. With the
// independent sampler every sample is its own replicate (sums of squares over samples); with
// Sobol the samples of a point form kSobolReplicates independently scrambled replicates, whose
// means give the standard error (randomised quasi-Monte Carlo: within a replicate the points are
// correlated and their sample variance would overstate the error).
struct Tally {
    double n = 0, e = 0, v = 0;
    std::array<double, kWeightingCount> w{};
};

// Mean and covariance estimates from replicates: sums over replicates of the replicate means
// (weighted equally) and of their products.
struct ReplicateStats {
    int count = 0;
    double e = 0, e2 = 0, v = 0, v2 = 0, v_scotopic = 0;
    std::array<double, kWeightingCount> w{}, w2{};

    void add(const Tally& t) {
        const double me = t.e / t.n, mv = t.v / t.n;
        ++count;
        e += me, e2 += me * me, v += mv, v2 += mv * mv;
        for (int q = 0; q < kWeightingCount; ++q) {
            const double mw = t.w[q] / t.n;
            w[q] += mw, w2[q] += mw * mw;
        }
        v_scotopic += mv * (t.w[static_cast<int>(Weighting::Scotopic)] / t.n);
    }
    // Standard error of the mean of `count` replicate means: NaN with a single replicate (it says
    // nothing about its spread), never a fake 0, unless the sampled part was exactly zero.
    double stderrOf(double sum, double sum2) const {
        const double k = count;
        if (count < 2)
            return sum == 0 && sum2 == 0 ? 0.0 : std::numeric_limits<double>::quiet_NaN();
        const double mean = sum / k;
        return std::sqrt(std::max(0.0, (sum2 / k - mean * mean) * k / (k - 1)) / k);
    }
    // Covariance of the photopic and scotopic means, for the mesopic standard error.
    double photopicScotopicCovariance() const {
        const double k = count;
        if (count < 2) return 0.0;
        const int sc = static_cast<int>(Weighting::Scotopic);
        return (v_scotopic / k - (v / k) * (w[sc] / k)) / (k - 1);
    }
};

// Adds a delta light's exact direct light (factor g times its integrals) to point p.
void addDelta(SensorResult& r, size_t p, double g, const DeltaIntegrals& d) {
    r.radiometric[p] += g * d.radiometric;
    r.photometric[p] += g * d.photometric;
    for (size_t b = 0; b < d.bin_mean.size(); ++b) r.spectral[p][b] += g * d.bin_mean[b];
    for (int q = 0; q < kWeightingCount; ++q) r.weighted[q][p] += g * d.weighted[q];
}

// Mesopic luminance and its first-order standard error from the means, standard errors and
// covariance of the photopic and scotopic estimates (the derivatives numerically).
void mesopicOf(double lp, double sp, double ls, double ss, double cov, double* l, double* s) {
    *l = mesopicLuminance(lp, ls).luminance_cd_m2;
    if (!std::isfinite(sp) || !std::isfinite(ss)) {
        *s = std::numeric_limits<double>::quiet_NaN();
        return;
    }
    const double hp = std::max(1e-9, 1e-6 * std::abs(lp)), hs = std::max(1e-9, 1e-6 * std::abs(ls));
    const double dp = (mesopicLuminance(lp + hp, ls).luminance_cd_m2 -
                       mesopicLuminance(std::max(0.0, lp - hp), ls).luminance_cd_m2) /
                      (lp + hp - std::max(0.0, lp - hp));
    const double ds = (mesopicLuminance(lp, ls + hs).luminance_cd_m2 -
                       mesopicLuminance(lp, std::max(0.0, ls - hs)).luminance_cd_m2) /
                      (ls + hs - std::max(0.0, ls - hs));
    *s = std::sqrt(std::max(0.0, dp * dp * sp * sp + ds * ds * ss * ss + 2 * dp * ds * cov));
}

}  // namespace

std::vector<Vec3> gridCellCentres(const SensorGrid& g) {
    std::vector<Vec3> pts;
    for (int j = 0; j < g.nv; ++j)
        for (int i = 0; i < g.nu; ++i)
            pts.push_back(g.origin + g.edge_u * ((i + 0.5) / g.nu) + g.edge_v * ((j + 0.5) / g.nv));
    return pts;
}

namespace {

// One sensor point's sums: the sample count, the totals, the spectral record and, for the
// standard errors, per-replicate tallies (Sobol) or per-sample statistics (independent).
struct PointSums {
    double done = 0;
    double sum_e = 0, sum_v = 0;
    std::array<double, kWeightingCount> sum_w{};
    std::vector<double> record;
    std::vector<Tally> tallies;  // Sobol: one per replicate
    ReplicateStats stats;        // independent: every sample is a replicate
};

// Doubles in a PointSums, for packing: done, 2 sums, weightings, record, tallies, stats.
constexpr size_t kTallyDoubles = 3 + kWeightingCount;
constexpr size_t kStatsDoubles = 6 + 2 * kWeightingCount;

}  // namespace

struct SensorAccumulator::Impl {
    const Scene* scene;
    std::vector<SensorSpec> sensors;
    SensorSettings settings;
    SpectralEstimator estimator;
    struct Job {
        size_t sensor, point;
        int spp;
    };
    std::vector<Job> jobs;
    std::vector<PointSums> sums;
    bool sobol;
    std::unique_ptr<PathTracer> tracer;

    Impl(const Scene& sc, const std::vector<SensorSpec>& ss, const SensorSettings& st)
        : scene(&sc),
          sensors(ss),
          settings(st),
          estimator(sc.spectral().min_nm, sc.spectral().max_nm, st.bin_nm),
          sobol(st.path.sampler == SamplerKind::Sobol),
          tracer(std::make_unique<PathTracer>(sc, st.path)) {
        for (size_t i = 0; i < sensors.size(); ++i) {
            const SensorSpec& s = sensors[i];
            const size_t n = s.type == SensorSpec::Type::Irradiance ? s.points.size() : 1;
            const int spp = (s.spp > 0 && !settings.spp_overrides_sensors) ? s.spp : settings.spp;
            for (size_t p = 0; p < n; ++p) jobs.push_back({i, p, spp});
        }
        sums.resize(jobs.size());
        for (size_t j = 0; j < jobs.size(); ++j) {
            sums[j].record.assign(estimator.recordSize(), 0.0);
            if (sobol) sums[j].tallies.resize(replicates(j));
        }
    }
    int replicates(size_t j) const {
        return sobol ? std::min(kSobolReplicates, jobs[j].spp) : jobs[j].spp;
    }
    size_t packedDoubles(size_t j) const {
        return 3 + kWeightingCount + sums[j].record.size() +
               sums[j].tallies.size() * kTallyDoubles + kStatsDoubles;
    }
    void advance(size_t j, int target);
};

void SensorAccumulator::Impl::advance(size_t j, int target) {
    const Job& job = jobs[j];
    const SensorSpec& s = sensors[job.sensor];
    PointSums& ps = sums[j];
    const size_t p = job.point;
    // Stream ids: sensor index in the high bits, point in the low bits, away from pixels.
    const uint64_t stream = (0x5E0ull << 48) ^ (static_cast<uint64_t>(job.sensor) << 32) ^ p;
    const int replicate_count = replicates(j);
    const int per_replicate = (job.spp + replicate_count - 1) / replicate_count;
    const double lane_step =
        sobol ? laneStepFor(per_replicate, scene->wavelengthSampler().activeLanes()) : 0.0;
    for (int k = static_cast<int>(ps.done); k < target; ++k) {
        // Sobol: sample k is sample k / R of replicate k mod R (each replicate its own stream,
        // scrambled independently); independent: the stream of the point, sample k.
        const int replicate = sobol ? k % replicate_count : k;
        Sampler sampler = sobol ? Sampler(SamplerKind::Sobol, settings.seed,
                                          stream ^ (static_cast<uint64_t>(replicate) << 59),
                                          static_cast<uint64_t>(k / replicate_count))
                                : Sampler::independent(settings.seed, stream,
                                                       static_cast<uint64_t>(k));
        SampledWavelengths wl = scene->wavelengthSampler().sample(sampler.wavelengthU(), lane_step);
        SampledSpectrum value;
        if (s.type == SensorSpec::Type::Irradiance) {
            value = tracer->irradiance(s.points[p], s.normal, wl, sampler, true);
        } else {
            Ray ray;
            ray.origin = s.position;
            ray.direction = s.direction;
            value = tracer->radiance(ray, wl, sampler);
        }
        estimator.accumulate(value, wl, ps.record.data());
        double e, v, w[kWeightingCount];
        estimator.totals(value, wl, &e, &v);
        estimator.weightedTotals(value, wl, w);
        Tally one{1, e, v, {}};
        for (int q = 0; q < kWeightingCount; ++q) one.w[q] = w[q], ps.sum_w[q] += w[q];
        ps.sum_e += e, ps.sum_v += v;
        if (!sobol) {
            ps.stats.add(one);
            continue;
        }
        Tally& t = ps.tallies[replicate];
        t.n += 1, t.e += e, t.v += v;
        for (int q = 0; q < kWeightingCount; ++q) t.w[q] += w[q];
    }
    ps.done = std::max<double>(ps.done, target);
}

SensorAccumulator::SensorAccumulator(const Scene& scene, const std::vector<SensorSpec>& sensors,
                                     const SensorSettings& settings)
    : impl_(std::make_unique<Impl>(scene, sensors, settings)) {}
SensorAccumulator::~SensorAccumulator() = default;
SensorAccumulator::SensorAccumulator(SensorAccumulator&&) noexcept = default;
SensorAccumulator& SensorAccumulator::operator=(SensorAccumulator&&) noexcept = default;

size_t SensorAccumulator::jobCount() const { return impl_->jobs.size(); }
int SensorAccumulator::jobSpp(size_t job) const { return impl_->jobs.at(job).spp; }
int SensorAccumulator::maxSpp() const {
    int m = 0;
    for (const auto& j : impl_->jobs) m = std::max(m, j.spp);
    return m;
}

std::vector<size_t> allJobs(const SensorAccumulator& sums) {
    std::vector<size_t> ids(sums.jobCount());
    for (size_t i = 0; i < ids.size(); ++i) ids[i] = i;
    return ids;
}

void SensorAccumulator::runPass(const PassPlan& plan, int pass, const std::vector<size_t>& jobs,
                                RenderStats* stats, const ProgressCallback& progress) {
    const auto start = std::chrono::steady_clock::now();
    std::unique_ptr<tbb::global_control> limit;
    if (impl_->settings.threads > 0)
        limit = std::make_unique<tbb::global_control>(tbb::global_control::max_allowed_parallelism,
                                                      impl_->settings.threads);
    tbb::enumerable_thread_specific<uint64_t> rays(0), samples(0);
    std::atomic<uint64_t> done{0};
    tbb::parallel_for(size_t(0), jobs.size(), [&](size_t i) {
        const size_t j = jobs[i];
        const uint64_t rays_before = PathTracer::raysTracedOnThisThread();
        const double before = impl_->sums[j].done;
        impl_->advance(j, plan.samplesAfter(impl_->jobs[j].spp, pass));
        samples.local() += static_cast<uint64_t>(impl_->sums[j].done - before);
        rays.local() += PathTracer::raysTracedOnThisThread() - rays_before;
        const uint64_t n_done = ++done;
        if (progress) progress(n_done, jobs.size());
    });
    if (stats) {
        stats->rays += rays.combine([](uint64_t a, uint64_t b) { return a + b; });
        stats->samples += samples.combine([](uint64_t a, uint64_t b) { return a + b; });
        stats->seconds +=
            std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    }
}

std::vector<char> SensorAccumulator::pack(const std::vector<size_t>& jobs) const {
    std::vector<double> out;
    for (size_t j : jobs) {
        const PointSums& ps = impl_->sums.at(j);
        out.push_back(ps.done);
        out.push_back(ps.sum_e);
        out.push_back(ps.sum_v);
        out.insert(out.end(), ps.sum_w.begin(), ps.sum_w.end());
        out.insert(out.end(), ps.record.begin(), ps.record.end());
        for (const Tally& t : ps.tallies) {
            out.push_back(t.n), out.push_back(t.e), out.push_back(t.v);
            out.insert(out.end(), t.w.begin(), t.w.end());
        }
        const ReplicateStats& r = ps.stats;
        for (double v : {static_cast<double>(r.count), r.e, r.e2, r.v, r.v2, r.v_scotopic})
            out.push_back(v);
        out.insert(out.end(), r.w.begin(), r.w.end());
        out.insert(out.end(), r.w2.begin(), r.w2.end());
    }
    std::vector<char> bytes(out.size() * sizeof(double));
    std::memcpy(bytes.data(), out.data(), bytes.size());
    return bytes;
}

void SensorAccumulator::unpack(const std::vector<size_t>& jobs, const std::vector<char>& bytes) {
    size_t need = 0;
    for (size_t j : jobs) need += impl_->packedDoubles(j);
    if (bytes.size() != need * sizeof(double))
        throw std::runtime_error("sensor sums of " + std::to_string(bytes.size()) +
                                 " bytes where the points need " +
                                 std::to_string(need * sizeof(double)));
    std::vector<double> in(need);
    std::memcpy(in.data(), bytes.data(), bytes.size());
    const double* v = in.data();
    for (size_t j : jobs) {
        PointSums& ps = impl_->sums[j];
        ps.done = *v++, ps.sum_e = *v++, ps.sum_v = *v++;
        for (double& w : ps.sum_w) w = *v++;
        for (double& r : ps.record) r = *v++;
        for (Tally& t : ps.tallies) {
            t.n = *v++, t.e = *v++, t.v = *v++;
            for (double& w : t.w) w = *v++;
        }
        ReplicateStats& r = ps.stats;
        r.count = static_cast<int>(*v++);
        r.e = *v++, r.e2 = *v++, r.v = *v++, r.v2 = *v++, r.v_scotopic = *v++;
        for (double& w : r.w) w = *v++;
        for (double& w : r.w2) w = *v++;
    }
}

std::vector<SensorResult> SensorAccumulator::finish() const {
    const Impl& m = *impl_;
    const Scene& scene = *m.scene;
    const PathTracer tracer(scene, m.settings.path);
    const SpectralBinning& bins = m.estimator.binning();
    std::vector<DeltaIntegrals> deltas;
    for (const auto& light : scene.lights())
        if (const Spectrum* s = light->deltaSpectrum())
            deltas.push_back(integrateDelta(*light, *s, scene, bins));

    std::vector<SensorResult> results(m.sensors.size());
    for (size_t i = 0; i < m.sensors.size(); ++i) {
        const SensorSpec& s = m.sensors[i];
        const size_t n = s.type == SensorSpec::Type::Irradiance ? s.points.size() : 1;
        SensorResult& r = results[i];
        r.spec = s;
        r.radiometric.assign(n, 0), r.photometric.assign(n, 0);
        r.radiometric_stderr.assign(n, 0), r.photometric_stderr.assign(n, 0);
        r.spectral.assign(n, std::vector<double>(bins.count(), 0));
        for (int q = 0; q < kWeightingCount; ++q) {
            r.weighted[q].assign(n, 0);
            r.weighted_stderr[q].assign(n, 0);
        }
        for (int b = 0; b < bins.count(); ++b) r.bin_centres_nm.push_back(bins.center_nm(b));
        r.bin_width_nm = bins.width_nm();
    }
    for (size_t j = 0; j < m.jobs.size(); ++j) {
        const auto& job = m.jobs[j];
        const SensorSpec& s = m.sensors[job.sensor];
        SensorResult& r = results[job.sensor];
        const size_t p = job.point;
        const PointSums& ps = m.sums[j];
        r.spp = static_cast<int>(ps.done);
        ReplicateStats stats_of = ps.stats;
        for (const Tally& t : ps.tallies)
            if (t.n > 0) stats_of.add(t);
        const double n = ps.done > 0 ? ps.done : 1;
        r.radiometric[p] = ps.sum_e / n;
        r.photometric[p] = ps.sum_v / n;
        r.radiometric_stderr[p] = stats_of.stderrOf(stats_of.e, stats_of.e2);
        r.photometric_stderr[p] = stats_of.stderrOf(stats_of.v, stats_of.v2);
        for (int b = 0; b < bins.count(); ++b)
            r.spectral[p][b] = ps.record[SpectralEstimator::kFirstBin + b] / n;
        for (int q = 0; q < kWeightingCount; ++q) {
            r.weighted[q][p] = ps.sum_w[q] / n;
            r.weighted_stderr[q][p] = stats_of.stderrOf(stats_of.w[q], stats_of.w2[q]);
        }
        if (s.type == SensorSpec::Type::Irradiance) {
            // Exact direct light of delta sources (zero variance), through any panes on the way.
            for (const DeltaIntegrals& d : deltas) {
                std::vector<PaneCrossing> panes;
                const double g = tracer.deltaDirectFactor(*d.light, s.points[p], s.normal, &panes);
                if (g == 0) continue;
                if (panes.empty()) {
                    addDelta(r, p, g, d);
                    continue;
                }
                addDelta(r, p, g,
                         integrateDelta(*d.light, throughPanes(*d.light->deltaSpectrum(), panes),
                                        scene, bins));
            }
        } else {
            // Mesopic luminance from this meter's photopic and scotopic luminance.
            const int sc = static_cast<int>(Weighting::Scotopic);
            const double cov = stats_of.photopicScotopicCovariance();
            double l, s_l;
            mesopicOf(r.photometric[p], r.photometric_stderr[p], r.weighted[sc][p],
                      r.weighted_stderr[sc][p], cov, &l, &s_l);
            r.mesopic.assign(1, l);
            r.mesopic_stderr.assign(1, s_l);
        }
    }
    return results;
}

std::vector<SensorResult> evaluateSensors(const Scene& scene,
                                          const std::vector<SensorSpec>& sensors,
                                          const SensorSettings& settings, RenderStats* stats,
                                          const ProgressCallback& progress) {
    SensorAccumulator sums(scene, sensors, settings);
    const PassPlan one_pass{1};
    sums.runPass(one_pass, 1, allJobs(sums), stats, progress);
    return sums.finish();
}

}  // namespace candela

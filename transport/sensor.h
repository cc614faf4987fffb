// Virtual meters (SPEC.md sections 3 and 5). Sensors are not geometry: they occlude nothing.
//
// Irradiance sensor at p with normal n:  E = int L cos(theta) dw over the hemisphere (W/m2),
// illuminance E_v = K_m int V E_l dl (lx). The direct light of point, spot and distant lights
// is computed exactly (one shadow ray, the light's spectrum integrated at 1 nm); everything else
// (area lights, the dome, all indirect light) by path tracing, with its standard error.
// Radiance sensor: the radiance arriving at `position` from `direction` (a luminance meter aimed
// along `direction`), W/m2/sr and cd/m2.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "geometry/vec3.h"
#include "transport/pass_plan.h"
#include "transport/path_tracer.h"
#include "transport/renderer.h"
#include "transport/scene.h"
#include "transport/spectral_estimator.h"

namespace candela {

struct SensorGrid {
    Vec3 origin, edge_u, edge_v;
    int nu = 1, nv = 1;
};

struct SensorSpec {
    enum class Type { Irradiance, Radiance } type = Type::Irradiance;
    std::string name;
    Vec3 normal{0, 1, 0};      // irradiance
    std::vector<Vec3> points;  // irradiance: evaluation points (grid cell centres, row by row)
    std::optional<SensorGrid> grid;
    Vec3 position, direction;  // radiance
    int spp = 0;               // 0: the render's spp
    std::string luxmap;        // grids: lux-map PNG that `render` writes (Candela extension)
};

// Grid cell centres, row by row with u fastest (SPEC.md section 5).
std::vector<Vec3> gridCellCentres(const SensorGrid& grid);

struct SensorResult {
    SensorSpec spec;
    int spp = 0;
    // Per point (irradiance) or one entry (radiance): totals, photometric values, their
    // standard errors, and the mean spectral value over each bin (W/m2/nm or W/m2/sr/nm).
    std::vector<double> radiometric, photometric, radiometric_stderr, photometric_stderr;
    std::vector<std::vector<double>> spectral;
    std::vector<double> bin_centres_nm;
    double bin_width_nm = 0;
    // SPEC.md section 6, per point, indexed by Weighting (transport/spectral_estimator.h):
    // scotopic lx or cd/m2, alpha-opic W/m2 or W/m2/sr, photons and PPF in umol/s per m2 (or per
    // m2 sr), with their standard errors.
    std::array<std::vector<double>, kWeightingCount> weighted, weighted_stderr;
    // Radiance sensors: CIE 191 MES2 mesopic luminance (cd/m2) from this sensor's photopic and
    // scotopic luminance, and its standard error (first-order, with their covariance).
    std::vector<double> mesopic, mesopic_stderr;
};

struct SensorSettings {
    PathSettings path;
    int spp = 64;
    uint64_t seed = 0;
    int threads = 0;
    double bin_nm = 10.0;
    // True when spp came from the command line (--spp): it then overrides every sensor's own
    // "spp" too, as it overrides render.spp. Otherwise a sensor's "spp" wins.
    bool spp_overrides_sensors = false;
};

// The running sums of every sensor point between progressive passes (pass_plan.h): what is
// needed to go on or to finish. Points are "jobs", numbered sensor by sensor, point by point
// (MPI ranks own jobs by number). Each job's sums are doubles, added in sample order, so the
// results do not depend on how the samples were cut into passes or spread over processes.
class SensorAccumulator {
  public:
    SensorAccumulator(const Scene& scene, const std::vector<SensorSpec>& sensors,
                      const SensorSettings& settings);
    ~SensorAccumulator();
    SensorAccumulator(SensorAccumulator&&) noexcept;
    SensorAccumulator& operator=(SensorAccumulator&&) noexcept;

    size_t jobCount() const;
    // The spp of a job (its sensor's, or settings.spp) and the largest of them.
    int jobSpp(size_t job) const;
    int maxSpp() const;

    // One pass: brings each of `jobs` to plan.samplesAfter(jobSpp, pass) samples.
    // progress counts these jobs. Adds rays and samples (and seconds) to *stats if given.
    void runPass(const PassPlan& plan, int pass, const std::vector<size_t>& jobs,
                 RenderStats* stats = nullptr, const ProgressCallback& progress = {});

    // The sums of `jobs` as bytes (checkpoints, MPI gathering) and back; unpack throws
    // std::runtime_error on a size that does not fit.
    std::vector<char> pack(const std::vector<size_t>& jobs) const;
    void unpack(const std::vector<size_t>& jobs, const std::vector<char>& bytes);

    // Results of the samples so far (each sensor's spp = its samples so far), with the exact
    // direct light of point, spot and distant lights added.
    std::vector<SensorResult> finish() const;

  private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

// Every job id of an accumulator, 0 .. jobs - 1.
std::vector<size_t> allJobs(const SensorAccumulator& sums);

// All sensors to their spp in one pass. progress(done, total) counts sensor points; it is called
// from worker threads (may be empty).
std::vector<SensorResult> evaluateSensors(const Scene& scene,
                                          const std::vector<SensorSpec>& sensors,
                                          const SensorSettings& settings,
                                          RenderStats* stats = nullptr,
                                          const ProgressCallback& progress = {});

}  // namespace candela

#include "transport/renderer.h"

#include <tbb/enumerable_thread_specific.h>
#include <tbb/global_control.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <memory>
#include <numeric>
#include <stdexcept>
#include <vector>

namespace candela {

std::vector<int> allTiles(const CameraAccumulator& sums) {
    std::vector<int> ids(sums.tiles().size());
    std::iota(ids.begin(), ids.end(), 0);
    return ids;
}

RenderStats renderCameraPass(const Scene& scene, const PerspectiveCamera& camera,
                             const PathSettings& path_settings, int spp, uint64_t seed,
                             int threads, int sample_begin, int sample_end,
                             const std::vector<int>& tile_ids, CameraAccumulator& sums,
                             const ProgressCallback& progress) {
    const auto start = std::chrono::steady_clock::now();
    std::unique_ptr<tbb::global_control> limit;
    if (threads > 0)
        limit = std::make_unique<tbb::global_control>(tbb::global_control::max_allowed_parallelism,
                                                      threads);

    const PathTracer tracer(scene, path_settings);
    const SpectralEstimator estimator(scene.spectral().min_nm, scene.spectral().max_nm,
                                      sums.binning().width_nm());
    const int w = camera.width();
    uint64_t total = 0;
    for (int t : tile_ids)
        total += static_cast<uint64_t>(sums.tiles()[t].x1 - sums.tiles()[t].x0) *
                 (sums.tiles()[t].y1 - sums.tiles()[t].y0);
    std::atomic<uint64_t> done{0};
    tbb::enumerable_thread_specific<uint64_t> rays(0);

    const int bins = sums.binning().count();
    // Camera rays' footprints for texture filtering: one pixel wide at every distance.
    const RayCone pixel_cone{0.0, camera.pixelSpreadAngle_rad()};
    const CameraWavelengths wavelengths(scene.wavelengthSampler(), path_settings.sampler, seed,
                                        spp);
    // Bin counts drawn again at the end must be drawn as here.
    if (sums.recountedFrom() && !sums.recountedFrom()->sameDraws(wavelengths))
        throw std::logic_error("renderCameraPass: the camera sums recount other wavelengths");
    tbb::parallel_for(size_t(0), tile_ids.size(), [&](size_t k) {
        const ImageTile& tile = sums.tiles()[tile_ids[k]];
        const uint64_t rays_before = PathTracer::raysTracedOnThisThread();
        // This pass's bin sums of one pixel in double, and the bins it touched (a pass of n
        // samples touches at most 4n bins, so the per-pass cost does not grow with the bins).
        std::vector<double> bin_sum(bins, 0.0);
        std::vector<uint32_t> bin_count(bins, 0);
        std::vector<int> touched;
        for (int y = tile.y0; y < tile.y1; ++y) {
            for (int x = tile.x0; x < tile.x1; ++x) {
                double* totals = sums.totals(x, y);
                const uint64_t pixel_index = static_cast<uint64_t>(y) * w + x;
                for (int s = sample_begin; s < sample_end; ++s) {
                    Sampler sampler = wavelengths.sampler(pixel_index, s);
                    SampledWavelengths wl = wavelengths.draw(sampler);
                    const Sample2D u = sampler.get2D();
                    const SampledSpectrum L = tracer.radiance(
                        camera.generateRay(x + u.u, y + u.v), wl, sampler, pixel_cone);
                    estimator.accumulateTotals(L, wl, totals);
                    estimator.accumulateBinMeans(L, wl, bin_sum.data(), bin_count.data(),
                                                 &touched);
                }
                // Into the float sums in a fixed order (the touched bins in ascending order).
                std::sort(touched.begin(), touched.end());
                sums.addBins(x, y, touched, bin_sum.data(), bin_count.data());
                touched.clear();
            }
        }
        rays.local() += PathTracer::raysTracedOnThisThread() - rays_before;
        const uint64_t n = done += static_cast<uint64_t>(tile.x1 - tile.x0) * (tile.y1 - tile.y0);
        if (progress) progress(n, total);
    });

    RenderStats stats;
    stats.rays = rays.combine([](uint64_t a, uint64_t b) { return a + b; });
    stats.samples = total * static_cast<uint64_t>(sample_end - sample_begin);
    stats.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return stats;
}

RenderStats renderCamera(const Scene& scene, const PerspectiveCamera& camera,
                         const PathSettings& path, int spp, uint64_t seed, int threads, Film& film,
                         const ProgressCallback& progress) {
    CameraAccumulator sums = CameraAccumulator::forScene(camera.width(), camera.height(),
                                                         film.binning(), scene, path.sampler, seed,
                                                         spp);
    const RenderStats stats = renderCameraPass(scene, camera, path, spp, seed, threads, 0, spp,
                                               allTiles(sums), sums, progress);
    film = std::move(sums).finish(spp);
    return stats;
}

}  // namespace candela

// Rendering the camera: parallel over 16x16 tiles with TBB. Every pixel sample draws its numbers
// from Sampler(path.sampler, seed, pixel index, sample index) (sampler.h), so the image depends
// only on the seed and never on the number of threads, passes or processes.
#pragma once

#include <cstdint>
#include <functional>
#include <vector>

#include "transport/camera.h"
#include "transport/camera_accumulator.h"
#include "transport/film.h"
#include "transport/path_tracer.h"
#include "transport/scene.h"

namespace candela {

struct RenderStats {
    double seconds = 0;
    uint64_t rays = 0;     // closest-hit and shadow rays
    uint64_t samples = 0;  // camera samples
};

// progress(done, total) is called from worker threads now and then (may be empty).
using ProgressCallback = std::function<void(uint64_t done, uint64_t total)>;

// One progressive pass: adds samples [sample_begin, sample_end) of every pixel of the tiles
// `tile_ids` into `sums`. `spp` is the whole render's spp (the Sobol sampler's wavelength
// lattice is laid out for it). progress counts pixels of these tiles. threads <= 0: all cores.
RenderStats renderCameraPass(const Scene& scene, const PerspectiveCamera& camera,
                             const PathSettings& path, int spp, uint64_t seed, int threads,
                             int sample_begin, int sample_end, const std::vector<int>& tile_ids,
                             CameraAccumulator& sums, const ProgressCallback& progress = {});

// Renders spp samples per pixel into `film` (averaged), in one pass over all tiles.
RenderStats renderCamera(const Scene& scene, const PerspectiveCamera& camera,
                         const PathSettings& path, int spp, uint64_t seed, int threads, Film& film,
                         const ProgressCallback& progress = {});

// Every tile id of an accumulator, 0 .. tiles - 1.
std::vector<int> allTiles(const CameraAccumulator& sums);

}  // namespace candela

// Test helper: the mean luminance (cd/m2) of a loaded scene's camera picture and its standard
// error from the pixel-to-pixel scatter (an upper bound on the Monte Carlo error of the mean: the
// picture's own structure adds to the scatter). Shared by the pbrt-v4 twin tests.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "scene_io/scene_loader.h"
#include "transport/renderer.h"

namespace candela::test {

struct MeanLuminance {
    double mean = 0, standard_error = 0;
};

inline MeanLuminance renderMeanLuminance(const LoadedScene& s, int spp, uint64_t seed = 1) {
    const CameraSpec& c = *s.camera;
    const PerspectiveCamera camera(c.from, c.to, c.up, c.fov_deg, c.width, c.height);
    const SpectralEstimator estimator(s.spectral.min_nm, s.spectral.max_nm, 10);
    Film film(c.width, c.height, estimator);
    renderCamera(*s.scene, camera, pathSettings(s), spp, seed, 0, film);
    double sum = 0, sum2 = 0;
    const int n = c.width * c.height;
    for (int y = 0; y < c.height; ++y)
        for (int x = 0; x < c.width; ++x) {
            const double v = film.value(x, y, SpectralEstimator::kPhotometric);
            sum += v, sum2 += v * v;
        }
    MeanLuminance m;
    m.mean = sum / n;
    m.standard_error = std::sqrt(std::max(0.0, sum2 / n - m.mean * m.mean) / (n - 1));
    return m;
}

}  // namespace candela::test

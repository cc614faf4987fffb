// The camera film as a SpectralImage for the EXR writer (SPEC.md section 4): spectral radiance
// per bin (S0.<lambda>nm, W/m2/sr/nm, the mean of the wavelength samples in the bin), plus `radiance` (W/m2/sr over [min_nm, max_nm]),
// `luminance` (cd/m2), relative `X`, `Y`, `Z` and scene-linear Rec.709 `R`, `G`, `B` (from XYZ)
// estimated directly per sample (not re-integrated from the bins), and header attributes naming
// the spp, seed and wavelength range.
#pragma once

#include <cstdint>
#include <string>

#include "picture_io/spectral_image.h"
#include "transport/film.h"

namespace candela {

struct FilmMetadata {
    int spp = 0;            // samples per pixel in the image
    int spp_requested = 0;  // what the run asked for (0: the same as spp)
    std::string stopped;    // why a run ended before spp_requested ("time limit", "SIGINT", ...)
    uint64_t seed = 0;
    double min_nm = 360, max_nm = 830;
    int max_depth = 0;
    int wavelengths_per_sample = 4;
    std::string sampler = "sobol";  // "sobol" or "independent" (transport/sampler.h)
    std::string light_sampling = "auto";  // "auto" or "solid_angle" (render.light_sampling)
};

// Consumes the film: its spectral buffer becomes the image's (film.h says what the bins hold).
SpectralImage filmToImage(Film&& film, const FilmMetadata& meta);

}  // namespace candela

// The camera's running sums between progressive passes (pass_plan.h), everything needed to go on
// or to finish the film:
//  - per pixel, in double: the five totals' sums over the samples so far (radiance, luminance,
//    X, Y, Z; spectral_estimator.h), so the final averages are bit for bit those of one pass;
//  - per pixel and bin: the float sum of the spectral radiance L of the wavelength samples that
//    fell in the bin (film.h's bin means). Each pass adds its own double sums of the bins it
//    touched into the floats, in a fixed order.
//  - the bins' counts: drawn again from the camera's wavelengths when the film is finished
//    (camera_wavelengths.h), so nothing is stored for them, unless the scene terminates lanes
//    (dispersion), whose counts depend on the paths. Then a count per pixel and bin is kept, in
//    the narrowest unsigned integer that holds every wavelength sample of the pixel (spp x lanes):
//    1 byte up to 255, 2 up to 65535, else 4 (then a bin full at 2^32 - 1 takes no more samples).
// Memory: width * height * (5 * 8 + bins * 4) bytes, or with stored counts
// width * height * (5 * 8 + bins * (4 + countBytesFor(spp x lanes))). The image is cut into
// 16x16 tiles, numbered row by row; a pass renders any subset of them (MPI ranks own tiles by
// index).
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "transport/camera_wavelengths.h"
#include "transport/film.h"
#include "transport/scene.h"
#include "transport/spectral_estimator.h"

namespace candela {

struct ImageTile {
    int x0, y0, x1, y1;  // pixels [x0, x1) x [y0, y1)
};

class CameraAccumulator {
  public:
    static constexpr int kTileSize = 16;

    // Counts stored. samples_per_pixel: spp x active wavelength lanes, the most samples one bin
    // can get.
    CameraAccumulator(int width, int height, const SpectralBinning& binning,
                      uint64_t samples_per_pixel);
    // Counts drawn again from `wavelengths` when finished (the camera's width sets the pixel
    // index the draws use: y * width + x).
    CameraAccumulator(int width, int height, const SpectralBinning& binning,
                      const CameraWavelengths& wavelengths);
    // The accumulator a camera render of `scene` needs: counts drawn again unless the scene
    // terminates lanes.
    static CameraAccumulator forScene(int width, int height, const SpectralBinning& binning,
                                      const Scene& scene, SamplerKind kind, uint64_t seed, int spp);

    int width() const { return width_; }
    int height() const { return height_; }
    const SpectralBinning& binning() const { return binning_; }
    const std::vector<ImageTile>& tiles() const { return tiles_; }

    // Bytes per bin count for pixels of at most `samples_per_pixel` wavelength samples.
    static int countBytesFor(uint64_t samples_per_pixel);
    // Bytes per stored bin count: 0 when the counts are drawn again.
    int countBytes() const { return count_bytes_; }
    // The wavelengths the counts are drawn from, if they are not stored.
    const CameraWavelengths* recountedFrom() const { return recount_ ? &*recount_ : nullptr; }

    // Pixel (x, y)'s double totals, Film::kTotals of them.
    double* totals(int x, int y) { return &totals_[index(x, y) * Film::kTotals]; }
    // Adds one pass's bin sums and counts of pixel (x, y) for the bins in `touched` (ascending),
    // and zeroes those entries of pass_sum and pass_count (counts drawn again are only zeroed).
    void addBins(int x, int y, const std::vector<int>& touched, double* pass_sum,
                 uint32_t* pass_count);

    // The sums of the given tiles as bytes, in tile order and row by row within a tile (for
    // checkpoints and for gathering MPI ranks' tiles), and back. unpack throws std::runtime_error
    // if `bytes` is not the size those tiles need.
    std::vector<char> pack(const std::vector<int>& tile_ids) const;
    void unpack(const std::vector<int>& tile_ids, const std::vector<char>& bytes);
    size_t packedBytes(const std::vector<int>& tile_ids) const;

    // The film of the samples so far (`spp` per pixel, samples [0, spp) of every pixel): totals
    // averaged, bins turned into means in place (film.h). Consumes the accumulator.
    Film finish(int spp) &&;

  private:
    CameraAccumulator(int width, int height, const SpectralBinning& binning, int count_bytes,
                      std::optional<CameraWavelengths> recount);
    size_t index(int x, int y) const { return static_cast<size_t>(y) * width_ + x; }

    int width_, height_;
    SpectralBinning binning_;
    int bins_;
    int count_bytes_;
    std::vector<ImageTile> tiles_;
    std::vector<double> totals_;
    std::vector<float> bin_sum_;
    std::vector<uint8_t> bin_count_;  // count_bytes_ per bin, native byte order
    std::optional<CameraWavelengths> recount_;
};

}  // namespace candela

// The camera's running sums between progressive passes (pass_plan.h), everything needed to go on
// or to finish the film:
//  - per pixel, in double: the five totals' sums over the samples so far (radiance, luminance,
//    X, Y, Z; spectral_estimator.h), so the final averages are bit for bit those of one pass;
//  - per pixel and bin: the float sum of the spectral radiance L of the wavelength samples that
//    fell in the bin and their count, a 16-bit integer (film.h's bin means). Each pass adds its
//    own double sums of the bins it touched into the floats, in a fixed order. A bin whose count
//    would pass 65535 takes no more samples (its mean stays that of the first ones; at 4 lanes
//    and 1 nm bins over 360-830 nm that is some 7.7 million samples per pixel).
// Memory: width * height * (5 * 8 + bins * (4 + 2)) bytes. The image is cut into 16x16 tiles,
// numbered row by row; a pass renders any subset of them (MPI ranks own tiles by index).
#pragma once

#include <cstdint>
#include <vector>

#include "transport/film.h"
#include "transport/spectral_estimator.h"

namespace candela {

struct ImageTile {
    int x0, y0, x1, y1;  // pixels [x0, x1) x [y0, y1)
};

class CameraAccumulator {
  public:
    static constexpr int kTileSize = 16;

    CameraAccumulator(int width, int height, const SpectralBinning& binning);

    int width() const { return width_; }
    int height() const { return height_; }
    const SpectralBinning& binning() const { return binning_; }
    const std::vector<ImageTile>& tiles() const { return tiles_; }

    static constexpr uint32_t kMaxBinCount = 65535;

    // Sums of pixel (x, y): totals[Film::kTotals], bin_sum[bins], bin_count[bins].
    double* totals(int x, int y) { return &totals_[index(x, y) * Film::kTotals]; }
    float* binSum(int x, int y) { return &bin_sum_[index(x, y) * bins_]; }
    uint16_t* binCount(int x, int y) { return &bin_count_[index(x, y) * bins_]; }

    // The sums of the given tiles as bytes, in tile order and row by row within a tile (for
    // checkpoints and for gathering MPI ranks' tiles), and back. unpack throws std::runtime_error
    // if `bytes` is not the size those tiles need.
    std::vector<char> pack(const std::vector<int>& tile_ids) const;
    void unpack(const std::vector<int>& tile_ids, const std::vector<char>& bytes);
    size_t packedBytes(const std::vector<int>& tile_ids) const;

    // The film of the samples so far (`spp` per pixel): totals averaged, bins turned into means
    // in place (film.h). Consumes the accumulator.
    Film finish(int spp) &&;

  private:
    size_t index(int x, int y) const { return static_cast<size_t>(y) * width_ + x; }

    int width_, height_;
    SpectralBinning binning_;
    int bins_;
    std::vector<ImageTile> tiles_;
    std::vector<double> totals_;
    std::vector<float> bin_sum_;
    std::vector<uint16_t> bin_count_;
};

}  // namespace candela

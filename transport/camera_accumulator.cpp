#include "transport/camera_accumulator.h"

#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cstring>
#include <limits>
#include <stdexcept>
#include <utility>

namespace candela {
namespace {

// The per-bin means of film.h from a pixel's sums, written over bin_sum: a bin without samples
// takes the value of the straight line between the nearest bins on either side that have one
// (the nearest one's value beyond the last).
template <typename Count>
void binMeansInPlace(float* bin_sum, const Count* bin_count, int bins) {
    int previous = -1;         // last bin with a sample
    double previous_mean = 0;  // its mean
    for (int b = 0; b <= bins; ++b) {
        if (b < bins && bin_count[b] == 0) continue;
        const double here = b < bins ? static_cast<double>(bin_sum[b]) / bin_count[b] : 0;
        const double before = previous >= 0 ? previous_mean : here;
        // Fill the gap (previous, b) between two sampled bins, or up to the ends.
        for (int g = previous + 1; g < b; ++g) {
            double v;
            if (previous < 0)
                v = here;
            else if (b == bins)
                v = before;
            else
                v = before + (here - before) * (g - previous) / static_cast<double>(b - previous);
            bin_sum[g] = static_cast<float>(v);
        }
        if (b < bins) bin_sum[b] = static_cast<float>(here);
        previous = b;
        previous_mean = here;
    }
    if (previous < 0)
        for (int b = 0; b < bins; ++b) bin_sum[b] = 0;  // no sample at all (all lanes zero-pdf)
}

template <typename T>
void copyOut(char*& out, const T* from, size_t n) {
    std::memcpy(out, from, n * sizeof(T));
    out += n * sizeof(T);
}
template <typename T>
void copyIn(const char*& in, T* to, size_t n) {
    std::memcpy(to, in, n * sizeof(T));
    in += n * sizeof(T);
}

// Adds a pass's sums whose counts are drawn again at the end.
void addSumsOnly(float* sum, const std::vector<int>& touched, double* pass_sum,
                 uint32_t* pass_count) {
    for (int b : touched) {
        sum[b] = static_cast<float>(sum[b] + pass_sum[b]);
        pass_sum[b] = 0;
        pass_count[b] = 0;
    }
}

// Adds a pass's counts into counts of type Count (the widest saturates, see the header).
template <typename Count>
void addCounts(float* sum, uint8_t* count_bytes, const std::vector<int>& touched, double* pass_sum,
               uint32_t* pass_count) {
    Count* count = reinterpret_cast<Count*>(count_bytes);
    for (int b : touched) {
        if (pass_count[b] <= static_cast<uint32_t>(std::numeric_limits<Count>::max() - count[b])) {
            sum[b] = static_cast<float>(sum[b] + pass_sum[b]);
            count[b] = static_cast<Count>(count[b] + pass_count[b]);
        }
        pass_sum[b] = 0;
        pass_count[b] = 0;
    }
}

}  // namespace

int CameraAccumulator::countBytesFor(uint64_t samples_per_pixel) {
    if (samples_per_pixel <= std::numeric_limits<uint8_t>::max()) return 1;
    if (samples_per_pixel <= std::numeric_limits<uint16_t>::max()) return 2;
    return 4;
}

CameraAccumulator::CameraAccumulator(int width, int height, const SpectralBinning& binning,
                                     int count_bytes, std::optional<CameraWavelengths> recount)
    : width_(width),
      height_(height),
      binning_(binning),
      bins_(binning.count()),
      count_bytes_(count_bytes),
      totals_(static_cast<size_t>(width) * height * Film::kTotals, 0.0),
      bin_sum_(static_cast<size_t>(width) * height * bins_, 0.0f),
      bin_count_(static_cast<size_t>(width) * height * bins_ * count_bytes_, 0),
      recount_(std::move(recount)) {
    for (int y = 0; y < height; y += kTileSize)
        for (int x = 0; x < width; x += kTileSize)
            tiles_.push_back(
                {x, y, std::min(width, x + kTileSize), std::min(height, y + kTileSize)});
}

CameraAccumulator::CameraAccumulator(int width, int height, const SpectralBinning& binning,
                                     uint64_t samples_per_pixel)
    : CameraAccumulator(width, height, binning, countBytesFor(samples_per_pixel), std::nullopt) {}

CameraAccumulator::CameraAccumulator(int width, int height, const SpectralBinning& binning,
                                     const CameraWavelengths& wavelengths)
    : CameraAccumulator(width, height, binning, 0, wavelengths) {}

CameraAccumulator CameraAccumulator::forScene(int width, int height, const SpectralBinning& binning,
                                              const Scene& scene, SamplerKind kind, uint64_t seed,
                                              int spp) {
    if (scene.terminatesLanes())
        return CameraAccumulator(
            width, height, binning,
            static_cast<uint64_t>(spp) * scene.wavelengthSampler().activeLanes());
    return CameraAccumulator(width, height, binning,
                             CameraWavelengths(scene.wavelengthSampler(), kind, seed, spp));
}

size_t CameraAccumulator::packedBytes(const std::vector<int>& tile_ids) const {
    size_t pixels = 0;
    for (int t : tile_ids)
        pixels +=
            static_cast<size_t>(tiles_.at(t).x1 - tiles_[t].x0) * (tiles_[t].y1 - tiles_[t].y0);
    return pixels * (Film::kTotals * sizeof(double) + bins_ * (sizeof(float) + count_bytes_));
}

std::vector<char> CameraAccumulator::pack(const std::vector<int>& tile_ids) const {
    std::vector<char> bytes(packedBytes(tile_ids));
    char* out = bytes.data();
    for (int t : tile_ids) {
        const ImageTile& tile = tiles_[t];
        for (int y = tile.y0; y < tile.y1; ++y) {
            const size_t n = tile.x1 - tile.x0, i = index(tile.x0, y);
            copyOut(out, &totals_[i * Film::kTotals], n * Film::kTotals);
            copyOut(out, &bin_sum_[i * bins_], n * bins_);
            copyOut(out, &bin_count_[i * bins_ * count_bytes_], n * bins_ * count_bytes_);
        }
    }
    return bytes;
}

void CameraAccumulator::unpack(const std::vector<int>& tile_ids, const std::vector<char>& bytes) {
    if (bytes.size() != packedBytes(tile_ids))
        throw std::runtime_error("camera sums of " + std::to_string(bytes.size()) +
                                 " bytes where the tiles need " +
                                 std::to_string(packedBytes(tile_ids)));
    const char* in = bytes.data();
    for (int t : tile_ids) {
        const ImageTile& tile = tiles_[t];
        for (int y = tile.y0; y < tile.y1; ++y) {
            const size_t n = tile.x1 - tile.x0, i = index(tile.x0, y);
            copyIn(in, &totals_[i * Film::kTotals], n * Film::kTotals);
            copyIn(in, &bin_sum_[i * bins_], n * bins_);
            copyIn(in, &bin_count_[i * bins_ * count_bytes_], n * bins_ * count_bytes_);
        }
    }
}

void CameraAccumulator::addBins(int x, int y, const std::vector<int>& touched, double* pass_sum,
                                uint32_t* pass_count) {
    float* sum = &bin_sum_[index(x, y) * bins_];
    if (count_bytes_ == 0) return addSumsOnly(sum, touched, pass_sum, pass_count);
    uint8_t* count = &bin_count_[index(x, y) * bins_ * count_bytes_];
    if (count_bytes_ == 1)
        addCounts<uint8_t>(sum, count, touched, pass_sum, pass_count);
    else if (count_bytes_ == 2)
        addCounts<uint16_t>(sum, count, touched, pass_sum, pass_count);
    else
        addCounts<uint32_t>(sum, count, touched, pass_sum, pass_count);
}

Film CameraAccumulator::finish(int spp) && {
    const size_t pixels = static_cast<size_t>(width_) * height_;
    std::vector<float> totals(pixels * Film::kTotals);
    for (size_t i = 0; i < totals.size(); ++i)
        totals[i] = spp > 0 ? static_cast<float>(totals_[i] / spp) : 0.0f;
    std::vector<double>().swap(totals_);
    if (recount_) {
        // Rows in parallel: drawing a pixel's wavelengths again costs about a tenth of a
        // microsecond a sample, next to microseconds for its path.
        tbb::enumerable_thread_specific<std::vector<uint32_t>> counts(
            std::vector<uint32_t>(bins_, 0));
        tbb::parallel_for(0, height_, [&](int y) {
            std::vector<uint32_t>& c = counts.local();
            for (int x = 0; x < width_; ++x) {
                std::fill(c.begin(), c.end(), 0u);
                const size_t p = index(x, y);
                recount_->addBinCounts(p, std::max(0, spp), binning_, c.data());
                binMeansInPlace(&bin_sum_[p * bins_], c.data(), bins_);
            }
        });
        return Film(width_, height_, binning_, std::move(totals), std::move(bin_sum_));
    }
    for (size_t p = 0; p < pixels; ++p) {
        float* sum = &bin_sum_[p * bins_];
        const uint8_t* count = &bin_count_[p * bins_ * count_bytes_];
        if (count_bytes_ == 1)
            binMeansInPlace(sum, count, bins_);
        else if (count_bytes_ == 2)
            binMeansInPlace(sum, reinterpret_cast<const uint16_t*>(count), bins_);
        else
            binMeansInPlace(sum, reinterpret_cast<const uint32_t*>(count), bins_);
    }
    std::vector<uint8_t>().swap(bin_count_);
    return Film(width_, height_, binning_, std::move(totals), std::move(bin_sum_));
}

}  // namespace candela

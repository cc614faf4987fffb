// CameraAccumulator (transport/camera_accumulator.h): per-bin means of counted samples, counts
// as narrow as the samples per pixel allow, and sums that pack and unpack whole. Every expected
// value below is worked out by hand from the samples put in.
#include <catch2/catch.hpp>
#include <algorithm>
#include <cstdint>
#include <vector>

#include "transport/camera_accumulator.h"

using namespace candela;

namespace {

// 360-830 nm in bins of 47 nm: 10 bins.
SpectralBinning tenBins() { return SpectralBinning(360, 830, 47); }

// One pass into pixel (x, y): samples (bin, L) and a radiance total.
void addPass(CameraAccumulator& sums, int x, int y,
             const std::vector<std::pair<int, double>>& samples, double radiance_total) {
    std::vector<double> pass_sum(10, 0.0);
    std::vector<uint32_t> pass_count(10, 0);
    std::vector<int> touched;
    for (const auto& [bin, L] : samples) {
        if (pass_count[bin] == 0) touched.push_back(bin);
        pass_sum[bin] += L;
        ++pass_count[bin];
    }
    std::sort(touched.begin(), touched.end());
    sums.addBins(x, y, touched, pass_sum.data(), pass_count.data());
    for (double s : pass_sum) REQUIRE(s == 0);  // addBins clears what it took
    sums.totals(x, y)[SpectralEstimator::kRadiometric] += radiance_total;
}

}  // namespace

TEST_CASE("bin means: each sample counts once, empty bins interpolated, any count width",
          "[transport][film]") {
    // samples_per_pixel 64, 1000 and 100000: counts of 1, 2 and 4 bytes.
    for (uint64_t samples_per_pixel : {64ull, 1000ull, 100000ull}) {
        INFO("samples per pixel " << samples_per_pixel);
        CameraAccumulator sums(2, 1, tenBins(), samples_per_pixel);
        // Pixel (0, 0), two passes: bin 2 gets 1 and 3 (mean 2), bin 5 gets 4, 5 and 6 (mean 5).
        addPass(sums, 0, 0, {{2, 1.0}, {5, 4.0}}, 6.0);
        addPass(sums, 0, 0, {{2, 3.0}, {5, 5.0}, {5, 6.0}}, 4.0);
        // Pixel (1, 0): nothing at all.
        const Film film = std::move(sums).finish(5);
        const float* s = film.spectral(0, 0);
        CHECK(s[2] == Approx(2.0));
        CHECK(s[5] == Approx(5.0));
        // Between: the straight line from (2, 2) to (5, 5); beyond: the nearest sampled bin.
        CHECK(s[3] == Approx(3.0));
        CHECK(s[4] == Approx(4.0));
        CHECK(s[0] == Approx(2.0));
        CHECK(s[1] == Approx(2.0));
        for (int b = 6; b < 10; ++b) CHECK(s[b] == Approx(5.0));
        // The total is averaged over the spp: (6 + 4) / 5.
        CHECK(film.totals(0, 0)[SpectralEstimator::kRadiometric] == Approx(2.0));
        for (int b = 0; b < 10; ++b) CHECK(film.spectral(1, 0)[b] == 0.0f);
    }
}

TEST_CASE("bin counts: as narrow as the samples per pixel allow, and exact up to there",
          "[transport][film]") {
    CHECK(CameraAccumulator::countBytesFor(255) == 1);
    CHECK(CameraAccumulator::countBytesFor(256) == 2);
    CHECK(CameraAccumulator::countBytesFor(65535) == 2);
    CHECK(CameraAccumulator::countBytesFor(65536) == 4);
    // 255 samples in one bin of a one-byte count: 254 of value 1 and one of 256 average to 2.
    CameraAccumulator sums(1, 1, tenBins(), 255);
    std::vector<std::pair<int, double>> samples(254, {7, 1.0});
    samples.push_back({7, 256.0});
    addPass(sums, 0, 0, samples, 0.0);
    CHECK(std::move(sums).finish(1).spectral(0, 0)[7] == Approx(2.0));
}

TEST_CASE("camera sums pack to width x height x (40 + bins x (4 + count bytes)) and back",
          "[transport][film]") {
    for (uint64_t samples_per_pixel : {64ull, 1000ull, 100000ull}) {
        const size_t count_bytes = CameraAccumulator::countBytesFor(samples_per_pixel);
        CameraAccumulator sums(20, 3, tenBins(), samples_per_pixel);  // tiles 16x3 and 4x3
        addPass(sums, 17, 2, {{0, 2.0}, {9, 8.0}}, 1.0);
        addPass(sums, 3, 1, {{4, 5.0}}, 2.0);
        const std::vector<int> both = {0, 1};
        const std::vector<char> bytes = sums.pack(both);
        CHECK(bytes.size() == 20 * 3 * (40 + 10 * (4 + count_bytes)));
        CHECK(sums.pack({1}).size() == 4 * 3 * (40 + 10 * (4 + count_bytes)));

        CameraAccumulator back(20, 3, tenBins(), samples_per_pixel);
        back.unpack(both, bytes);
        const Film film = std::move(back).finish(1);
        CHECK(film.spectral(17, 2)[0] == 2.0f);
        CHECK(film.spectral(17, 2)[9] == 8.0f);
        CHECK(film.spectral(17, 2)[4] == Approx(2.0 + 6.0 * 4 / 9));  // on the line from 2 to 8
        CHECK(film.spectral(3, 1)[0] == 5.0f);
        CHECK(film.totals(3, 1)[SpectralEstimator::kRadiometric] == 2.0f);
        CHECK_THROWS(CameraAccumulator(20, 3, tenBins(), samples_per_pixel).unpack({0}, bytes));
    }
}

// writeSpectralExr's options (picture_io/spectral_exr.h): every lossless compression, scanlines or
// tiles, any thread count, gives back the very bits written; the writer's buffer estimate
// against a hand computation.
#include <unistd.h>

#include <catch2/catch.hpp>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <random>

#include "picture_io/spectral_exr.h"
#include "spectral/error.h"
#include "support/scratch_dir.h"

using namespace candela;
namespace fs = std::filesystem;

namespace {

fs::path scratch(const std::string& name) {
    return test::processScratchDir("candela-test-io-options") / name;
}

// 37 x 23 pixels (not a multiple of the 16-row Zip chunk, 32-row Piz chunk nor the 16-pixel
// tile), 31 bins of arbitrary finite floats (random bit patterns: every mantissa bit matters),
// one plane with a unit.
SpectralImage randomImage() {
    SpectralImage img(37, 23, SpectralBins::uniform(400.0, 710.0, 10.0), SpectralKind::Emissive);
    std::mt19937 rng(7);
    auto finite = [&] {
        for (;;) {
            const uint32_t bits = static_cast<uint32_t>(rng());
            float f;
            std::memcpy(&f, &bits, sizeof f);
            if (std::isfinite(f)) return f;
        }
    };
    for (float& v : img.spectralData()) v = finite();
    for (float& v : img.addPlane("luminance", "cd.m^-2").values) v = finite();
    return img;
}

bool sameBits(const std::vector<float>& a, const std::vector<float>& b) {
    return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(float)) == 0;
}

}  // namespace

TEST_CASE("every lossless compression, scanlines or tiles, round-trips the bits", "[io]") {
    const SpectralImage img = randomImage();
    const ExrCompression all[] = {ExrCompression::None, ExrCompression::Rle, ExrCompression::Zips,
                                  ExrCompression::Zip, ExrCompression::Piz};
    for (ExrCompression c : all)
        for (int tile : {0, 16})
            for (int threads : {1, 3}) {
                INFO(exrCompressionName(c) << ", tile " << tile << ", threads " << threads);
                SpectralExrWriteOptions o;
                o.compression = c;
                o.tile_size = tile;
                o.threads = threads;
                const fs::path p = scratch("options.exr");
                writeSpectralExr(p.string(), img, o);
                const SpectralImage back = readSpectralExr(p.string());
                CHECK(back.width() == img.width());
                CHECK(back.height() == img.height());
                REQUIRE(back.binCount() == img.binCount());
                // Centres go through the channel names' six decimals.
                for (std::size_t b = 0; b < img.binCount(); ++b)
                    CHECK(back.bins().centre_nm[b] == Approx(img.bins().centre_nm[b]).margin(1e-6));
                CHECK(sameBits(back.spectralData(), img.spectralData()));
                REQUIRE(back.findPlane("luminance") != nullptr);
                CHECK(back.findPlane("luminance")->unit == "cd.m^-2");
                CHECK(sameBits(back.findPlane("luminance")->values, img.planes()[0].values));
                fs::remove(p);
            }
}

TEST_CASE("bad writer options are an IoError and leave no file", "[io]") {
    const SpectralImage img = randomImage();
    const fs::path p = scratch("bad-options.exr");
    SpectralExrWriteOptions o;
    o.compression = ExrCompression::Zip;
    o.zip_level = 0;
    CHECK_THROWS_AS(writeSpectralExr(p.string(), img, o), IoError);
    o.zip_level = 4;
    o.tile_size = -1;
    CHECK_THROWS_AS(writeSpectralExr(p.string(), img, o), IoError);
    CHECK_FALSE(fs::exists(p));
    fs::remove_all(p.parent_path());
}

TEST_CASE("the EXR writer's buffers: 2 chunks per thread, 3 times the chunk", "[io]") {
    SpectralExrWriteOptions o;
    o.threads = 2;
    // 1920 pixels x 478 channels x 4 bytes = 3,671,040 bytes per scanline; x 3 x 4 chunks.
    CHECK(exrWriterBufferBytes(1920, 478, o) == 4ull * 3 * 1920 * 478 * 4);  // None: 1 row
    CHECK(exrWriterBufferBytes(1920, 478, o) == 44052480ull);
    o.compression = ExrCompression::Zip;  // 16 rows
    CHECK(exrWriterBufferBytes(1920, 478, o) == 704839680ull);
    o.compression = ExrCompression::Piz;  // 32 rows
    CHECK(exrWriterBufferBytes(1920, 478, o) == 1409679360ull);
    o.tile_size = 64;  // 64 x 64 pixels whatever the compression
    CHECK(exrWriterBufferBytes(1920, 478, o) == 4ull * 3 * 64 * 64 * 478 * 4);
}

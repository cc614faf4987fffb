// The camera's bin counts drawn again from its wavelengths (transport/camera_wavelengths.h)
// instead of stored (camera_accumulator.h). The reference is the other path through the code:
// the same render with every count stored as the samples arrive
// (SpectralEstimator::accumulateBinMeans), whose films must agree bit for bit.
#include <catch2/catch.hpp>
#include <cstring>
#include <memory>
#include <stdexcept>
#include <vector>

#include "geometry/shape.h"
#include "materials/dielectric.h"
#include "materials/diffuse.h"
#include "transport/camera_accumulator.h"
#include "transport/renderer.h"
#include "transport/scene.h"

using namespace candela;

namespace {

constexpr double kMinNm = 360, kMaxNm = 830;

// A dome whose radiance rises with wavelength over a grey sphere that fills part of the view:
// every sample's radiance differs, so any bin mean with a wrong count shows.
void buildSky(Scene& scene) {
    scene.addLight(std::make_unique<DomeLight>(
        Spectrum::piecewiseLinear({kMinNm, kMaxNm}, {0.5, 3.0}), kMinNm, kMaxNm));
    const Material* grey = scene.addMaterial(std::make_unique<DiffuseMaterial>(
        Spectrum::piecewiseLinear({kMinNm, kMaxNm}, {0.2, 0.8}), kMinNm, kMaxNm));
    scene.addShape(makeSphere({0, 0, -3}, 1.0, false), grey);
    scene.commit();
}

// The film of `passes` passes of spp / passes samples into `sums`.
Film renderInPasses(const Scene& scene, const PerspectiveCamera& camera, const PathSettings& path,
                    int spp, int passes, uint64_t seed, CameraAccumulator sums) {
    for (int k = 0; k < passes; ++k)
        renderCameraPass(scene, camera, path, spp, seed, 1, spp * k / passes,
                         spp * (k + 1) / passes, allTiles(sums), sums);
    return std::move(sums).finish(spp);
}

bool sameBits(const std::vector<float>& a, const std::vector<float>& b) {
    return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(float)) == 0;
}

}  // namespace

TEST_CASE("camera bin counts drawn again give the film of stored counts bit for bit",
          "[transport][film]") {
    Scene scene(SpectralSettings{kMinNm, kMaxNm, 4});
    buildSky(scene);
    REQUIRE_FALSE(scene.terminatesLanes());
    const int side = 12;
    const PerspectiveCamera camera({0, 0, 0}, {0, 0, -1}, {0, 1, 0}, 50, side, side);
    // 1 nm bins: most bins of a pixel are empty (interpolated), some hold 2 or more samples.
    for (double bin_nm : {1.0, 10.0}) {
        for (SamplerKind kind : {SamplerKind::Sobol, SamplerKind::Independent}) {
            for (int spp : {5, 24}) {
                INFO("bins " << bin_nm << " nm, sampler " << int(kind) << ", spp " << spp);
                PathSettings path;
                path.sampler = kind;
                path.max_depth = 3;
                const SpectralBinning binning(kMinNm, kMaxNm, bin_nm);
                const uint64_t seed = 7;
                CameraAccumulator drawn =
                    CameraAccumulator::forScene(side, side, binning, scene, kind, seed, spp);
                REQUIRE(drawn.countBytes() == 0);
                REQUIRE(drawn.recountedFrom() != nullptr);
                Film a = renderInPasses(scene, camera, path, spp, 3, seed, std::move(drawn));
                Film b = renderInPasses(scene, camera, path, spp, 3, seed,
                                        CameraAccumulator(side, side, binning, uint64_t(spp) * 4));
                CHECK(sameBits(a.spectralData(), b.spectralData()));
                CHECK(sameBits(a.totalsData(), b.totalsData()));
                // Not a film of zeros: the dome's 0.5-3 W/m2/sr/nm show through.
                CHECK(a.spectral(0, 0)[0] > 0.4f);
            }
        }
    }
}

TEST_CASE("camera bin counts drawn again: every active lane of every sample once",
          "[transport][film]") {
    // 3 active lanes, 10 samples: 30 wavelengths in all, each in one bin, however they fall.
    Scene scene(SpectralSettings{kMinNm, kMaxNm, 3});
    scene.commit();
    const CameraWavelengths wavelengths(scene.wavelengthSampler(), SamplerKind::Sobol, 3, 10);
    const SpectralBinning binning(kMinNm, kMaxNm, 1);
    for (uint64_t pixel : {0ull, 17ull, 123456ull}) {
        std::vector<uint32_t> counts(binning.count(), 0);
        wavelengths.addBinCounts(pixel, 10, binning, counts.data());
        uint32_t total = 0;
        for (uint32_t c : counts) total += c;
        CHECK(total == 30);
        // A first pass of 4 samples counts 12 of them.
        std::vector<uint32_t> first(binning.count(), 0);
        wavelengths.addBinCounts(pixel, 4, binning, first.data());
        total = 0;
        for (int b = 0; b < binning.count(); ++b) {
            total += first[b];
            CHECK(first[b] <= counts[b]);
        }
        CHECK(total == 12);
    }
}

TEST_CASE("a dispersive scene keeps stored bin counts, others store none", "[transport][film]") {
    Scene plain(SpectralSettings{kMinNm, kMaxNm, 4});
    buildSky(plain);
    Scene dispersive(SpectralSettings{kMinNm, kMaxNm, 4});
    // n from 1.53 at 360 nm to 1.51 at 830 nm: the index varies with wavelength.
    const Material* glass = dispersive.addMaterial(std::make_unique<DielectricMaterial>(
        constantTexture(Spectrum::piecewiseLinear({kMinNm, kMaxNm}, {1.53, 1.51}), kMinNm, kMaxNm),
        1.0, TrowbridgeReitz(0, 0), nullptr, std::nullopt));
    dispersive.addShape(makeSphere({0, 0, -3}, 1.0, false), glass);
    dispersive.commit();
    REQUIRE(dispersive.terminatesLanes());

    const SpectralBinning binning(kMinNm, kMaxNm, 10);  // 47 bins
    // 20 x 3 pixels: 60 x (5 double totals + 47 float sums) = 60 x 228 bytes when drawn again;
    // 16 spp x 4 lanes = 64 samples a pixel: one more byte a bin when stored, 60 x 275.
    const CameraAccumulator a =
        CameraAccumulator::forScene(20, 3, binning, plain, SamplerKind::Sobol, 1, 16);
    const CameraAccumulator b =
        CameraAccumulator::forScene(20, 3, binning, dispersive, SamplerKind::Sobol, 1, 16);
    CHECK(a.countBytes() == 0);
    CHECK(b.countBytes() == 1);
    CHECK(b.recountedFrom() == nullptr);
    CHECK(a.pack(allTiles(a)).size() == 60 * 228);
    CHECK(b.pack(allTiles(b)).size() == 60 * 275);

    // Counts drawn again with other draws than the render's would be wrong: refused.
    const PerspectiveCamera camera({0, 0, 0}, {0, 0, -1}, {0, 1, 0}, 50, 20, 3);
    CameraAccumulator c =
        CameraAccumulator::forScene(20, 3, binning, plain, SamplerKind::Sobol, 1, 16);
    CHECK_THROWS_AS(renderCameraPass(plain, camera, PathSettings{}, 16, 2, 1, 0, 8, allTiles(c), c),
                    std::logic_error);
}

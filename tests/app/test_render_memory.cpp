// `render` estimates the memory it needs before it starts and refuses (exit 2, nothing written)
// when the machine cannot give it (app/memory_estimate.h): the estimate against a hand
// computation, the /proc and cgroup parsers on sample texts, and the refusal end to end.
#include <catch2/catch.hpp>
#include <climits>
#include <fstream>
#include <nlohmann/json.hpp>

#include "app/memory_estimate.h"
#include "cli_harness.h"

using namespace candela;
using namespace candela::test;
using Catch::Matchers::Contains;

TEST_CASE("the render memory estimate is pixels + geometry + writer + fixed, by hand", "[app]") {
    // 1920 * 1080 = 2,073,600 pixels. Counts drawn again (no dispersion): 4 bytes * 470 bins
    // + 60 = 1,940 bytes: 2,073,600 * 1,940 = 4,022,784,000 bytes.
    const RenderMemoryEstimate e = estimateRenderMemory(1920, 1080, 470, 64, false, 1000, 12345);
    CHECK(e.pixels_bytes == 4022784000ull);
    CHECK(e.geometry_bytes == 1000 * 400ull);      // 400 bytes per triangle
    CHECK(e.fixed_bytes == 160ull * 1024 * 1024);  // 167,772,160
    CHECK(e.writer_bytes == 12345);
    // 4,022,784,000 + 400,000 + 167,772,160 + 12,345
    CHECK(e.total() == 4190968505ull);
    // Stored counts (a dispersive scene): 16 spp x 4 lanes = 64 samples, one-byte counts, so
    // 5 bytes * 470 bins + 60 = 2,410 bytes: 2,073,600 * 2,410 = 4,997,376,000 bytes.
    CHECK(estimateRenderMemory(1920, 1080, 470, 64, true, 0, 0).pixels_bytes == 4997376000ull);
    // 10 nm bins: 4 * 47 + 60 = 248 bytes: 2,073,600 * 248 = 514,252,800 bytes of pixels;
    // with counts 5 * 47 + 60 = 295 bytes: 611,712,000.
    CHECK(estimateRenderMemory(1920, 1080, 47, 64, false, 0, 0).pixels_bytes == 514252800ull);
    CHECK(estimateRenderMemory(1920, 1080, 47, 64, true, 0, 0).pixels_bytes == 611712000ull);
    // Stored counts widen with the samples a pixel holds: 255 fit in a byte, 256 need two, 65536
    // four. One pixel, 10 bins: 10 * (4 + c) + 60 bytes; drawn again, 10 * 4 + 60 at any spp.
    CHECK(estimateRenderMemory(1, 1, 10, 255, true, 0, 0).pixels_bytes == 110);
    CHECK(estimateRenderMemory(1, 1, 10, 256, true, 0, 0).pixels_bytes == 120);
    CHECK(estimateRenderMemory(1, 1, 10, 65535, true, 0, 0).pixels_bytes == 120);
    CHECK(estimateRenderMemory(1, 1, 10, 65536, true, 0, 0).pixels_bytes == 140);
    CHECK(estimateRenderMemory(1, 1, 10, 65536, false, 0, 0).pixels_bytes == 100);
}

TEST_CASE("the render memory estimate saturates instead of wrapping", "[app]") {
    const RenderMemoryEstimate e =
        estimateRenderMemory(65536, 65536, INT_MAX, ~0ull, true, ~0ull, ~0ull);
    CHECK(e.pixels_bytes == ~0ull);
    CHECK(e.total() == ~0ull);
}

TEST_CASE("MemAvailable and VmRSS are read from /proc texts, in bytes", "[app]") {
    const std::string meminfo =
        "MemTotal:       24683500 kB\n"
        "MemFree:        23989384 kB\n"
        "MemAvailable:   24145464 kB\n"
        "Buffers:            6824 kB\n";
    // 24,145,464 KiB * 1024 = 24,724,955,136 bytes
    CHECK(parseMemAvailable(meminfo) == std::optional<uint64_t>(24724955136ull));
    CHECK_FALSE(parseMemAvailable("MemTotal: 100 kB\nMemFree: 50 kB\n").has_value());
    CHECK_FALSE(parseMemAvailable("MemAvailable: lots kB\n").has_value());
    CHECK_FALSE(parseMemAvailable("MemAvailableSoon: 5 kB\n").has_value());

    const std::string status = "Name:\tcandela\nVmPeak:\t  200000 kB\nVmRSS:\t  140224 kB\n";
    CHECK(parseVmRss(status) == std::optional<uint64_t>(140224ull * 1024));
}

TEST_CASE("cgroup headroom is limit minus usage, none without a limit", "[app]") {
    CHECK(cgroupHeadroom("1073741824\n", "536870912\n") == std::optional<uint64_t>(536870912));
    CHECK(cgroupHeadroom("1000\n", "4000\n") == std::optional<uint64_t>(0));
    CHECK_FALSE(cgroupHeadroom("max\n", "536870912\n").has_value());                  // v2
    CHECK_FALSE(cgroupHeadroom("9223372036854771712\n", "411025408\n").has_value());  // v1
    CHECK_FALSE(cgroupHeadroom("", "1\n").has_value());
}

TEST_CASE("the refusal compares what is still to come with what is available", "[app]") {
    const RenderMemoryEstimate e = estimateRenderMemory(1920, 1080, 470, 64, true, 0, 0);  // 5.17 GB
    const AvailableMemory three_GB{3000000000ull, "MemAvailable in /proc/meminfo"};
    const auto m = memoryRefusal("scene.json", 1920, 1080, 470, e, 0, three_GB);
    REQUIRE(m.has_value());
    CHECK_THAT(*m, Contains("scene.json"));
    CHECK_THAT(*m, Contains("5.17 GB"));  // the estimate
    CHECK_THAT(*m, Contains("5 GB for 1920x1080 pixels x (5 x 470 bins + 60) bytes"));
    CHECK_THAT(*m, Contains("only 3 GB is available (MemAvailable in /proc/meminfo)"));
    CHECK_THAT(*m, Contains("camera.width"));
    CHECK_THAT(*m, Contains("outputs.spectral_bin_nm"));
    CHECK_FALSE(memoryRefusal("s", 1920, 1080, 470, e, 0, {9000000000ull, "x"}).has_value());

    // What the process already holds (the loaded scene, its BVH) is part of the estimate and no
    // longer in MemAvailable. With 10 million triangles (4 GB) the estimate is 9.17 GB:
    const RenderMemoryEstimate big = estimateRenderMemory(1920, 1080, 470, 64, true, 10000000, 0);
    REQUIRE(big.total() == 4997376000ull + 4000000000ull + 167772160ull);
    const AvailableMemory eight_and_a_half_GB{8500000000ull, "MemAvailable in /proc/meminfo"};
    CHECK(memoryRefusal("s", 1920, 1080, 470, big, 0, eight_and_a_half_GB).has_value());
    // 3.8 GB of it resident: 5.37 GB still to come fits in 8.5 GB.
    CHECK_FALSE(
        memoryRefusal("s", 1920, 1080, 470, big, 3800000000ull, eight_and_a_half_GB).has_value());
    // The pixels are never resident yet: whatever the process holds, 5 GB of them do not fit
    // in 3 GB.
    CHECK(memoryRefusal("s", 1920, 1080, 470, big, 9000000000ull, three_GB).has_value());
}

TEST_CASE("render refuses a camera too large for the machine: exit 2, nothing written", "[app]") {
    TempDir dir;
    std::ifstream in(fixture("tiny.json"));
    nlohmann::json scene = nlohmann::json::parse(in);
    // 65536 x 65536 (the largest the loader takes) at 1 nm, 4 spp, no dispersion (counts drawn
    // again): 4.3e9 pixels x (4 x 470 + 60 = 1,940 bytes) = 8.33 TB.
    scene["camera"]["width"] = 65536;
    scene["camera"]["height"] = 65536;
    scene["outputs"]["spectral_bin_nm"] = 1;
    std::ofstream(dir.work / "tiny.json") << scene.dump(2);
    fs::copy_file(fixture("quad.obj"), dir.work / "quad.obj");
    const auto before = listing(dir.work);

    const Run r = cli("render tiny.json --quiet", dir);
    CHECK(r.exit_code == 2);
    CHECK(lineCount(r.err) == 1);
    CHECK_THAT(r.err, Contains("tiny.json"));
    CHECK_THAT(r.err, Contains("8.33 TB"));
    CHECK_THAT(r.err, Contains("65536x65536 pixels x (4 x 470 bins + 60) bytes"));
    CHECK_THAT(r.err, Contains("is available"));
    CHECK_THAT(r.err, Contains("outputs.spectral_bin_nm"));
    CHECK(r.out.empty());
    CHECK(listing(dir.work) == before);  // no EXR, PNG, sensor JSON, nor a temporary
}

TEST_CASE("the sensor points' memory: points x (3000 + 40 bins) bytes", "[app]") {
    // 2960 + 38 bins bytes measured per point (memory_estimate.h), rounded up.
    const RenderMemoryEstimate e = estimateRenderMemory(0, 0, 47, 64, false, 0, 0, 1000);
    CHECK(e.sensors_bytes == 1000ull * (3000 + 40 * 47));
    CHECK(e.pixels_bytes == 0);
    CHECK(e.total() == e.sensors_bytes + kFixedOverheadBytes);
}

TEST_CASE("render and measure refuse a sensor grid too large for the machine: exit 2", "[app]") {
    // 4096 x 4096 points (the largest grid the loader takes) at the narrowest bins, 10 000:
    // 1.68e7 x (3000 + 40 x 10 000) = 6.76 TB, beyond any machine CI runs on. (At 10 nm a
    // 512 x 512 grid took 1.2 GB, and a 4096 x 4096 one grew until it was killed.)
    TempDir dir;
    std::ifstream in(fixture("tiny.json"));
    nlohmann::json scene = nlohmann::json::parse(in);
    scene.erase("camera");
    scene["sensors"][0]["grid"]["nu"] = 4096;
    scene["sensors"][0]["grid"]["nv"] = 4096;
    scene["outputs"]["spectral_bin_nm"] = 0.047;
    std::ofstream(dir.work / "grid.json") << scene.dump(2);
    fs::copy_file(fixture("quad.obj"), dir.work / "quad.obj");
    const auto before = listing(dir.work);
    for (const char* command : {"render grid.json --quiet", "measure grid.json"}) {
        INFO(command);
        const Run r = cli(command, dir);
        INFO(r.err);
        CHECK(r.exit_code == 2);
        CHECK(lineCount(r.err) == 1);
        CHECK_THAT(r.err, Contains("grid.json") && Contains("6.76 TB for the sensor points") &&
                              Contains("grid nu, nv"));
        CHECK(r.out.empty());
        CHECK(listing(dir.work) == before);
    }
}

#include "app/memory_estimate.h"

#include <cstdio>
#include <fstream>
#include <limits>
#include <sstream>
#include <vector>

#include "geometry/shape.h"
#include "picture_io/spectral_exr.h"
#include "scene_io/scene_loader.h"
#include "spectral/error.h"
#include "transport/camera_accumulator.h"
#include "transport/scene.h"
#include "transport/spectral_estimator.h"

namespace candela {
namespace {

constexpr uint64_t kMax = std::numeric_limits<uint64_t>::max();

uint64_t mul(uint64_t a, uint64_t b) { return (b != 0 && a > kMax / b) ? kMax : a * b; }
uint64_t add(uint64_t a, uint64_t b) { return a > kMax - b ? kMax : a + b; }

std::optional<std::string> readText(const std::string& path) {
    std::ifstream in(path);
    if (!in) return std::nullopt;
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

// A decimal count, surrounding white space allowed.
std::optional<uint64_t> parseCount(const std::string& text) {
    std::size_t i = text.find_first_not_of(" \t\n");
    if (i == std::string::npos || text[i] < '0' || text[i] > '9') return std::nullopt;
    uint64_t v = 0;
    for (; i < text.size() && text[i] >= '0' && text[i] <= '9'; ++i) {
        const uint64_t digit = static_cast<uint64_t>(text[i] - '0');
        if (v > (kMax - digit) / 10) return std::nullopt;
        v = v * 10 + digit;
    }
    if (text.find_first_not_of(" \t\n", i) != std::string::npos) return std::nullopt;
    return v;
}

// "<key>:   <N> kB" in /proc/meminfo or /proc/self/status, in bytes.
std::optional<uint64_t> parseKilobyteField(const std::string& text, const std::string& key) {
    std::istringstream in(text);
    for (std::string line; std::getline(in, line);) {
        if (line.rfind(key + ":", 0) != 0) continue;
        std::string rest = line.substr(key.size() + 1);
        const std::size_t unit = rest.rfind("kB");
        if (unit == std::string::npos) return std::nullopt;
        const auto kB = parseCount(rest.substr(0, unit));
        if (!kB) return std::nullopt;
        return mul(*kB, 1024);  // the kernel's "kB" is KiB
    }
    return std::nullopt;
}

// The cgroup v2 folder of this process ("0::/path" in /proc/self/cgroup), under /sys/fs/cgroup.
std::string cgroupV2Folder() {
    const auto text = readText("/proc/self/cgroup");
    if (!text) return "/sys/fs/cgroup";
    std::istringstream in(*text);
    for (std::string line; std::getline(in, line);)
        if (line.rfind("0::", 0) == 0) return "/sys/fs/cgroup" + line.substr(3);
    return "/sys/fs/cgroup";
}

}  // namespace

uint64_t RenderMemoryEstimate::total() const {
    return add(add(add(pixels_bytes, writer_bytes), add(geometry_bytes, fixed_bytes)),
               sensors_bytes);
}

RenderMemoryEstimate estimateRenderMemory(int width, int height, int bins,
                                          uint64_t samples_per_pixel, bool stores_bin_counts,
                                          uint64_t triangles, uint64_t writer_bytes,
                                          uint64_t sensor_points) {
    RenderMemoryEstimate e;
    e.bytes_per_bin =
        sizeof(float) +
        (stores_bin_counts ? CameraAccumulator::countBytesFor(samples_per_pixel) : 0);
    const uint64_t pixels = mul(static_cast<uint64_t>(width), static_cast<uint64_t>(height));
    const uint64_t bytes =
        add(mul(e.bytes_per_bin, static_cast<uint64_t>(bins)), kBytesPerPixelBesidesBins);
    e.pixels_bytes = mul(pixels, bytes);
    e.writer_bytes = writer_bytes;
    e.geometry_bytes = mul(triangles, kGeometryBytesPerTriangle);
    e.fixed_bytes = kFixedOverheadBytes;
    e.sensors_bytes = mul(sensor_points, add(kSensorPointBytes,
                                             mul(kSensorBytesPerBin, static_cast<uint64_t>(bins))));
    return e;
}

uint64_t triangleCount(const Scene& scene) {
    uint64_t n = 0;
    for (std::size_t i = 0; i < scene.shapeCount(); ++i)
        if (const TriangleMesh* mesh = scene.shape(static_cast<unsigned>(i)).shape->triangles())
            n += mesh->indices.size() / 3;
    return n;
}

std::optional<uint64_t> parseMemAvailable(const std::string& proc_meminfo) {
    return parseKilobyteField(proc_meminfo, "MemAvailable");
}

std::optional<uint64_t> parseVmRss(const std::string& proc_self_status) {
    return parseKilobyteField(proc_self_status, "VmRSS");
}

std::optional<uint64_t> cgroupHeadroom(const std::string& limit, const std::string& usage) {
    const auto l = parseCount(limit);  // "max\n" (v2, no limit) is not a number
    const auto u = parseCount(usage);
    // cgroup v1 reports "no limit" as the largest page-aligned signed 64-bit value.
    if (!l || !u || *l >= (1ull << 62)) return std::nullopt;
    return *l > *u ? *l - *u : 0;
}

std::optional<AvailableMemory> availableMemory() {
    const auto meminfo = readText("/proc/meminfo");
    const auto mem_available = meminfo ? parseMemAvailable(*meminfo) : std::nullopt;
    if (!mem_available) return std::nullopt;
    AvailableMemory a{*mem_available, "MemAvailable in /proc/meminfo"};
    struct Limit {
        std::string limit, usage, source;
    };
    const std::string v2 = cgroupV2Folder();
    const Limit limits[] = {
        {v2 + "/memory.max", v2 + "/memory.current", "cgroup memory.max - memory.current"},
        {"/sys/fs/cgroup/memory/memory.limit_in_bytes",
         "/sys/fs/cgroup/memory/memory.usage_in_bytes",
         "cgroup memory.limit_in_bytes - memory.usage_in_bytes"}};
    for (const Limit& l : limits) {
        const auto limit = readText(l.limit), usage = readText(l.usage);
        if (!limit || !usage) continue;
        const auto headroom = cgroupHeadroom(*limit, *usage);
        if (headroom && *headroom < a.bytes) a = {*headroom, l.source};
    }
    return a;
}

uint64_t residentBytes() {
    const auto status = readText("/proc/self/status");
    const auto rss = status ? parseVmRss(*status) : std::nullopt;
    return rss.value_or(0);
}

std::string formatBytes(uint64_t bytes) {
    const char* units[] = {"B", "kB", "MB", "GB", "TB", "PB", "EB"};
    double v = static_cast<double>(bytes);
    int u = 0;
    while (v >= 1000.0 && u < 6) v /= 1000.0, ++u;
    char buf[32];
    std::snprintf(buf, sizeof buf, u == 0 ? "%.0f %s" : "%.3g %s", v, units[u]);
    return buf;
}

std::optional<std::string> memoryRefusal(const std::string& what, int width, int height, int bins,
                                         const RenderMemoryEstimate& estimate,
                                         uint64_t resident_bytes,
                                         const AvailableMemory& available) {
    const uint64_t total = estimate.total();
    uint64_t still_needed = total > resident_bytes ? total - resident_bytes : 0;
    if (still_needed < estimate.pixels_bytes) still_needed = estimate.pixels_bytes;
    if (still_needed <= available.bytes) return std::nullopt;
    char size[96];
    std::snprintf(size, sizeof size, "%dx%d pixels x (%llu x %d bins + %llu) bytes", width, height,
                  static_cast<unsigned long long>(estimate.bytes_per_bin), bins,
                  static_cast<unsigned long long>(kBytesPerPixelBesidesBins));
    std::vector<std::string> terms;
    if (width > 0 && height > 0)
        terms.push_back(formatBytes(estimate.pixels_bytes) + " for " + size);
    if (estimate.writer_bytes)
        terms.push_back(formatBytes(estimate.writer_bytes) + " for the EXR writer");
    if (estimate.sensors_bytes)
        terms.push_back(formatBytes(estimate.sensors_bytes) + " for the sensor points");
    terms.push_back(formatBytes(estimate.geometry_bytes) + " for the geometry");
    terms.push_back(formatBytes(estimate.fixed_bytes) + " for the program");
    std::string m = what + ": the render needs about " + formatBytes(total) + " of memory (";
    for (size_t i = 0; i < terms.size(); ++i) m += (i ? ", " : "") + terms[i];
    if (resident_bytes) m += "; " + formatBytes(resident_bytes) + " of it already in use";
    m += ") but only " + formatBytes(available.bytes) + " is available (" + available.source +
         "): render fewer pixels (camera.width, camera.height) or sensor points (grid nu, nv), "
         "or wider bins (outputs.spectral_bin_nm)";
    return m;
}

uint64_t sensorPointCount(const std::vector<SensorSpec>& sensors) {
    uint64_t n = 0;
    for (const SensorSpec& s : sensors)
        n += s.type == SensorSpec::Type::Radiance ? 1 : static_cast<uint64_t>(s.points.size());
    return n;
}

void checkRunMemory(const LoadedScene& scene, const std::string& what, int spp,
                    const SpectralExrWriteOptions* exr_options) {
    const auto available = availableMemory();
    if (!available) return;  // no /proc/meminfo: nothing to compare with
    const int bins =
        SpectralBinning(scene.spectral.min_nm, scene.spectral.max_nm, scene.outputs.spectral_bin_nm)
            .count();
    const int width = scene.camera ? scene.camera->width : 0;
    const int height = scene.camera ? scene.camera->height : 0;
    // The EXR holds the bins and the image's 8 planes.
    const uint64_t writer_bytes =
        !scene.camera || scene.outputs.exr.empty() || !exr_options
            ? 0
            : exrWriterBufferBytes(width, static_cast<std::size_t>(bins) + 8, *exr_options);
    const uint64_t samples_per_pixel =
        static_cast<uint64_t>(spp) * scene.scene->wavelengthSampler().activeLanes();
    const RenderMemoryEstimate estimate = estimateRenderMemory(
        width, height, bins, samples_per_pixel, scene.scene && scene.scene->terminatesLanes(),
        scene.scene ? triangleCount(*scene.scene) : 0, writer_bytes,
        sensorPointCount(scene.sensors));
    if (const auto refusal =
            memoryRefusal(what, width, height, bins, estimate, residentBytes(), *available))
        throw InputError(*refusal);
}

}  // namespace candela

// How much memory a `render` needs, how much the machine can give it, and the refusal when the
// first exceeds the second (exit 2 before any work, rather than an out-of-memory kill after an
// hour or a machine that swaps).
//
// The estimate, in bytes, is the sum of four terms:
//   pixels    W * H * (2 * bins + 15) * 4: per pixel, the progressive sums of
//             transport/camera_accumulator.h (2 * bins floats, sums and weights, and 5 double
//             totals = 10 floats) plus, while they become the film, its 5 float totals. The
//             image that follows (bins + 5 totals + 8 planes) reuses the bin sums' buffer and
//             is smaller;
//   writer    what the EXR writer holds while it compresses (exrWriterBufferBytes: a few chunks
//             of rows of every channel per thread; 0 when no EXR is written);
//   geometry  kGeometryBytesPerTriangle per scene triangle: reading the OBJ, the mesh's arrays
//             and Embree's BVH over them (measured: an 8x8 render of a scene with a grid of
//             0.5 or 2 million triangles peaks 164 MiB or 758 MiB above the same scene with 2,
//             i.e. 345 and 398 bytes per triangle);
//   fixed     kFixedOverheadBytes: the program, its libraries, tables and threads (an 8x8 render
//             of a 2-triangle scene peaks at 137 MiB resident);
//   sensors   points * (kSensorPointBytes + kSensorBytesPerBin * bins): each sensor point's sums
//             and results and its share of the sensor JSON, as a tree and as text (measured: a
//             256 x 256 irradiance grid and no camera peaks 279 MiB above a 64 x 64 one at 47
//             bins, 1.19 GiB at 470: 4.64 and 20.4 KiB a point, so about 2960 + 38 bins bytes).
// Bins are SpectralBinning's count, round((max_nm - min_nm) / spectral_bin_nm), at least 1.
//
// Available memory is MemAvailable from /proc/meminfo (the kernel's estimate of what can be
// allocated without swapping), lowered to the cgroup's headroom when the process runs in a
// cgroup with a limit: v2 memory.max - memory.current, or v1 memory.limit_in_bytes -
// memory.usage_in_bytes.
//
// The scene is loaded (meshes read, BVH built) before the check, so part of the estimate is
// already resident and already missing from MemAvailable; the check therefore compares what is
// still to come, estimate - resident (VmRSS), and never less than the pixels, with what is
// available.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace candela {

class Scene;
struct LoadedScene;
struct SensorSpec;
struct SpectralExrWriteOptions;

inline constexpr uint64_t kGeometryBytesPerTriangle = 400;
inline constexpr uint64_t kFixedOverheadBytes = 160ull << 20;  // 160 MiB
// Bytes per pixel: per bin a float sum, and a count of 1, 2 or 4 bytes only where the scene
// disperses (camera_accumulator.h), and 60 besides: 5 double totals and the film's 5 float totals.
inline constexpr uint64_t kBytesPerPixelBesidesBins = 60;
inline constexpr uint64_t kSensorPointBytes = 3000;
inline constexpr uint64_t kSensorBytesPerBin = 40;

struct RenderMemoryEstimate {
    uint64_t pixels_bytes = 0;
    uint64_t writer_bytes = 0;
    uint64_t geometry_bytes = 0;
    uint64_t fixed_bytes = 0;
    uint64_t sensors_bytes = 0;
    uint64_t bytes_per_bin = 0;  // of the pixels' progressive sums
    uint64_t total() const;
};

// samples_per_pixel: spp x wavelength lanes (sets the width of the bins' counts, if
// stores_bin_counts: CameraAccumulator::forScene keeps them for scenes that terminate lanes).
// Products saturate at UINT64_MAX instead of wrapping.
RenderMemoryEstimate estimateRenderMemory(int width, int height, int bins,
                                          uint64_t samples_per_pixel, bool stores_bin_counts,
                                          uint64_t triangles, uint64_t writer_bytes,
                                          uint64_t sensor_points = 0);

// Triangles of the scene's meshes and rectangles (spheres and disks are analytic: none).
uint64_t triangleCount(const Scene& scene);

// The parsers take the files' text (so tests can give them samples); nullopt when the field is
// absent or unreadable.
std::optional<uint64_t> parseMemAvailable(const std::string& proc_meminfo);  // "MemAvailable: N kB"
std::optional<uint64_t> parseVmRss(const std::string& proc_self_status);     // "VmRSS: N kB"
// Limit minus usage, both in bytes; nullopt when the limit is "max" (v2) or unset (v1 reports
// a number near 2^63), or a value is unreadable. Usage above the limit gives 0.
std::optional<uint64_t> cgroupHeadroom(const std::string& limit, const std::string& usage);

struct AvailableMemory {
    uint64_t bytes = 0;
    std::string source;  // "MemAvailable", "cgroup memory.max - memory.current", ...
};
// From this machine's /proc and /sys/fs/cgroup; nullopt if /proc/meminfo cannot be read.
std::optional<AvailableMemory> availableMemory();
// This process's resident bytes now (VmRSS), 0 if unknown.
uint64_t residentBytes();

// "11.6 GB" (decimal units, three significant digits).
std::string formatBytes(uint64_t bytes);

// The refusal message, or nullopt when the render fits: estimate - resident (at least the
// pixels) against available. `what` names the scene; the message says the estimate and its
// terms, what is available, and what to change.
std::optional<std::string> memoryRefusal(const std::string& what, int width, int height, int bins,
                                         const RenderMemoryEstimate& estimate,
                                         uint64_t resident_bytes, const AvailableMemory& available);

// Irradiance points plus radiance sensors (one point each).
uint64_t sensorPointCount(const std::vector<SensorSpec>& sensors);

// Refuses (InputError, exit 2) before any work when the camera's film, the EXR writer (with
// exr_options; none for `measure`) and the sensors would not fit in the memory available.
void checkRunMemory(const LoadedScene& scene, const std::string& what, int spp,
                    const SpectralExrWriteOptions* exr_options);

}  // namespace candela

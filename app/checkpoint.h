// Checkpoint files (SPEC.md section 8): everything a render or measurement needs to go on -
// the camera's and the sensors' running sums (transport/camera_accumulator.h, sensor.h), the
// pass reached - and what it must match to go on: the Candela and file-format versions, a hash
// of the scene file's bytes, and every option that changes the samples (spp, seed, sampler,
// depth, wavelengths, bins, image size, sensors and their spp, passes).
//
// Layout: a text header of "key value" lines ending in "end\n", then the camera bytes and the
// sensor bytes (sizes in the header), then a 64-bit hash of everything before it, so a truncated
// or damaged file is refused, never half-read. Written through AtomicFile: a kill at any moment
// leaves the previous checkpoint or the new one, never a mixture.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace candela {

struct Checkpoint {
    // Identity: every entry must be equal for a run to go on from this checkpoint.
    std::map<std::string, std::string> identity;
    int pass = 0;     // passes done
    int passes = 0;   // of the plan
    std::vector<char> camera_sums, sensor_sums;
};

// FNV-1a-style 64-bit hash of a file's bytes, as 16 hex digits (IoError if unreadable).
std::string fileHash(const std::string& path);
// The same hash of a string's bytes.
std::string textHash(const std::string& text);

// Writes atomically; IoError if it cannot.
void writeCheckpoint(const std::string& path, const Checkpoint& checkpoint);
// Reads and verifies the hash and format; InputError "<path>: ..." on a file that is not a
// whole checkpoint of this format version.
Checkpoint readCheckpoint(const std::string& path);
// InputError naming the first identity entry that differs ("<path>: the checkpoint is of
// another scene" or "... spp 64 in the checkpoint, 128 in this run"); nothing if all match.
void checkSameRun(const std::string& path, const Checkpoint& from_file,
                  const std::map<std::string, std::string>& this_run);

}  // namespace candela

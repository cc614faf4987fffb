// Atomic file output (SPEC.md section 2: on failure no output file is left half-written).
//
// An AtomicFile hands out a temporary path in the same folder as the target; the caller writes
// the whole file there, then commit() renames it over the target (rename(2) is atomic within a
// file system, and the same folder guarantees the same file system). If commit() is never
// reached - an exception, an early return - the destructor removes the temporary.
#pragma once

#include <filesystem>
#include <string>

namespace candela {

// Removes the temporaries ".<name>.<pid>.<n>.tmp" that processes no longer alive left in
// `folder` (a SIGKILL during a write leaves its temporary behind; the next run into the folder
// clears it). Scans each folder once per process; returns how many it removed. AtomicFile calls
// it for its folder.
int removeStaleTemporaries(const std::filesystem::path& folder);

class AtomicFile {
  public:
    // Throws IoError if the target's folder does not exist.
    explicit AtomicFile(std::filesystem::path target);
    ~AtomicFile();
    AtomicFile(const AtomicFile&) = delete;
    AtomicFile& operator=(const AtomicFile&) = delete;

    // Where to write: "<folder>/.<name>.<pid>.<n>.tmp".
    const std::filesystem::path& tempPath() const { return temp_; }
    const std::filesystem::path& target() const { return target_; }
    // Renames the temporary onto the target (IoError on failure; the temporary is removed).
    void commit();

  private:
    std::filesystem::path target_, temp_;
    bool committed_ = false;
};

}  // namespace candela

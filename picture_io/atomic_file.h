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

// Removes the temporaries of `target_name` that processes of this host no longer alive left in
// `folder`: ".<target_name>.<host>.<pid>.<n>.tmp" (a SIGKILL during a write leaves its temporary
// behind; the next run writing that file clears it). Nothing else is touched: not other files'
// temporaries, not another host's (a folder shared by the nodes of a cluster), not a user's own
// ".something.12.0.tmp". Scans each (folder, name) once per process; returns how many it removed.
// AtomicFile calls it for its target.
int removeStaleTemporaries(const std::filesystem::path& folder, const std::string& target_name);

// This host as temporaries name it: the host name if it is at most 16 letters, digits and '-',
// else 8 hex digits of its hash (a long cluster node name would cost the file name its bytes).
const std::string& temporaryHostTag();
// The longest temporary name AtomicFile may make for a target named `target_name`, in bytes:
// what must fit the file system's limit on a name (checked before the work, app/output_targets).
size_t longestTemporaryName(const std::string& target_name);

// Unlinks the temporaries of the AtomicFiles alive right now: for a signal handler about to end
// the process (app/signals.cpp), which would otherwise leave a half-written temporary, up to
// gigabytes, until the next run. Async-signal-safe (unlink(2) on paths kept ready).
void removeLiveTemporariesForSignal();

class AtomicFile {
  public:
    // Throws IoError if the target's folder does not exist.
    explicit AtomicFile(std::filesystem::path target);
    ~AtomicFile();
    AtomicFile(const AtomicFile&) = delete;
    AtomicFile& operator=(const AtomicFile&) = delete;

    // Where to write: "<folder>/.<name>.<host>.<pid>.<n>.tmp".
    const std::filesystem::path& tempPath() const { return temp_; }
    const std::filesystem::path& target() const { return target_; }
    // Renames the temporary onto the target (IoError on failure; the temporary is removed).
    void commit();

  private:
    std::filesystem::path target_, temp_;
    bool committed_ = false;
    int live_slot_ = -1;  // its slot in the table removeLiveTemporariesForSignal reads
};

}  // namespace candela

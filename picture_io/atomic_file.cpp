#include "picture_io/atomic_file.h"

#include <signal.h>
#include <unistd.h>

#include <atomic>
#include <cctype>
#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <mutex>
#include <set>
#include <string>
#include <system_error>

#include "spectral/error.h"

namespace candela {

namespace fs = std::filesystem;

const std::string& temporaryHostTag() {
    static const std::string tag = [] {
        char buffer[256] = {};
        const std::string h = ::gethostname(buffer, sizeof buffer - 1) == 0 ? buffer : "";
        bool plain = !h.empty() && h.size() <= 16;
        for (char c : h) plain = plain && (std::isalnum(static_cast<unsigned char>(c)) || c == '-');
        if (plain) return h;
        uint32_t x = 2166136261u;  // FNV-1a
        for (char c : h) x = (x ^ static_cast<unsigned char>(c)) * 16777619u;
        char hex[9];
        std::snprintf(hex, sizeof hex, "%08x", x);
        return std::string(hex);
    }();
    return tag;
}

size_t longestTemporaryName(const std::string& target_name) {
    // "." name "." host "." pid "." counter ".tmp", pid and counter at most 10 digits each.
    return 1 + target_name.size() + 1 + temporaryHostTag().size() + 1 + 10 + 1 + 10 + 4;
}

namespace {

// The temporaries being written, for removeLiveTemporariesForSignal: slot i holds a path while
// g_live_state[i] is 2 (0 free, 1 being filled or emptied), so a handler never reads a path half
// written. Lock-free atomics are async-signal-safe; a file beyond the slots is not cleaned.
constexpr int kLiveSlots = 64;
constexpr size_t kLivePathBytes = 4096;
std::atomic<int> g_live_state[kLiveSlots];
char g_live_path[kLiveSlots][kLivePathBytes];

int claimLiveSlot(const fs::path& temp) {
    const std::string p = fs::absolute(temp).string();
    if (p.size() >= kLivePathBytes) return -1;
    for (int i = 0; i < kLiveSlots; ++i) {
        int free_slot = 0;
        if (!g_live_state[i].compare_exchange_strong(free_slot, 1)) continue;
        std::memcpy(g_live_path[i], p.c_str(), p.size() + 1);
        g_live_state[i].store(2);
        return i;
    }
    return -1;
}

// Frees a slot unless a handler is unlinking its path right now (then the process is ending).
void releaseLiveSlot(int slot) {
    int full = 2;
    if (slot >= 0) g_live_state[slot].compare_exchange_strong(full, 0);
}

// True unless the process is known to be gone (kill(pid, 0) fails with ESRCH).
bool processAlive(long pid) { return !(::kill(static_cast<pid_t>(pid), 0) != 0 && errno == ESRCH); }

// The process id of a temporary "<prefix><host>.<pid>.<n>.tmp" of this host, or -1.
long stalePid(const std::string& name, const std::string& prefix) {
    const std::string ours = prefix + temporaryHostTag() + ".";
    const std::string tail = ".tmp";
    if (name.size() <= ours.size() + tail.size() || name.compare(0, ours.size(), ours) != 0 ||
        name.compare(name.size() - tail.size(), tail.size(), tail) != 0)
        return -1;
    // "<pid>.<n>": digits, one dot, digits.
    const std::string rest = name.substr(ours.size(), name.size() - ours.size() - tail.size());
    const size_t dot = rest.find('.');
    if (dot == std::string::npos || dot == 0 || dot + 1 == rest.size() || dot > 9) return -1;
    for (size_t i = 0; i < rest.size(); ++i)
        if (i != dot && !std::isdigit(static_cast<unsigned char>(rest[i]))) return -1;
    return std::stol(rest.substr(0, dot));  // at most 9 digits: no overflow
}

}  // namespace

AtomicFile::AtomicFile(fs::path target) : target_(std::move(target)) {
    static std::atomic<unsigned> counter{0};
    fs::path folder = target_.parent_path();
    if (folder.empty()) folder = ".";
    std::error_code ec;
    if (!fs::is_directory(folder, ec))
        throw IoError(target_.string() + ": folder " + folder.string() + " does not exist");
    removeStaleTemporaries(folder, target_.filename().string());
    std::string name = ".";
    name += target_.filename().string();
    name.append(".").append(temporaryHostTag()).append(".");
    name.append(std::to_string(::getpid())).append(".");
    name.append(std::to_string(counter++)).append(".tmp");
    temp_ = folder / name;
    live_slot_ = claimLiveSlot(temp_);
}

void removeLiveTemporariesForSignal() {
    for (int i = 0; i < kLiveSlots; ++i) {
        int full = 2;
        if (g_live_state[i].compare_exchange_strong(full, 1)) ::unlink(g_live_path[i]);
    }
}

int removeStaleTemporaries(const fs::path& folder, const std::string& target_name) {
    // Once per file per process: a run may write one file many times (checkpoints).
    static std::mutex mutex;
    static std::set<std::string> done;
    {
        std::lock_guard<std::mutex> lock(mutex);
        std::error_code ec;
        const fs::path key = fs::weakly_canonical(folder, ec);
        if (!done.insert((ec ? folder : key).string() + "/" + target_name).second) return 0;
    }
    const std::string prefix = "." + target_name + ".";
    int removed = 0;
    std::error_code ec;
    for (fs::directory_iterator it(folder, ec), end; !ec && it != end; it.increment(ec)) {
        const long pid = stalePid(it->path().filename().string(), prefix);
        if (pid < 0 || pid == ::getpid() || processAlive(pid)) continue;
        std::error_code rm;
        if (it->is_regular_file(rm) && fs::remove(it->path(), rm)) ++removed;
    }
    return removed;
}

AtomicFile::~AtomicFile() {
    releaseLiveSlot(live_slot_);
    if (!committed_) {
        std::error_code ec;  // best effort: the temporary may never have been created
        fs::remove(temp_, ec);
    }
}

void AtomicFile::commit() {
    // Out of the signal table after the rename: until then a second signal removes the
    // temporary; after it, unlinking the temporary's name would find nothing.
    std::error_code ec;
    fs::rename(temp_, target_, ec);
    releaseLiveSlot(live_slot_);
    live_slot_ = -1;
    if (ec) {
        fs::remove(temp_, ec);
        throw IoError(target_.string() +
                      ": cannot move the finished file into place: " + ec.message());
    }
    committed_ = true;
}

}  // namespace candela

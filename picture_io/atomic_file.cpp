#include "picture_io/atomic_file.h"

#include <signal.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <mutex>
#include <regex>
#include <set>
#include <system_error>

#include "spectral/error.h"

namespace candela {

namespace fs = std::filesystem;

AtomicFile::AtomicFile(fs::path target) : target_(std::move(target)) {
    static std::atomic<unsigned> counter{0};
    fs::path folder = target_.parent_path();
    if (folder.empty()) folder = ".";
    std::error_code ec;
    if (!fs::is_directory(folder, ec))
        throw IoError(target_.string() + ": folder " + folder.string() + " does not exist");
    removeStaleTemporaries(folder);
    std::string name = ".";
    name += target_.filename().string();
    name.append(".").append(std::to_string(::getpid())).append(".");
    name.append(std::to_string(counter++)).append(".tmp");
    temp_ = folder / name;
}

namespace {

// True unless the process is known to be gone (kill(pid, 0) fails with ESRCH).
bool processAlive(long pid) { return !(::kill(static_cast<pid_t>(pid), 0) != 0 && errno == ESRCH); }

}  // namespace

int removeStaleTemporaries(const fs::path& folder) {
    // Once per folder per process: a render writes several files into one folder.
    static std::mutex mutex;
    static std::set<std::string> done;
    {
        std::lock_guard<std::mutex> lock(mutex);
        std::error_code ec;
        const fs::path key = fs::weakly_canonical(folder, ec);
        if (!done.insert(ec ? folder.string() : key.string()).second) return 0;
    }
    static const std::regex pattern(R"(^\..+\.([0-9]+)\.[0-9]+\.tmp$)");
    int removed = 0;
    std::error_code ec;
    for (fs::directory_iterator it(folder, ec), end; !ec && it != end; it.increment(ec)) {
        const std::string name = it->path().filename().string();
        std::smatch m;
        if (!std::regex_match(name, m, pattern)) continue;
        const long pid = std::stol(m[1].str());
        if (pid == ::getpid() || processAlive(pid)) continue;
        std::error_code rm;
        if (it->is_regular_file(rm) && fs::remove(it->path(), rm)) ++removed;
    }
    return removed;
}

AtomicFile::~AtomicFile() {
    if (!committed_) {
        std::error_code ec;  // best effort: the temporary may never have been created
        fs::remove(temp_, ec);
    }
}

void AtomicFile::commit() {
    std::error_code ec;
    fs::rename(temp_, target_, ec);
    if (ec) {
        fs::remove(temp_, ec);
        throw IoError(target_.string() +
                      ": cannot move the finished file into place: " + ec.message());
    }
    committed_ = true;
}

}  // namespace candela

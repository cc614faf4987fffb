#include "picture_io/atomic_file.h"

#include <unistd.h>

#include <atomic>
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
    std::string name = ".";
    name += target_.filename().string();
    name.append(".").append(std::to_string(::getpid())).append(".");
    name.append(std::to_string(counter++)).append(".tmp");
    temp_ = folder / name;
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

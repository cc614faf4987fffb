// Scratch folders of one test process, removed when it exits. ctest runs every test case as its
// own process, several at once (-j): a folder shared by name between processes lets one case read
// a file that another is rewriting (it failed "pbrt twin: image infinite light with scale" once,
// whose cases all write the same sky_ea.exr). So each process has its own, named by its id.
#pragma once

#include <unistd.h>

#include <filesystem>
#include <map>
#include <string>
#include <system_error>

namespace candela::test {

class ScratchDir {
  public:
    explicit ScratchDir(const std::string& prefix)
        : path_(std::filesystem::temp_directory_path() /
                (prefix + "-" + std::to_string(::getpid()))) {
        // A folder left by a killed process whose id has come round again: start empty.
        std::error_code ec;
        std::filesystem::remove_all(path_, ec);
        std::filesystem::create_directories(path_);
    }
    ~ScratchDir() {
        std::error_code ec;
        std::filesystem::remove_all(path_, ec);
    }
    ScratchDir(const ScratchDir&) = delete;
    ScratchDir& operator=(const ScratchDir&) = delete;
    const std::filesystem::path& path() const { return path_; }

  private:
    std::filesystem::path path_;
};

// This process's folder `<temp>/<prefix>-<pid>`, made on first use and removed at exit.
inline const std::filesystem::path& processScratchDir(const std::string& prefix) {
    static std::map<std::string, ScratchDir> dirs;
    return dirs.try_emplace(prefix, prefix).first->second.path();
}

}  // namespace candela::test

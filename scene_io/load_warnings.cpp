#include "scene_io/load_warnings.h"

#include <atomic>
#include <iostream>
#include <mutex>
#include <set>

namespace candela {
namespace {

std::atomic<bool> quiet_warnings{false};
std::mutex printed_mutex;
std::set<std::string>& printed() {
    static std::set<std::string> messages;
    return messages;
}

}  // namespace

void printLoadWarning(const std::string& message) {
    if (quiet_warnings) return;
    const std::lock_guard<std::mutex> lock(printed_mutex);
    if (!printed().insert(message).second) return;
    std::cerr << "candela: warning: " << message << "\n";
}

void setLoadWarningsQuiet(bool quiet) { quiet_warnings = quiet; }

}  // namespace candela

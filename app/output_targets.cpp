#include "app/output_targets.h"

#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <utility>

#include "spectral/error.h"
#include "spectral/input_file.h"

namespace candela {
std::string lowerExtension(const std::string& path) {
    std::string e = std::filesystem::path(path).extension().string();
    std::transform(e.begin(), e.end(), e.begin(),
                   [](unsigned char ch) { return static_cast<char>(std::tolower(ch)); });
    return e;
}

void checkOutputTargets(const std::vector<OutputTarget>& targets,
                        const std::vector<std::string>& inputs_to_read) {
    namespace fs = std::filesystem;
    std::vector<InputFileRead> inputs = inputFilesRead();
    for (const std::string& in : inputs_to_read) inputs.push_back({in, "input file"});
    std::vector<std::pair<fs::path, const OutputTarget*>> seen;
    for (const OutputTarget& t : targets) {
        if (t.path.empty()) throw InputError(t.where + ": no file name given");
        if (!t.extension.empty() && lowerExtension(t.path) != t.extension)
            throw InputError(t.where + ": " + t.path + " must end in " + t.extension +
                             " (the file is written in that format)");
        const fs::path file = fs::absolute(t.path);
        if (fs::exists(file.parent_path()) && !fs::is_directory(file.parent_path()))
            throw InputError(t.where + ": " + file.parent_path().string() +
                             " is a file, not a folder (" + t.path + ")");
        if (!fs::is_directory(file.parent_path()))
            throw InputError(t.where + ": output folder " + file.parent_path().string() +
                             " does not exist (" + t.path + ")");
        if (fs::is_directory(file)) throw InputError(t.where + ": " + t.path + " is a folder");
        // A device or a pipe would be replaced by the finished file (written beside it, then
        // renamed over it), not written to.
        if (fs::exists(file) && !fs::is_regular_file(file))
            throw InputError(t.where + ": " + t.path +
                             " is not a regular file (a device or a pipe would be replaced)");
        // Found now, not when the finished work is written (a read-only folder lost the whole
        // render). The finished file is written beside the target, then renamed over it.
        if (::access(file.parent_path().c_str(), W_OK | X_OK) != 0)
            throw InputError(t.where + ": output folder " + file.parent_path().string() +
                             " cannot be written (" + t.path + ")");
        std::error_code ec;
        const bool exists = fs::exists(file, ec);
        for (const InputFileRead& in : inputs)
            if (exists && fs::equivalent(file, in.path, ec))
                throw InputError(t.where + ": " + t.path + " is the " + in.kind + " " + in.path +
                                 ", which this command reads: writing it would destroy it");
        const fs::path same = fs::weakly_canonical(file);
        for (const auto& [other, first] : seen)
            if (other == same)
                throw InputError(t.where + ": names the same file as " + first->where + " (" +
                                 t.path + ")");
        seen.emplace_back(same, &t);
    }
}

}  // namespace candela

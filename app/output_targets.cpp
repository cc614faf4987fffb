#include "app/output_targets.h"

#include <filesystem>
#include <utility>

#include "spectral/error.h"

namespace candela {

void checkOutputTargets(const std::vector<OutputTarget>& targets) {
    namespace fs = std::filesystem;
    std::vector<std::pair<fs::path, const OutputTarget*>> seen;
    for (const OutputTarget& t : targets) {
        const fs::path file = fs::absolute(t.path);
        if (!fs::is_directory(file.parent_path()))
            throw InputError(t.where + ": output folder " + file.parent_path().string() +
                             " does not exist (" + t.path + ")");
        if (fs::is_directory(file)) throw InputError(t.where + ": " + t.path + " is a folder");
        const fs::path same = fs::weakly_canonical(file);
        for (const auto& [other, first] : seen)
            if (other == same)
                throw InputError(t.where + ": names the same file as " + first->where + " (" +
                                 t.path + ")");
        seen.emplace_back(same, &t);
    }
}

}  // namespace candela

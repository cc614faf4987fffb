// The files a command will write, checked before its work starts (SPEC.md section 2: bad
// outputs are bad input, exit 2): a folder that does not exist, a path that is a folder, two
// targets naming one file (the second would overwrite the first).
#pragma once

#include <string>
#include <vector>

namespace candela {

// A file to write and where it was named ("scene.json:12: outputs.png", "-o", "--checkpoint").
struct OutputTarget {
    std::string path, where;
};

// InputError naming the target's `where` for the first problem found.
void checkOutputTargets(const std::vector<OutputTarget>& targets);

}  // namespace candela

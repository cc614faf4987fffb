// The files a command will write, checked before its work starts (SPEC.md section 2: bad
// outputs are bad input, exit 2): no name, a folder that does not exist, a path that is a folder
// or a device (it would be replaced, not written to), two
// targets naming one file (the second would overwrite the first), a picture named for another
// format (an EXR written to "out.png" would be an EXR that every viewer refuses as a PNG), a
// folder this process may not write into (found before the work, not after it), a file the
// command reads (the scene, a mesh, the EXR being converted: it would be destroyed).
#pragma once

#include <string>
#include <vector>

namespace candela {

// A file to write and where it was named ("scene.json:12: outputs.png", "-o", "--checkpoint").
struct OutputTarget {
    std::string path, where;
    // The file name's required extension, compared without case (".exr", ".png"), or empty for
    // any.
    std::string extension = {};
};

// The file name's extension in lower case with its dot (".exr"), "" if none.
std::string lowerExtension(const std::string& path);

// InputError naming the target's `where` for the first problem found. The files read are those
// requireInputFile has passed so far (spectral/input_file.h) and `inputs_to_read`, which the
// command reads after this check (convert's IN).
void checkOutputTargets(const std::vector<OutputTarget>& targets,
                        const std::vector<std::string>& inputs_to_read = {});

}  // namespace candela

// The check every reader makes before it opens a file it was given: that the path names a
// regular file (or a link to one). One message for each way it does not, so that a folder given
// by mistake is not reported as missing, nor read as an empty or unparsable file.
#pragma once

#include <string>

namespace candela {

// Throws InputError "<path>: no such <kind>" or "<path>: is a folder, not a <kind>" (kind, e.g.
// "scene file", "mesh file") unless `path` names a regular file.
void requireInputFile(const std::string& path, const std::string& kind);

}  // namespace candela

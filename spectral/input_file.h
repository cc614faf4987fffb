// The check every reader makes before it opens a file it was given: that the path names a file
// (or a pipe), not a folder or nothing; a link counts as what it points to. One message for each
// way it does not, so that a folder given by mistake is not reported as missing, nor read as an
// empty or unparsable file.
#pragma once

#include <string>
#include <vector>

namespace candela {

// Throws InputError "<path>: no such <kind>" or "<path>: is a folder, not a <kind>" (kind, e.g.
// "scene file", "mesh file"); anything else that exists (a file, a pipe) is left to the reader.
// A regular file that passes is remembered as read by this process (inputFilesRead).
void requireInputFile(const std::string& path, const std::string& kind);

// Every regular file requireInputFile has passed in this process, with its kind, so that no
// output is written over one of them (app/output_targets.h).
struct InputFileRead {
    std::string path, kind;  // path: absolute (the working folder may change later)
};
std::vector<InputFileRead> inputFilesRead();
// Remembers a regular file read by a reader that makes its own checks (pbrt-v4 files); other
// paths (pipes, nothing) are ignored.
void noteInputFile(const std::string& path, const std::string& kind);

}  // namespace candela

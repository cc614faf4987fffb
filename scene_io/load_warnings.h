// Warnings from reading scenes (unsupported pbrt-v4 statements, MTL properties Candela cannot
// represent, ...): each distinct message reaches stderr once per process, however often a scene
// is loaded (`candela compare` loads its scene twice), and not at all where the process is told
// to be quiet (every MPI rank but rank 0, which reports for the job).
#pragma once

#include <string>

namespace candela {

// Prints "candela: warning: <message>" on stderr unless quiet or printed before.
void printLoadWarning(const std::string& message);
void setLoadWarningsQuiet(bool quiet);

}  // namespace candela

// SIGINT and SIGTERM during `render` and `measure` (SPEC.md section 8): the first one is only
// recorded, so the run ends after the pass in progress and writes its outputs (exit 130 or 143);
// a second one ends the process at once (the default action; outputs are written atomically,
// so none is left half-written).
#pragma once

namespace candela {

// Installs the handlers (idempotent).
void catchStopSignals();
// The first SIGINT or SIGTERM received since catchStopSignals, or 0.
int pendingStopSignal();
// 128 + signal, the shell's convention: 130 for SIGINT, 143 for SIGTERM.
inline int exitCodeForSignal(int signal) { return 128 + signal; }

}  // namespace candela

// SIGINT and SIGTERM during `render` and `measure` (SPEC.md section 8): the first one is only
// recorded, so the run ends after the pass in progress and writes its outputs (exit 130 or 143);
// a second one ends the process at once (the default action; outputs are written atomically,
// so none is left half-written, and the temporary of one being written is removed). SIGUSR1 (a
// Candela extension) stops the run as they do (exit 138): mpirun forwards it to every rank,
// whereas it answers Ctrl-C and SIGTERM by killing the ranks a second later.
#pragma once

namespace candela {

// Installs the handlers (idempotent).
void catchStopSignals();
// The first SIGINT, SIGTERM or SIGUSR1 received since catchStopSignals, or 0.
int pendingStopSignal();
// 128 + signal, the shell's convention: 130 for SIGINT, 143 for SIGTERM.
inline int exitCodeForSignal(int signal) { return 128 + signal; }
// "SIGINT", "SIGTERM", "SIGUSR1" (the outputs' stoppedEarly), or "" for 0.
const char* stopSignalName(int signal);

}  // namespace candela

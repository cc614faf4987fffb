#include "app/signals.h"

#include <signal.h>

#include <csignal>

#include "picture_io/atomic_file.h"

namespace candela {
namespace {

volatile std::sig_atomic_t g_signal = 0;

extern "C" void onStopSignal(int signal) {
    if (g_signal != 0) {
        // The second one: the default action, now, leaving no temporary of a file being written.
        removeLiveTemporariesForSignal();
        std::signal(signal, SIG_DFL);
        std::raise(signal);
        return;
    }
    g_signal = signal;
}

}  // namespace

void catchStopSignals() {
    struct sigaction action {};
    action.sa_handler = onStopSignal;
    sigemptyset(&action.sa_mask);
    action.sa_flags = SA_RESTART;
    sigaction(SIGINT, &action, nullptr);
    sigaction(SIGTERM, &action, nullptr);
    sigaction(SIGUSR1, &action, nullptr);
}

const char* stopSignalName(int signal) {
    return signal == SIGINT    ? "SIGINT"
           : signal == SIGTERM ? "SIGTERM"
           : signal == SIGUSR1 ? "SIGUSR1"
           : signal == 0       ? ""
                               : "a signal";
}

int pendingStopSignal() { return g_signal; }

}  // namespace candela

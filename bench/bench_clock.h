// CPU time for the bench programs. On a machine shared with other work, CPU seconds, unlike the
// wall clock, do not count the time other programs had the cores.
#pragma once

#include <sys/resource.h>
#include <time.h>

namespace candela::bench {

// CPU seconds used so far by the whole process (all threads).
inline double processCpu_s() {
    timespec t{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
    return t.tv_sec + 1e-9 * t.tv_nsec;
}
// CPU seconds used so far by the calling thread.
inline double threadCpu_s() {
    timespec t{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
    return t.tv_sec + 1e-9 * t.tv_nsec;
}
// User plus system CPU seconds of this process's finished (waited-for) children.
inline double childrenCpu_s() {
    rusage u{};
    getrusage(RUSAGE_CHILDREN, &u);
    return u.ru_utime.tv_sec + u.ru_stime.tv_sec + 1e-6 * (u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

}  // namespace candela::bench

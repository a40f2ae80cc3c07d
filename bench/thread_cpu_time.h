// CPU time of the calling thread, user and kernel: on a machine shared with other jobs, wall time
// measures the neighbours; the kernel's share counts (page faults are part of a step's cost).
#pragma once

#include <time.h>

inline double thread_cpu_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

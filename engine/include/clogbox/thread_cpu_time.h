// CPU time of the calling thread, user and kernel: on a machine shared with other jobs, wall time
// measures the neighbours; the kernel's share counts (page faults are part of a step's cost). A
// batch's worker runs a packing and its discharges on one thread, so the difference of two
// readings there is what they cost (the journal's cpu_s); the benchmarks time with it too.
#pragma once

#include <time.h>

namespace clogbox {

inline double thread_cpu_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

}  // namespace clogbox

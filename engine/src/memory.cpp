// See clogbox/memory.h: why the engine keeps freed memory for reuse.
#include "clogbox/memory.h"

#include <mutex>

#if defined(__GLIBC__)
#include <malloc.h>
#endif

#include "memory_policy.h"

namespace clogbox {
namespace {

std::mutex g_mutex;
bool g_chosen = false;  // an explicit call, or the engine's default, has been applied

void apply(bool retain) {
#if defined(__GLIBC__)
  constexpr int kDefault = 128 * 1024;  // glibc's documented M_TRIM_THRESHOLD / M_MMAP_THRESHOLD
  // Larger than the solver's per-step arrays of any silo the program allows, so a step never
  // returns them to the kernel; the mmap threshold keeps them on the heap (glibc caps it at 32 MB).
  mallopt(M_TRIM_THRESHOLD, retain ? 64 * 1024 * 1024 : kDefault);
  mallopt(M_MMAP_THRESHOLD, retain ? 32 * 1024 * 1024 : kDefault);
#else
  (void)retain;
#endif
}

}  // namespace

void use_retaining_allocator(bool retain) {
  std::lock_guard<std::mutex> lock(g_mutex);
  apply(retain);
  g_chosen = true;
}

void apply_default_memory_policy() {
  std::lock_guard<std::mutex> lock(g_mutex);
  if (g_chosen) return;
  apply(true);
  g_chosen = true;
}

}  // namespace clogbox

// How the process's allocator treats memory freed at the top of the heap.
//
// Box2D 2.4 allocates its contact solver's arrays with malloc on every step once they outgrow its
// 100 KB stack allocator (from a few hundred grains up). With glibc's default trim threshold the
// freed arrays were given back to the kernel after every step and faulted in again on the next:
// for 600 squares 20-40% of an avalanche's CPU time went to the kernel (README.md, "Speed").
// Keeping freed memory for reuse removes that cost and changes no result (Box2D's arithmetic does
// not depend on where its arrays live; the determinism tests compare state hashes).
#pragma once

namespace clogbox {

// retain = true: freed memory stays with the process for reuse (glibc's M_TRIM_THRESHOLD and
// M_MMAP_THRESHOLD raised to 64 MB and 32 MB). retain = false: glibc's documented defaults
// (128 KB each, as fixed values), the baseline of the benchmark. Process-wide; a no-op without
// glibc. The engine calls use_retaining_allocator(true) when it builds its first world, unless
// the program has already chosen with an explicit call.
void use_retaining_allocator(bool retain);

}  // namespace clogbox

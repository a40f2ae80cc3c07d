// The engine's side of clogbox/memory.h.
#pragma once

namespace clogbox {

// Applies use_retaining_allocator(true) once, unless the program already chose. Called by every
// SiloWorld before it builds a Box2D world; cheap after the first call.
void apply_default_memory_policy();

}  // namespace clogbox

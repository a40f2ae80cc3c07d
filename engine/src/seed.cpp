// Run seeds: a function of (base seed, shape, run index), never of the aperture (docs/physics.md,
// "Seeds").
#include <cstdint>

#include "clogbox/simulation.h"
#include "random.h"

namespace clogbox {

uint64_t derive_run_seed(uint64_t base_seed, Shape shape, int64_t run_index) {
  uint64_t state = base_seed;
  uint64_t h = splitmix64(state);
  // The shape's stable id (config.h): seeds of a shape never change when others are added.
  state = h ^ (static_cast<uint64_t>(static_cast<int>(shape)) * 0xD6E8FEB86659FD93ull);
  h = splitmix64(state);
  state = h ^ static_cast<uint64_t>(run_index);
  return splitmix64(state);
}

}  // namespace clogbox

// Reinjection at the top of the pile (unclog protocol): a random x, no overlap, above the pile.
#pragma once

#include <vector>

#include "random.h"
#include "silo_world.h"

namespace clogbox {

struct Reinjector {
  // Moves grain `id` (its body is destroyed and recreated at rest, keeping its id) to a free spot
  // above every other grain, and returns the new body.
  static b2Body* reinject(SiloWorld& silo, std::vector<b2Body*>& bodies,
                          const std::vector<char>& ignore, int id, Rng& rng);
};

}  // namespace clogbox

// The unclog protocol's perturbation (docs/physics.md, "Other protocols"): the grains that can
// "see" the aperture's centre, i.e. the segment from the grain's centre to it crosses no other
// grain.
#pragma once

#include <vector>

#include "silo_world.h"

namespace clogbox {

// Grain ids (ascending) with a free line of sight to (width / 2, 0). `bodies[id]` may be null
// (removed); grains flagged in `ignore` (those that have passed) are neither tested nor obstacles.
std::vector<int> line_of_sight_grains(SiloWorld& silo, const std::vector<b2Body*>& bodies,
                                      const std::vector<char>& ignore);

}  // namespace clogbox

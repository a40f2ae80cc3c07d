// The blocking arch (docs/physics.md, "The arch", after the follow-up paper's section 3), on a
// plain contact graph so it can be tested on hand-built configurations.
#pragma once

#include <vector>

#include "clogbox/run_result.h"

namespace clogbox {

struct ContactGraph {
  std::vector<double> x, y;                  // grain centres, indexed by node
  std::vector<std::vector<int>> neighbours;  // touching grains
  std::vector<bool> touches_base_left;       // touching the base left of the aperture
  std::vector<bool> touches_base_right;
};

// Shortest left-base -> right-base path (fewest grains; among those, lowest sum of heights),
// trimmed to the arch proper. Node indices are returned; empty when no path exists.
Arch find_arch(const ContactGraph& graph, double aperture_centre_x, double base_y = 0.0);

}  // namespace clogbox

// The parameters of `--precision` (the rule itself is in precision.h). A header of its own so that
// batch.h can keep the rule in the batch manifest without including the planning code.
#pragma once

#include <cstdint>
#include <vector>

namespace clogbox {

struct PrecisionRule {
  double halfwidth = 0;  // H: target half-width of the 95% Wilson interval of every J_N; 0 = off
  int64_t min_runs = 0;  // the pilot: run indices 0 .. min_runs-1 of every (shape, D) point
  int64_t max_runs = 0;  // the cap on a point's final size (the sweep's runs)
  std::vector<int> ns;   // the N of the J_N the rule looks at
  bool enabled() const { return halfwidth > 0; }
};

}  // namespace clogbox

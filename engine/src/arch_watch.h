// Transient arches (docs/physics.md, "Transient arches"): during a discharge the rule of "The
// arch" is applied to the contact network every kArchCheckSteps steps; an arch found at one check
// and gone at a later one, before the clog is declared, formed and broke. Read-only on the world.
#pragma once

#include <cstdint>
#include <vector>

#include "silo_world.h"

namespace clogbox {

// Steps between two checks, the same for every shape: 10 steps = 0.25 sqrt(d/g) at the default
// time step (docs/physics.md, "Transient arches", says why this interval).
inline constexpr int64_t kArchCheckSteps = 10;

class ArchWatch {
 public:
  void reset();  // a new avalanche: no arch seen, none counted
  // The arch now; an arch at the previous check and none now counts one that formed and broke.
  void check(const SiloWorld& silo, const std::vector<b2Body*>& bodies,
             const std::vector<char>& passed);
  const std::vector<int>& arch() const { return arch_; }  // grain ids at the last check
  int broken() const { return broken_; }                  // arches that formed and broke

 private:
  std::vector<int> arch_;
  int broken_ = 0;
};

}  // namespace clogbox

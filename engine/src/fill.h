// Random placement of the grains without overlaps (SPEC.md, "One avalanche", step 1).
#pragma once

#include <box2d/box2d.h>

#include <cstdint>
#include <vector>

#include "clogbox/config.h"
#include "clogbox/geometry.h"

namespace clogbox {

struct Placement {
  float x, y, angle;
};

struct FillResult {
  std::vector<Placement> grains;  // in fill order (= grain id)
  double fill_height = 0;         // top of the highest grain, in d
  double wall_top = 0;            // side walls must reach this high (>= config.height)
  int64_t attempts = 0;           // random positions tried, for diagnostics
};

// Places config.grains grains at uniformly random positions and orientations inside the box,
// testing overlaps with the exact shapes (b2TestOverlap). When the box is full it goes on in
// bands above config.height (the walls are then extended). Always terminates: every band that
// refuses a grain `kMaxTriesPerGrain` times is closed and a new one opened above it.
FillResult random_fill(const Config& config, const GrainGeometry& geometry, const b2Shape& shape,
                       uint64_t seed);

}  // namespace clogbox

// Random placement of the grains without overlaps (docs/physics.md, "One avalanche", step 1).
#pragma once

#include <cstdint>
#include <vector>

#include "clogbox/config.h"
#include "clogbox/geometry.h"
#include "shapes/grain_shape.h"

namespace clogbox {

struct FillResult {
  std::vector<Placement> grains;  // in fill order (= grain id)
  double fill_height = 0;         // top of the highest grain, in d
  double wall_top = 0;            // side walls must reach this high (>= config.height)
  int64_t attempts = 0;           // random positions tried, for diagnostics
  // FillMode::kLayers only: grains [layer_start[k], layer_start[k+1]) are layer k, placed in a
  // band from y = 0 to kLayerHeight; the simulation lifts each onto the pile when it drops it.
  std::vector<int> layer_start;
};

// Layers of the kLayers fill: each is a band this many d high, filled to about 35% of its area
// (random sequential addition places that at once), dropped kLayerInterval tau after the last.
constexpr double kLayerHeight = 10.0;
constexpr double kLayerCoverage = 0.35;
constexpr double kLayerInterval = 4.0;

// Places config.grains grains at uniformly random positions and orientations inside the box,
// testing overlaps with the shape part's own test (the exact shapes). When the box is full it goes
// on in bands above config.height (the walls are then extended). Always terminates: every band that
// refuses a grain `kMaxTriesPerGrain` times is closed and a new one opened above it.
// config.fill picks the variant: the box (above), a column twice config.height, or layers.
FillResult random_fill(const Config& config, const GrainShape& shape, uint64_t seed);

}  // namespace clogbox

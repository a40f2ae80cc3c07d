// Diagnostics of a packing and of a clog that the paper's sequels publish (docs/fidelity.md):
// how the arch's grains touch, how ordered the packing is, and what is still moving when a clog
// window runs to its end. Pure functions where they can be, so tests feed them hand-built input.
#pragma once

#include <vector>

#include "clogbox/geometry.h"
#include "silo_world.h"

namespace clogbox {

// A bond of the contact network: two grain centres that touch.
struct Bond {
  Vec2 a, b;
};

// Global bond-orientational order |<exp(6 i phi)>| over the bonds whose midpoint lies in the
// bulk region (2 d clear of the walls and the base, 3 d below the free surface, as the packing
// fraction's): 1 for a perfect triangular (hexagonal) lattice in any orientation, near 0 for
// bonds at random angles; 0 when no bond is in the region. phi is the bond's angle.
double bond_order(const std::vector<Bond>& bonds, double width, double surface);

// The touching grain-grain bonds of the world (centres), the grains still in the silo only.
std::vector<Bond> touching_bonds(const SiloWorld& silo, const std::vector<b2Body*>& bodies,
                                 const std::vector<char>& passed);

// Share of the arch's contacts that are side to side: Box2D two-point manifolds, against one
// point (a vertex on a side, or any disk contact). The arch's contacts are those between two of
// its grains and those of its grains with the base. 0 for an empty arch.
double arch_side_share(const SiloWorld& silo, const std::vector<int>& arch_grains);

// What was awake in the silo when a clog window closed.
struct AwakeSummary {
  int grains = 0;       // bodies still awake (not asleep) among the grains in the silo
  double height = 0;    // their mean height above the base, in d (0 when none)
  double distance = 0;  // their mean distance from the aperture's centre, in d (0 when none)
};
AwakeSummary awake_summary(const SiloWorld& silo, const std::vector<b2Body*>& bodies,
                           const std::vector<char>& passed);

}  // namespace clogbox

// Measures of the pile: the grains in the silo (bodies not removed and not passed), for the settle
// rules, the quiescence shortcut, the packing fraction and the packing order.
#pragma once

#include <vector>

#include "silo_world.h"

namespace clogbox {

struct Pile {
  const SiloWorld& silo;
  const std::vector<b2Body*>& bodies;  // by grain id; nullptr once removed
  const std::vector<char>& passed;     // by grain id: centre below the base
};

// Largest speed of any grain, counting the rim speed of rotation (circumradius x |omega|).
double max_grain_speed(const Pile& pile);
// Root-mean-square over the grains of v^2 + (I/m) w^2: the speed of a grain whose kinetic energy
// (translation and rotation) is the mean one.
double energy_speed(const Pile& pile);
bool all_asleep(const Pile& pile);
// Centre counting in the region docs/physics.md ("Statistics") describes.
double pile_packing_fraction(const Pile& pile, double width);
// The free surface as the packing fraction takes it: the 98th percentile of centre heights above
// the base.
double pile_surface_height(const Pile& pile);
// Bond-orientational order of the pile's bulk contact bonds (diagnostics.h).
double pile_packing_order(const Pile& pile, double width);

}  // namespace clogbox

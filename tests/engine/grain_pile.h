// A pile the contact-rule tests share: 42 grains in six staggered rows of seven, each turned by
// its own angle, dropped onto the base of a silo world and stepped until they rest on each other.
#pragma once

#include "silo_world.h"

inline void pour_staggered_rows(clogbox::SiloWorld& silo, int steps = 1500) {
  for (int row = 0; row < 6; ++row)
    for (int col = 0; col < 7; ++col) {
      const int id = 7 * row + col;
      silo.add_grain(id, 1.0f + 1.2f * col + 0.3f * (row % 2), 1.0f + 1.2f * row, 0.37f * id);
    }
  for (int i = 0; i < steps; ++i) silo.step();
}

// Reading Box2D's contact list: the contact network of the grains and the arch it holds.
#pragma once

#include <vector>

#include "arch.h"
#include "silo_world.h"

namespace clogbox {

// Touching contacts per grain id (grains and walls), for colouring by contacts.
std::vector<int> contact_counts(const SiloWorld& silo, int grains);

// The arch of a clogged silo, with grain ids (bodies[id], nullptr once removed; passed grains are
// left out of the network).
Arch arch_of(const SiloWorld& silo, const std::vector<b2Body*>& bodies,
             const std::vector<char>& passed);

}  // namespace clogbox

// Box2D's touching contacts, one per pair of bodies (a grain and a wall piece count as a pair).
// A grain of one fixture (every built-in shape) has one contact per neighbour already; a shape
// made of several fixtures (shapes/grain_shape.h) can touch one neighbour with several, and
// counting each would count that neighbour twice: only the first Box2D lists is kept.
#pragma once

#include <set>
#include <utility>

#include "silo_world.h"

namespace clogbox {

template <typename F>  // F(const b2Contact&, const b2Fixture& a, const b2Fixture& b)
void for_each_touching_contact(const SiloWorld& silo, F&& visit) {
  const bool composite = silo.grain_shape().box2d_shapes().size() > 1;
  std::set<std::pair<const void*, const void*>> seen;  // only for composite grains
  for (const b2Contact* c = silo.world().GetContactList(); c; c = c->GetNext()) {
    if (!c->IsTouching()) continue;
    const b2Fixture* fa = c->GetFixtureA();
    const b2Fixture* fb = c->GetFixtureB();
    if (composite) {
      // A wall piece is its fixture (one box body holds them all); a grain is its body.
      auto key = [](const b2Fixture* f) -> const void* {
        return SiloWorld::grain_id(f->GetBody()) >= 0 ? static_cast<const void*>(f->GetBody())
                                                      : static_cast<const void*>(f);
      };
      // By value: std::minmax of two temporaries would return references to them.
      const void* ka = key(fa);
      const void* kb = key(fb);
      if (!seen.insert(ka < kb ? std::make_pair(ka, kb) : std::make_pair(kb, ka)).second) continue;
    }
    visit(*c, *fa, *fb);
  }
}

}  // namespace clogbox

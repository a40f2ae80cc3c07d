// Box2D 2.1's position-solver tolerance (Config::position_tolerance), emulated after the step.
//
// Each step Box2D corrects the overlaps of an island's contacts in up to `position-iterations`
// passes and stops after the first pass that found no contact deeper than a tolerance: 3 linear
// slops from Box2D 2.2.1 on, 1.5 in Box2D 2.1. That loop is inside Box2D's island solver, with no
// callback. After Box2D's step, tighten_positions() goes on where a tighter tolerance would have:
// while a contact Box2D has just solved is deeper than the tolerance, it runs further passes of
// the same correction (Baumgarte's 0.2 of the overlap beyond one slop, at most 0.2 length units,
// point by point along the contact normals, through the bodies' inverse masses and inertias) over
// those contacts, until a pass finds none deeper, and moves the bodies it corrected.
//
// What differs from a Box2D built with the old tolerance, and why it is small: the passes come
// after Box2D's continuous collision rather than before it; their contacts go in Box2D's contact
// list order rather than its island order; Box2D may have run its passes to the cap already,
// which is not known outside it, so up to position-iterations - 1 more are allowed; and a step
// whose last pass came within the tolerance may still have needed one more pass in 2.1, a pass
// that moves contacts by at most 0.1 slop. Sleep is Box2D's own (2.1 kept an island awake while
// its positions were outside the tolerance). bench/probe_position_exit.cpp measures how often the
// two tolerances can part at all.
#pragma once

#include <box2d/box2d.h>

namespace clogbox {

// Box2D's own tolerance since 2.2.1, in linear slops: no passes are added.
inline constexpr double kBox2DPositionTolerance = 3.0;

struct TighteningResult {
  int passes = 0;               // passes run (0: no solved contact was deeper than the tolerance)
  float deepest_before = 0;     // the deepest solved contact after Box2D's step, in slops
  float deepest_last_pass = 0;  // the deepest the last pass found, in slops (passes > 0)
};

// After world.Step(): passes of position correction over the contacts Box2D has just solved
// (touching, enabled, not sensors, with an awake dynamic body) while one of them is deeper than
// `tolerance` linear slops, at most `max_passes`. The world must not be locked (not in a callback).
TighteningResult tighten_positions(b2World& world, float tolerance, int max_passes);

// The deepest overlap of those contacts now, in linear slops (negative: overlapping; 0: none).
float deepest_solved_contact(b2World& world);

}  // namespace clogbox

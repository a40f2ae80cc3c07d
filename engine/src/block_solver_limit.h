// Box2D 2.1's limit on its block solver, emulated in Box2D 2.4 (Config::block_solver_limit).
//
// Box2D solves a two-point (side-to-side) contact as one 2x2 system, unless that system is too
// badly conditioned: when k11^2 >= limit * det(K) it keeps only the manifold's first point. Box2D
// 2.4 (and every release since 2011) has limit 1000; Box2D 2.1 had 100, so a contact whose two
// points are close together (two faces that just begin to overlap) was solved at one point, in
// both its velocity and its position solver. The limit is a constant inside Box2D, so a lower one
// is emulated: before the solver sees a contact (b2ContactListener::PreSolve), a two-point
// manifold whose condition lies between the lower limit and Box2D's own is cut to its first point.
// Contacts Box2D itself cuts (worse than 1000) are left to it.
#pragma once

#include <box2d/box2d.h>

namespace clogbox {

// Box2D 2.4's own limit (k_maxConditionNumber in b2_contact_solver.cpp).
constexpr float kBox2DBlockSolverLimit = 1000.0f;

// The normal-impulse system of a two-point contact, as Box2D builds it (float, as Box2D does).
struct BlockSystem {
  float k11 = 0, k22 = 0, k12 = 0;
  // Box2D's test: solvable as a block when k11^2 < limit * (k11 k22 - k12^2).
  bool solvable_under(float limit) const { return k11 * k11 < limit * (k11 * k22 - k12 * k12); }
};

// The system of `contact` at the bodies' present positions; all zero unless it has two points.
BlockSystem block_system(b2Contact& contact);

// The listener that emulates a limit below Box2D's own. One per world, called by its step only.
class BlockSolverLimit : public b2ContactListener {
 public:
  explicit BlockSolverLimit(float limit) : limit_(limit) {}
  void PreSolve(b2Contact* contact, const b2Manifold* old_manifold) override;
  // Contacts cut to one point so far, counted once per step each (for tests and diagnostics).
  long long cuts() const { return cuts_; }

 private:
  float limit_;
  long long cuts_ = 0;
};

}  // namespace clogbox

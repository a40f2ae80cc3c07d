#include "block_solver_limit.h"

namespace clogbox {
namespace {

// Box2D's inverse mass and inverse rotational inertia about the centre of mass (0 for the
// static or kinematic silo box, as in Box2D's solver).
struct InverseMass {
  float mass = 0, inertia = 0;
  explicit InverseMass(const b2Body& body) {
    if (body.GetType() != b2_dynamicBody) return;
    const float m = body.GetMass();
    const b2Vec2 lc = body.GetLocalCenter();
    const float i_centre = body.GetInertia() - m * b2Dot(lc, lc);  // GetInertia: about the origin
    mass = m > 0 ? 1.0f / m : 0.0f;
    inertia = i_centre > 0 ? 1.0f / i_centre : 0.0f;
  }
};

}  // namespace

BlockSystem block_system(b2Contact& contact) {
  BlockSystem k;
  if (contact.GetManifold()->pointCount != 2) return k;
  b2WorldManifold wm;
  contact.GetWorldManifold(&wm);
  const b2Body& a = *contact.GetFixtureA()->GetBody();
  const b2Body& b = *contact.GetFixtureB()->GetBody();
  const InverseMass ia(a), ib(b);
  const b2Vec2 ca = a.GetWorldCenter(), cb = b.GetWorldCenter(), n = wm.normal;
  const float rn1a = b2Cross(wm.points[0] - ca, n), rn1b = b2Cross(wm.points[0] - cb, n);
  const float rn2a = b2Cross(wm.points[1] - ca, n), rn2b = b2Cross(wm.points[1] - cb, n);
  const float m = ia.mass + ib.mass;
  k.k11 = m + ia.inertia * rn1a * rn1a + ib.inertia * rn1b * rn1b;
  k.k22 = m + ia.inertia * rn2a * rn2a + ib.inertia * rn2b * rn2b;
  k.k12 = m + ia.inertia * rn1a * rn2a + ib.inertia * rn1b * rn2b;
  return k;
}

void BlockSolverLimit::PreSolve(b2Contact* contact, const b2Manifold*) {
  b2Manifold* manifold = contact->GetManifold();
  if (manifold->pointCount != 2) return;
  const BlockSystem k = block_system(*contact);
  // Cut only where Box2D would still solve the block: worse than its own limit it cuts already.
  if (!k.solvable_under(limit_) && k.solvable_under(kBox2DBlockSolverLimit)) {
    manifold->pointCount = 1;
    ++cuts_;
  }
}

}  // namespace clogbox

// Box2D 2.1's position-solver tolerance, emulated after the step (position_tolerance.h).
#include "position_tolerance.h"

#include <algorithm>
#include <unordered_map>
#include <vector>

namespace clogbox {

namespace {

// A body as the correction sees it: its centre of mass and angle, and what it takes to move it.
struct BodyPosition {
  b2Body* body = nullptr;
  b2Vec2 centre{0, 0};
  float angle = 0;
  b2Vec2 local_centre{0, 0};
  float inv_mass = 0, inv_inertia = 0;  // 0 for the box (static or kinematic)
  bool moved = false;
};

// One solved contact: its manifold in the bodies' frames, as Box2D's step left it.
struct ContactConstraint {
  int a = 0, b = 0;  // into the BodyPosition list
  b2Manifold::Type type = b2Manifold::e_circles;
  b2Vec2 local_normal{0, 0}, local_point{0, 0};
  b2Vec2 points[b2_maxManifoldPoints];
  int point_count = 0;
  float radius_a = 0, radius_b = 0;
};

bool solved_by_box2d(const b2Contact* c) {
  if (!c->IsTouching() || !c->IsEnabled()) return false;
  if (c->GetFixtureA()->IsSensor() || c->GetFixtureB()->IsSensor()) return false;
  auto awake_dynamic = [](const b2Body* body) {
    return body->GetType() == b2_dynamicBody && body->IsAwake();
  };
  // Every body of an island Box2D solved is awake after the step.
  return awake_dynamic(c->GetFixtureA()->GetBody()) || awake_dynamic(c->GetFixtureB()->GetBody());
}

BodyPosition position_of(b2Body* body) {
  BodyPosition p;
  p.body = body;
  p.centre = body->GetWorldCenter();
  p.angle = body->GetAngle();
  p.local_centre = body->GetLocalCenter();
  if (body->GetType() == b2_dynamicBody) {
    const float mass = body->GetMass();
    // GetInertia() is about the body's origin; the correction turns about the centre of mass.
    const float inertia = body->GetInertia() - mass * b2Dot(p.local_centre, p.local_centre);
    p.inv_mass = mass > 0 ? 1 / mass : 0;
    p.inv_inertia = inertia > 0 ? 1 / inertia : 0;
  }
  return p;
}

b2Transform transform_of(const b2Vec2& centre, float angle, const b2Vec2& local_centre) {
  b2Transform xf;
  xf.q.Set(angle);
  xf.p = centre - b2Mul(xf.q, local_centre);
  return xf;
}

// Where point j of a contact is, along which normal (from a to b) and how far apart, radii
// included (negative: overlapping), at the given transforms of its bodies.
struct PointGeometry {
  b2Vec2 normal, point;
  float separation;
};
PointGeometry point_geometry(const ContactConstraint& k, const b2Transform& xa,
                             const b2Transform& xb, int j) {
  PointGeometry g;
  switch (k.type) {
    case b2Manifold::e_circles: {
      const b2Vec2 pa = b2Mul(xa, k.local_point), pb = b2Mul(xb, k.points[0]);
      g.normal = pb - pa;
      g.normal.Normalize();
      g.point = 0.5f * (pa + pb);
      g.separation = b2Dot(pb - pa, g.normal) - k.radius_a - k.radius_b;
      break;
    }
    case b2Manifold::e_faceA: {
      g.normal = b2Mul(xa.q, k.local_normal);
      const b2Vec2 on_face = b2Mul(xa, k.local_point), clipped = b2Mul(xb, k.points[j]);
      g.separation = b2Dot(clipped - on_face, g.normal) - k.radius_a - k.radius_b;
      g.point = clipped;
      break;
    }
    case b2Manifold::e_faceB: {
      const b2Vec2 normal_b = b2Mul(xb.q, k.local_normal);
      const b2Vec2 on_face = b2Mul(xb, k.local_point), clipped = b2Mul(xa, k.points[j]);
      g.separation = b2Dot(clipped - on_face, normal_b) - k.radius_a - k.radius_b;
      g.point = clipped;
      g.normal = -normal_b;  // from a to b
      break;
    }
  }
  return g;
}

// The contacts Box2D has just solved, and their bodies.
struct SolvedContacts {
  std::vector<BodyPosition> bodies;
  std::vector<ContactConstraint> contacts;
};

SolvedContacts solved_contacts(b2World& world) {
  SolvedContacts out;
  std::unordered_map<const b2Body*, int> index;
  auto body_index = [&](b2Body* body) {
    const auto [it, added] = index.emplace(body, int(out.bodies.size()));
    if (added) out.bodies.push_back(position_of(body));
    return it->second;
  };
  for (b2Contact* c = world.GetContactList(); c; c = c->GetNext()) {
    if (!solved_by_box2d(c)) continue;
    const b2Manifold& m = *c->GetManifold();
    if (m.pointCount == 0) continue;
    ContactConstraint k;
    k.a = body_index(c->GetFixtureA()->GetBody());
    k.b = body_index(c->GetFixtureB()->GetBody());
    k.type = m.type;
    k.local_normal = m.localNormal;
    k.local_point = m.localPoint;
    k.point_count = m.pointCount;
    for (int j = 0; j < m.pointCount; ++j) k.points[j] = m.points[j].localPoint;
    k.radius_a = c->GetFixtureA()->GetShape()->m_radius;
    k.radius_b = c->GetFixtureB()->GetShape()->m_radius;
    out.contacts.push_back(k);
  }
  return out;
}

// One pass over the contacts, point by point: with `correct`, each point's overlap beyond one slop
// is corrected by Baumgarte's fraction (at most b2_maxLinearCorrection) before the next point is
// looked at. Returns the deepest separation seen (length units; 0 when none overlaps).
float pass(SolvedContacts& s, bool correct) {
  float deepest = 0;
  for (const ContactConstraint& k : s.contacts) {
    BodyPosition& a = s.bodies[size_t(k.a)];
    BodyPosition& b = s.bodies[size_t(k.b)];
    for (int j = 0; j < k.point_count; ++j) {
      const PointGeometry g = point_geometry(k, transform_of(a.centre, a.angle, a.local_centre),
                                             transform_of(b.centre, b.angle, b.local_centre), j);
      deepest = std::min(deepest, g.separation);
      if (!correct) continue;
      const float c =
          b2Clamp(b2_baumgarte * (g.separation + b2_linearSlop), -b2_maxLinearCorrection, 0.0f);
      const b2Vec2 ra = g.point - a.centre, rb = g.point - b.centre;
      const float rna = b2Cross(ra, g.normal), rnb = b2Cross(rb, g.normal);
      const float k_normal =
          a.inv_mass + b.inv_mass + a.inv_inertia * rna * rna + b.inv_inertia * rnb * rnb;
      const float impulse = k_normal > 0 ? -c / k_normal : 0;
      if (impulse == 0) continue;
      const b2Vec2 p = impulse * g.normal;
      a.centre -= a.inv_mass * p;
      a.angle -= a.inv_inertia * b2Cross(ra, p);
      b.centre += b.inv_mass * p;
      b.angle += b.inv_inertia * b2Cross(rb, p);
      a.moved = a.moved || a.inv_mass > 0;
      b.moved = b.moved || b.inv_mass > 0;
    }
  }
  return deepest;
}

}  // namespace

float deepest_solved_contact(b2World& world) {
  SolvedContacts s = solved_contacts(world);
  return pass(s, false) / b2_linearSlop;
}

TighteningResult tighten_positions(b2World& world, float tolerance, int max_passes) {
  TighteningResult r;
  SolvedContacts s = solved_contacts(world);
  const float limit = -tolerance * b2_linearSlop;
  const float before = pass(s, false);
  r.deepest_before = before / b2_linearSlop;
  if (before >= limit) return r;
  while (r.passes < max_passes) {
    const float deepest = pass(s, true);
    ++r.passes;
    r.deepest_last_pass = deepest / b2_linearSlop;
    if (deepest >= limit) break;
  }
  for (const BodyPosition& p : s.bodies)
    if (p.moved) {
      const b2Transform xf = transform_of(p.centre, p.angle, p.local_centre);
      p.body->SetTransform(xf.p, p.angle);
    }
  return r;
}

}  // namespace clogbox

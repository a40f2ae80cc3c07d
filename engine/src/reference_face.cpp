#include "reference_face.h"

namespace clogbox {
namespace {

// Box2D 2.2's tolerances for taking polygon B's face over A's (b2CollidePolygons, before 2.3).
constexpr float kRelativeTolerance = 0.98f;
constexpr float kAbsoluteTolerance = 0.001f;  // Box2D length units, one d in clogbox's world

struct Placed {
  const b2PolygonShape& shape;
  const b2Transform& xf;
};

int next_index(int i, int count) { return i + 1 < count ? i + 1 : 0; }
int previous_index(int i, int count) { return i > 0 ? i - 1 : count - 1; }

// How far p2 lies beyond face `face` of p1, along that face's normal: the separation of p1's
// face from p2's vertex deepest along it (negative when they overlap). Computed in world
// coordinates as Box2D 2.2 did.
float face_separation(const Placed& p1, int face, const Placed& p2) {
  const b2Vec2 normal_world = b2Mul(p1.xf.q, p1.shape.m_normals[face]);
  const b2Vec2 normal_in_2 = b2MulT(p2.xf.q, normal_world);
  int deepest = 0;
  float min_dot = b2_maxFloat;
  for (int i = 0; i < p2.shape.m_count; ++i) {
    const float dot = b2Dot(p2.shape.m_vertices[i], normal_in_2);
    if (dot < min_dot) {
      min_dot = dot;
      deepest = i;
    }
  }
  const b2Vec2 v1 = b2Mul(p1.xf, p1.shape.m_vertices[face]);
  const b2Vec2 v2 = b2Mul(p2.xf, p2.shape.m_vertices[deepest]);
  return b2Dot(v2 - v1, normal_world);
}

struct FaceSeparation {
  int face = 0;
  float separation = 0;
};

// Box2D 2.2's search of p1's faces: from the face whose normal points most nearly at p2's
// centroid, step to the neighbour with the larger separation while it grows.
FaceSeparation climb_to_max_separation(const Placed& p1, const Placed& p2) {
  const int count = p1.shape.m_count;
  const b2Vec2 towards =
      b2MulT(p1.xf.q, b2Mul(p2.xf, p2.shape.m_centroid) - b2Mul(p1.xf, p1.shape.m_centroid));
  int start = 0;
  float max_dot = -b2_maxFloat;
  for (int i = 0; i < count; ++i) {
    const float dot = b2Dot(p1.shape.m_normals[i], towards);
    if (dot > max_dot) {
      max_dot = dot;
      start = i;
    }
  }
  const float here = face_separation(p1, start, p2);
  const int prev = previous_index(start, count), next = next_index(start, count);
  const float s_prev = face_separation(p1, prev, p2), s_next = face_separation(p1, next, p2);
  // The direction to climb: towards the larger neighbour, the previous one winning only if it
  // beats both (Box2D's order of tests); none when the start is the larger.
  int step = 0;
  FaceSeparation best{start, here};
  if (s_prev > here && s_prev > s_next) {
    step = -1;
    best = {prev, s_prev};
  } else if (s_next > here) {
    step = 1;
    best = {next, s_next};
  }
  if (step == 0) return best;
  for (;;) {
    const int face = step < 0 ? previous_index(best.face, count) : next_index(best.face, count);
    const float s = face_separation(p1, face, p2);
    if (!(s > best.separation)) return best;
    best = {face, s};
  }
}

}  // namespace

ReferenceFaceChoice hill_climb_reference_face(const b2PolygonShape& a, const b2Transform& xa,
                                              const b2PolygonShape& b, const b2Transform& xb) {
  ReferenceFaceChoice choice;
  const float total_radius = a.m_radius + b.m_radius;
  const FaceSeparation on_a = climb_to_max_separation({a, xa}, {b, xb});
  if (on_a.separation > total_radius) {
    choice.separated = true;
    return choice;
  }
  const FaceSeparation on_b = climb_to_max_separation({b, xb}, {a, xa});
  if (on_b.separation > total_radius) {
    choice.separated = true;
    return choice;
  }
  choice.on_b = on_b.separation > kRelativeTolerance * on_a.separation + kAbsoluteTolerance;
  choice.face = choice.on_b ? on_b.face : on_a.face;
  return choice;
}

ReferenceFaceChoice manifold_face(const b2Manifold& manifold) {
  ReferenceFaceChoice choice;
  // Box2D writes the reference face's index as feature A of every point, and swaps A and B when
  // the face is polygon B's.
  choice.on_b = manifold.type == b2Manifold::e_faceB;
  const b2ContactFeature& f = manifold.points[0].id.cf;
  choice.face = choice.on_b ? f.indexB : f.indexA;
  return choice;
}

b2Manifold manifold_on_face(const b2PolygonShape& a, const b2Transform& xa, const b2PolygonShape& b,
                            const b2Transform& xb, const ReferenceFaceChoice& choice) {
  b2Manifold m{};  // every field zero: no points until the clipping leaves some
  m.type = choice.on_b ? b2Manifold::e_faceB : b2Manifold::e_faceA;
  const Placed ref = choice.on_b ? Placed{b, xb} : Placed{a, xa};
  const Placed inc = choice.on_b ? Placed{a, xa} : Placed{b, xb};
  const float total_radius = a.m_radius + b.m_radius;
  const int face = choice.face;

  // The incident face: the one of the other polygon most opposed to the reference normal.
  const b2Vec2 ref_normal_in_inc = b2MulT(inc.xf.q, b2Mul(ref.xf.q, ref.shape.m_normals[face]));
  int incident = 0;
  float min_dot = b2_maxFloat;
  for (int i = 0; i < inc.shape.m_count; ++i) {
    const float dot = b2Dot(ref_normal_in_inc, inc.shape.m_normals[i]);
    if (dot < min_dot) {
      min_dot = dot;
      incident = i;
    }
  }
  b2ClipVertex incident_face[2];
  const int incident_ends[2] = {incident, next_index(incident, inc.shape.m_count)};
  for (int k = 0; k < 2; ++k) {
    incident_face[k].v = b2Mul(inc.xf, inc.shape.m_vertices[incident_ends[k]]);
    incident_face[k].id.cf.indexA = static_cast<uint8>(face);
    incident_face[k].id.cf.indexB = static_cast<uint8>(incident_ends[k]);
    incident_face[k].id.cf.typeA = b2ContactFeature::e_face;
    incident_face[k].id.cf.typeB = b2ContactFeature::e_vertex;
  }

  // Clip the incident face to the reference face's side planes, widened by both skins.
  const int iv1 = face, iv2 = next_index(face, ref.shape.m_count);
  b2Vec2 v11 = ref.shape.m_vertices[iv1];
  b2Vec2 v12 = ref.shape.m_vertices[iv2];
  b2Vec2 local_tangent = v12 - v11;
  local_tangent.Normalize();
  const b2Vec2 local_normal = b2Cross(local_tangent, 1.0f);
  const b2Vec2 plane_point = 0.5f * (v11 + v12);
  const b2Vec2 tangent = b2Mul(ref.xf.q, local_tangent);
  const b2Vec2 normal = b2Cross(tangent, 1.0f);
  v11 = b2Mul(ref.xf, v11);
  v12 = b2Mul(ref.xf, v12);
  const float front_offset = b2Dot(normal, v11);
  const float side_offset1 = -b2Dot(tangent, v11) + total_radius;
  const float side_offset2 = b2Dot(tangent, v12) + total_radius;
  b2ClipVertex clipped1[2], clipped2[2];
  if (b2ClipSegmentToLine(clipped1, incident_face, -tangent, side_offset1, iv1) < 2) return m;
  if (b2ClipSegmentToLine(clipped2, clipped1, tangent, side_offset2, iv2) < 2) return m;

  m.localNormal = local_normal;
  m.localPoint = plane_point;
  for (const b2ClipVertex& cv : clipped2) {
    if (b2Dot(normal, cv.v) - front_offset > total_radius) continue;
    b2ManifoldPoint& p = m.points[m.pointCount++];
    p.localPoint = b2MulT(inc.xf, cv.v);
    p.normalImpulse = 0;
    p.tangentImpulse = 0;
    p.id = cv.id;
    if (choice.on_b) {  // features as seen from A and B, not from the reference and incident
      const b2ContactFeature f = cv.id.cf;
      p.id.cf.indexA = f.indexB;
      p.id.cf.indexB = f.indexA;
      p.id.cf.typeA = f.typeB;
      p.id.cf.typeB = f.typeA;
    }
  }
  return m;
}

void HillClimbReferenceFace::PreSolve(b2Contact* contact, const b2Manifold* old_manifold) {
  const b2Fixture* fa = contact->GetFixtureA();
  const b2Fixture* fb = contact->GetFixtureB();
  if (fa->GetType() != b2Shape::e_polygon || fb->GetType() != b2Shape::e_polygon) return;
  b2Manifold* manifold = contact->GetManifold();
  if (manifold->pointCount == 0) return;  // PreSolve sees touching contacts only; defensive
  ++polygon_contacts_;
  const auto& a = *static_cast<const b2PolygonShape*>(fa->GetShape());
  const auto& b = *static_cast<const b2PolygonShape*>(fb->GetShape());
  const b2Transform& xa = fa->GetBody()->GetTransform();
  const b2Transform& xb = fb->GetBody()->GetTransform();
  const ReferenceFaceChoice old_rule = hill_climb_reference_face(a, xa, b, xb);
  if (!old_rule.separated && old_rule.same_face(manifold_face(*manifold))) return;

  // No points when the old rule found the pair apart, or its face clips to nothing.
  const b2Manifold rebuilt =
      old_rule.separated ? b2Manifold{} : manifold_on_face(a, xa, b, xb, old_rule);
  if (rebuilt.pointCount == 0) {
    // Box2D 2.2 had no contact here: not solved, and nothing to warm-start from next step.
    contact->SetEnabled(false);
    for (int i = 0; i < manifold->pointCount; ++i) {
      manifold->points[i].normalImpulse = 0;
      manifold->points[i].tangentImpulse = 0;
    }
    ++dropped_;
    return;
  }
  *manifold = rebuilt;
  // Box2D's warm start (b2Contact::Update): a point takes the impulses of last step's point
  // with the same feature id.
  for (int i = 0; i < manifold->pointCount; ++i) {
    b2ManifoldPoint& p = manifold->points[i];
    for (int j = 0; j < old_manifold->pointCount; ++j) {
      const b2ManifoldPoint& q = old_manifold->points[j];
      if (q.id.key == p.id.key) {
        p.normalImpulse = q.normalImpulse;
        p.tangentImpulse = q.tangentImpulse;
        break;
      }
    }
  }
  ++rebuilt_;
}

}  // namespace clogbox

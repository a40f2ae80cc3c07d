// Box2D 2.2's choice of reference face for two polygons in contact, emulated in Box2D 2.4
// (Config::reference_face).
//
// Box2D builds a polygon-polygon contact on one face, the reference face: the face, of either
// polygon, along whose normal the two are most separated. Box2D 2.3 (2013) changed how that face
// is found. Up to 2.2 (2.1 included) Box2D started from the face of each polygon whose normal
// points most nearly at the other's centroid and climbed to a neighbouring face while the
// separation grew (a local search), and it took the second polygon's face only when its
// separation exceeded 0.98 times the first's plus 0.001 length units. From 2.3 on it searches
// every face and takes the second polygon's when its separation exceeds the first's by a tenth of
// the linear slop (0.0005). The two rules part only where the two best faces are nearly parallel,
// which is how two sides come to rest on each other, or where the climb stops short. The rest of
// the contact (the incident face, the clipping, the points) is built the same way by both.
//
// Emulated before the solver sees a contact (b2ContactListener::PreSolve): where the 2.2 rule
// picks another face than Box2D did, the manifold is rebuilt on that face with Box2D's own
// clipping (b2ClipSegmentToLine), and each new point takes last step's impulses from the point of
// the same feature id, as Box2D's warm start does. Where the 2.2 rule finds no contact (its climb
// found a separating face, or nothing survives the clipping) the contact is not solved this step.
// Not emulated: a pair that Box2D 2.4 finds apart and 2.2 would have found touching never reaches
// PreSolve. Edge shapes (the default walls) did not exist in 2.2 and are left to Box2D.
#pragma once

#include <box2d/box2d.h>

namespace clogbox {

// One polygon-polygon contact's reference face: polygon B's (Box2D's "flip") or A's, and its index.
struct ReferenceFaceChoice {
  bool separated = false;  // a separating face was found: no contact
  bool on_b = false;
  int face = 0;
  bool same_face(const ReferenceFaceChoice& o) const { return on_b == o.on_b && face == o.face; }
};

// The reference face of polygons a (at xa) and b (at xb) as Box2D 2.2 chose it.
ReferenceFaceChoice hill_climb_reference_face(const b2PolygonShape& a, const b2Transform& xa,
                                              const b2PolygonShape& b, const b2Transform& xb);

// The face a manifold of two polygons was built on (it must have at least one point).
ReferenceFaceChoice manifold_face(const b2Manifold& manifold);

// The manifold of a and b built on `choice`'s face, as Box2D builds one on the face it chose:
// the incident face, the clipping, the points and their feature ids; impulses zero. No points
// when the clipping leaves fewer than two or none lies within the two skins.
b2Manifold manifold_on_face(const b2PolygonShape& a, const b2Transform& xa, const b2PolygonShape& b,
                            const b2Transform& xb, const ReferenceFaceChoice& choice);

// The listener that applies the 2.2 rule. One per world, called by its step only.
class HillClimbReferenceFace : public b2ContactListener {
 public:
  void PreSolve(b2Contact* contact, const b2Manifold* old_manifold) override;
  // Counted once per step each, for tests and diagnostics: polygon-polygon contacts seen, those
  // rebuilt on another face, and those the 2.2 rule found apart (not solved).
  long long polygon_contacts() const { return polygon_contacts_; }
  long long rebuilt() const { return rebuilt_; }
  long long dropped() const { return dropped_; }

 private:
  long long polygon_contacts_ = 0, rebuilt_ = 0, dropped_ = 0;
};

}  // namespace clogbox

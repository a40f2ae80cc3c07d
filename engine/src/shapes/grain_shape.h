// A grain shape as one part (docs/architecture.md, "Adding things": a shape): its geometry and
// outline, its Box2D shapes, its tests for the random fill and its stable id. A new shape is one
// class derived from GrainShape in its own file plus one line in shape_registry.cpp (and its
// enumerator in Shape, the id that journals, configurations and run seeds store).
#pragma once

#include <box2d/box2d.h>

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "clogbox/config.h"
#include "clogbox/geometry.h"

namespace clogbox {

// Where the fill puts a grain: its centre and orientation, in the float precision Box2D uses.
struct Placement {
  float x, y, angle;
};

// One shape built for one configuration: its size criterion fixes the geometry, Box2D's skin
// (Config::polygon_skin) the collision shapes.
class GrainShape {
 public:
  explicit GrainShape(GrainGeometry geometry) : geometry_(std::move(geometry)) {}
  virtual ~GrainShape() = default;
  GrainShape(const GrainShape&) = delete;
  GrainShape& operator=(const GrainShape&) = delete;

  // Sizes in d, the outline for drawing, the shape's id.
  const GrainGeometry& geometry() const { return geometry_; }

  // The Box2D shapes of one grain in its body frame, one fixture each (one for a disk or a convex
  // polygon; a concave or rounded shape may be several). Owned by this object, listed once by
  // the derived class's constructor (set_box2d_shapes): the contact loops read the list often.
  const std::vector<const b2Shape*>& box2d_shapes() const { return shapes_; }

  // How far Box2D's collision surface reaches beyond the outline (polygons carry the skin, a
  // circle does not): the fill keeps this clear of the walls, so nothing starts in contact.
  virtual double skin() const = 0;

  // Fill: the grain at `p` lies inside the box 0 <= x <= width, y >= 0 with `margin` to spare.
  // By default every outline vertex is tested.
  virtual bool inside_box(const Placement& p, double width, double margin) const;

  // Fill: grains at `p` and `q`, whose centres are closer than 2 R + 2 margins, overlap. By
  // default any pair of their Box2D shapes overlapping (b2TestOverlap).
  virtual bool overlaps(const Placement& p, const Placement& q) const;

 protected:
  void set_box2d_shapes(std::vector<const b2Shape*> shapes) { shapes_ = std::move(shapes); }

 private:
  GrainGeometry geometry_;
  std::vector<const b2Shape*> shapes_;
};

// One entry of the registry: the shape's id, its name in flags, JSON and journals, and how to
// build it. The id is written into journals and mixed into run seeds: never change or reuse one.
struct ShapeRegistration {
  Shape id;
  std::string name;
  std::function<std::unique_ptr<GrainShape>(SizeCriterion, float skin)> make;
};

// The registered shapes in registration order (the built-in ones: disk, triangle ... octagon).
const std::vector<ShapeRegistration>& shape_registry();
const ShapeRegistration* find_shape_registration(Shape id);

// Adds a shape at run time (an extension linked into a program, or a test). Call it before any
// simulation or front end starts: the registry is not locked. Throws std::invalid_argument when
// the id or the name is taken or the name is empty.
void register_shape(ShapeRegistration registration);

// The part for `id`; throws std::invalid_argument for an id nobody registered.
std::unique_ptr<GrainShape> make_grain_shape(Shape id, SizeCriterion criterion, float skin);

}  // namespace clogbox

// The defaults every shape may keep: the fill's tests from the outline and the Box2D shapes.
#include "shapes/grain_shape.h"

#include <cmath>

namespace clogbox {

bool GrainShape::inside_box(const Placement& p, double width, double margin) const {
  const double angle = p.angle;  // in double, as the simulation turns the outline
  const double c = std::cos(angle), s = std::sin(angle);
  for (const Vec2& v : geometry_.local_vertices) {
    const double vx = p.x + c * v.x - s * v.y, vy = p.y + s * v.x + c * v.y;
    if (vx < margin || vx > width - margin || vy < margin) return false;
  }
  return true;
}

bool GrainShape::overlaps(const Placement& p, const Placement& q) const {
  b2Transform a, b;
  a.Set(b2Vec2(p.x, p.y), p.angle);
  b.Set(b2Vec2(q.x, q.y), q.angle);
  const auto& shapes = box2d_shapes();
  for (const b2Shape* sa : shapes)
    for (const b2Shape* sb : shapes)
      if (b2TestOverlap(sa, 0, sb, 0, a, b)) return true;
  return false;
}

}  // namespace clogbox

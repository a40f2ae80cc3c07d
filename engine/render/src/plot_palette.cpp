// One colour and one marker per grain shape, for every plot and snapshot of the project.
#include "clogbox/geometry.h"
#include "clogbox/render/figures.h"

namespace clogbox::render {
namespace {

constexpr Color rgb(int r, int g, int b) {
  return {static_cast<float>(r) / 255.0f, static_cast<float>(g) / 255.0f,
          static_cast<float>(b) / 255.0f, 1.0f};
}

}  // namespace

Color shape_color(Shape shape) {
  switch (shape) {  // Okabe & Ito (2008)
    case Shape::kDisk:
      return rgb(0, 0, 0);
    case Shape::kTriangle:
      return rgb(230, 159, 0);
    case Shape::kSquare:
      return rgb(86, 180, 233);
    case Shape::kPentagon:
      return rgb(0, 158, 115);
    case Shape::kHexagon:
      return rgb(0, 114, 178);
    case Shape::kHeptagon:
      return rgb(213, 94, 0);
    case Shape::kOctagon:
      return rgb(204, 121, 167);
  }
  // A shape registered later (shapes/shape_registry.cpp) has no colour of its own: it takes one
  // of these by its id, so that two such shapes in one figure differ and none looks like a
  // built-in. Tol's muted scheme, without its pale colours (too faint on white, as Okabe & Ito's
  // yellow) and its greys.
  static constexpr Color kRegistered[] = {rgb(136, 34, 85),   rgb(68, 170, 153), rgb(153, 153, 51),
                                          rgb(204, 102, 119), rgb(51, 34, 136),  rgb(170, 68, 153)};
  constexpr unsigned kCount = sizeof(kRegistered) / sizeof(kRegistered[0]);
  return kRegistered[static_cast<unsigned>(shape) % kCount];
}

Marker shape_marker(Shape shape) {
  Marker m;
  // The shape's own outline: a circle for a round grain, else a polygon of as many vertices.
  const GrainGeometry g = make_grain_geometry(shape, SizeCriterion::kArea);
  m.vertices = g.round ? 0 : static_cast<int>(g.local_vertices.size());
  return m;
}

}  // namespace clogbox::render

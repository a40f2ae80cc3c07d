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
  return rgb(128, 128, 128);  // a shape registered later (no colour of its own): neutral grey
}

Marker shape_marker(Shape shape) {
  Marker m;
  // The shape's own outline: a circle for a round grain, else a polygon of as many vertices.
  const GrainGeometry g = make_grain_geometry(shape, SizeCriterion::kArea);
  m.vertices = g.round ? 0 : static_cast<int>(g.local_vertices.size());
  return m;
}

}  // namespace clogbox::render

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

void style_shape_at_aperture(Series& series, Shape shape, int aperture_rank) {
  const int rank = aperture_rank < 0 ? 0 : aperture_rank;
  // Towards white: 0, 35% and 60% of the way. The darkest shape (disks, black) stays well apart
  // from white at 60%, and each tint keeps its hue, so the legend still says which shape.
  static constexpr float kTint[] = {0.0f, 0.35f, 0.6f};
  const float t = kTint[rank / 2 < 2 ? rank / 2 : 2];
  const Color c = shape_color(shape);
  series.color = {c.r + (1 - c.r) * t, c.g + (1 - c.g) * t, c.b + (1 - c.b) * t, c.a};
  series.marker = shape_marker(shape);
  series.marker.filled = rank % 2 == 0;
}

}  // namespace clogbox::render

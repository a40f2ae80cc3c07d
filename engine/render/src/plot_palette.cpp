// One colour and one marker per grain shape, for every plot and snapshot of the project.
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
  return rgb(128, 128, 128);  // not a shape of the enum: neutral grey
}

Marker shape_marker(Shape shape) {
  Marker m;
  m.vertices = vertex_count(shape);  // 0 (disk) is the circle
  return m;
}

}  // namespace clogbox::render

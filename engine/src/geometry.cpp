// Grain sizes by criterion (docs/physics.md, "Grains"): R_n from the disk's area, diameter or
// perimeter.
#include "clogbox/geometry.h"

#include <cmath>

namespace clogbox {

namespace {
constexpr double kPi = 3.14159265358979323846;
}

GrainGeometry make_grain_geometry(Shape shape, SizeCriterion criterion) {
  GrainGeometry g;
  g.shape = shape;
  g.vertices = vertex_count(shape);
  const int n = g.vertices;
  if (n == 0) {  // the disk of diameter 1 defines the unit whatever the criterion
    g.circumradius = g.inradius = 0.5;
    g.area = kPi / 4;
    g.perimeter = kPi;
    return g;
  }
  double r = 0.5;
  switch (criterion) {
    case SizeCriterion::kArea:  // (n/2) R^2 sin(2 pi/n) = pi/4
      r = std::sqrt(2 * (kPi / 4) / (n * std::sin(2 * kPi / n)));
      break;
    case SizeCriterion::kCircumdiameter:  // 2 R = 1
      r = 0.5;
      break;
    case SizeCriterion::kPerimeter:  // 2 n R sin(pi/n) = pi
      r = kPi / (2 * n * std::sin(kPi / n));
      break;
  }
  g.circumradius = r;
  g.inradius = r * std::cos(kPi / n);
  g.area = 0.5 * n * r * r * std::sin(2 * kPi / n);
  g.perimeter = 2 * n * r * std::sin(kPi / n);
  for (int i = 0; i < n; ++i) {
    const double a = 2 * kPi * i / n;
    g.local_vertices.push_back({r * std::cos(a), r * std::sin(a)});
  }
  return g;
}

std::vector<Vec2> grain_outline(const GrainGeometry& g, double x, double y, double angle,
                                int disk_points) {
  std::vector<Vec2> out;
  const double c = std::cos(angle), s = std::sin(angle);
  if (g.vertices == 0) {
    for (int i = 0; i < disk_points; ++i) {
      const double a = angle + 2 * kPi * i / disk_points;
      out.push_back({x + g.circumradius * std::cos(a), y + g.circumradius * std::sin(a)});
    }
    return out;
  }
  for (const Vec2& v : g.local_vertices)
    out.push_back({x + c * v.x - s * v.y, y + s * v.x + c * v.y});
  return out;
}

}  // namespace clogbox

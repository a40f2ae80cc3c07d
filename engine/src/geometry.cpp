// Outlines of grains placed in the silo, from the geometry their shape part gives
// (engine/src/shapes/).
#include "clogbox/geometry.h"

#include <cmath>

namespace clogbox {

namespace {
constexpr double kPi = 3.14159265358979323846;
}

std::vector<Vec2> grain_outline(const GrainGeometry& g, double x, double y, double angle,
                                int disk_points) {
  std::vector<Vec2> out;
  const double c = std::cos(angle), s = std::sin(angle);
  if (g.round) {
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

// Markers: circles and regular polygons of equal area, so that no shape looks heavier than
// another (the same rule as the grains' default size criterion).
#include <algorithm>
#include <cmath>

#include "plot_internal.h"

namespace clogbox::render::plot_detail {
namespace {

constexpr double kPi = 3.14159265358979323846;

std::vector<Point> polygon(Point c, int n, float radius) {
  // Circumradius of the n-gon whose area is pi r^2: (n/2) R^2 sin(2 pi/n) = pi r^2.
  const double R = radius * std::sqrt(2 * kPi / (n * std::sin(2 * kPi / n)));
  // A vertex at the top for odd n (triangles point up); a flat top for even n (squares, not
  // diamonds).
  const double start = -kPi / 2 + (n % 2 == 0 ? kPi / n : 0);
  std::vector<Point> pts;
  for (int i = 0; i < n; ++i) {
    const double a = start + 2 * kPi * i / n;
    pts.push_back(
        {c.x + static_cast<float>(R * std::cos(a)), c.y + static_cast<float>(R * std::sin(a))});
  }
  return pts;
}

}  // namespace

void draw_marker(DrawList& out, Point p, const Marker& marker, Color fill, const PlotStyle& style) {
  if (!marker.visible) return;
  const float r = marker.radius_px > 0 ? marker.radius_px : style.marker_radius_px;
  const int n = marker.vertices >= 3 && marker.vertices <= 16 ? marker.vertices : 24;
  const auto pts = polygon(p, n, r);
  const float outline = std::max(1.0f, 0.18f * r);
  if (marker.filled) {
    out.fill_convex(pts, fill);
    out.stroke_closed(pts, outline, style.marker_outline);
  } else {
    out.stroke_closed(pts, 1.5f * outline, fill);
  }
}

}  // namespace clogbox::render::plot_detail

// Packing fraction of a settled pile, away from the walls and the free surface (tap protocol).
#include <algorithm>
#include <cmath>

#include "clogbox/simulation.h"

namespace clogbox {

double measure_packing_fraction(const std::vector<Vec2>& centres, const GrainGeometry& geometry,
                                double width, double base_y) {
  if (centres.size() < 10) return 0;
  std::vector<double> ys;
  for (const Vec2& c : centres) ys.push_back(c.y - base_y);
  std::sort(ys.begin(), ys.end());
  // The free surface: the 98th percentile of heights, so a few grains perched on top do not
  // count as the surface. The region stays 3 d below it and 2 d clear of the walls and base,
  // where the wall-induced layering is gone.
  const double surface = ys[size_t(0.98 * double(ys.size() - 1))];
  const double x0 = 2, x1 = width - 2, y0 = 2, y1 = surface - 3;
  if (x1 - x0 < 1 || y1 - y0 < 1) return 0;
  // Centre counting: each grain whose centre is inside counts its whole area. Unbiased for a
  // homogeneous packing; its error is the grains cut by the region's edges, O(perimeter / area).
  int64_t inside = 0;
  for (const Vec2& c : centres) {
    const double y = c.y - base_y;
    inside += c.x >= x0 && c.x < x1 && y >= y0 && y < y1;
  }
  return double(inside) * geometry.area / ((x1 - x0) * (y1 - y0));
}

}  // namespace clogbox

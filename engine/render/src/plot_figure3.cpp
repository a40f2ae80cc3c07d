// Figure 3: the jamming probability J_N(D) of every shape, one panel per N.
#include <algorithm>
#include <limits>

#include "clogbox/render/figures.h"

namespace clogbox::render {

Plot jamming_plot(const std::vector<ShapeSweep>& shapes, int n, const std::string& title) {
  Plot p;
  p.title = title;
  p.x.title = "aperture D / d";
  // Appended rather than "J" + ...: GCC 12 warns (-Wrestrict, a false positive) on the latter.
  p.y.title = std::string("J").append(subscript_number(n)).append("(D)");
  // A probability: the whole [0, 1] always, a little wider so points at 0 and 1 stay visible.
  p.y.min = -0.03;
  p.y.max = 1.03;

  double dmin = std::numeric_limits<double>::infinity(), dmax = -dmin;
  std::vector<int64_t> counts;
  for (const auto& sh : shapes)
    for (const auto& pt : sh.points) {
      const auto it = pt.jamming.find(n);
      if (it == pt.jamming.end() || it->second.trials == 0) continue;
      dmin = std::min(dmin, pt.aperture);
      dmax = std::max(dmax, pt.aperture);
      counts.push_back(it->second.trials);
    }
  const double span = dmax > dmin ? dmax - dmin : 1.0;
  const double k = static_cast<double>(shapes.size());

  for (size_t i = 0; i < shapes.size(); ++i) {
    Series s;
    s.label = shape_name(shapes[i].shape);
    s.color = shape_color(shapes[i].shape);
    s.marker = shape_marker(shapes[i].shape);
    s.line = true;
    const double dodge = k > 1 ? 0.03 * span * (static_cast<double>(i) / (k - 1) - 0.5) : 0;
    auto pts = shapes[i].points;
    std::sort(pts.begin(), pts.end(),
              [](const SweepPoint& a, const SweepPoint& b) { return a.aperture < b.aperture; });
    for (const auto& pt : pts) {
      const auto it = pt.jamming.find(n);
      if (it == pt.jamming.end() || it->second.trials == 0) continue;
      s.x.push_back(pt.aperture + dodge);
      s.y.push_back(it->second.value);
      s.y_low.push_back(it->second.low);
      s.y_high.push_back(it->second.high);
    }
    p.series.push_back(std::move(s));
  }
  p.legend = LegendPosition::kBest;
  p.annotations = {avalanche_count_text(counts) + " per point, bars: 95% Wilson intervals"};
  return p;
}

Figure figure3(const std::vector<ShapeSweep>& shapes, const std::vector<int>& ns) {
  Figure f;
  for (size_t i = 0; i < ns.size(); ++i) {
    std::string title = "(";
    title.append(1, static_cast<char>('a' + i % 26)).append(") N = ").append(std::to_string(ns[i]));
    Plot p = jamming_plot(shapes, ns[i], title);
    if (i > 0) p.legend = LegendPosition::kNone;  // one legend serves every panel
    f.panels.push_back(std::move(p));
  }
  return f;
}

}  // namespace clogbox::render

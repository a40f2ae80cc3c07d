// The legend: one row per labelled series (a line sample and / or its marker, then the label), in
// a box with the plot's background inside a corner of the axes, or beside them on the right.
#include <algorithm>
#include <array>
#include <cmath>

#include "plot_internal.h"

namespace clogbox::render::plot_detail {
namespace {

constexpr float kInkStepPx = 3;  // spacing of the samples along lines and error bars

// The data in pixels: markers, and samples along lines and error bars.
struct Ink {
  PixelRect axes;         // only what lies inside can be hidden by a legend
  std::vector<Point> at;  // samples of lines and error bars
  struct Mark {
    Point centre;
    float radius;
  };
  std::vector<Mark> markers;  // whole markers: one that the box only grazes is hidden too
  void add(Point p) { at.push_back(p); }
  // Samples of the part of a-b inside the axes (Liang-Barsky clipping), so a fit line that runs
  // far off the axes costs no more than its visible part.
  void add_segment(Point a, Point b) {
    float t0 = 0, t1 = 1;
    const float dx = b.x - a.x, dy = b.y - a.y;
    const float p[4] = {-dx, dx, -dy, dy};
    const float q[4] = {a.x - axes.x0, axes.x1 - a.x, a.y - axes.y0, axes.y1 - a.y};
    for (int i = 0; i < 4; ++i) {
      if (p[i] == 0) {
        if (q[i] < 0) return;  // parallel to this edge and outside it
        continue;
      }
      const float r = q[i] / p[i];
      if (p[i] < 0)
        t0 = std::max(t0, r);
      else
        t1 = std::min(t1, r);
    }
    if (!(t0 <= t1)) return;
    const Point c{a.x + t0 * dx, a.y + t0 * dy};
    b = {a.x + t1 * dx, a.y + t1 * dy};
    a = c;
    const float len = std::hypot(b.x - a.x, b.y - a.y);
    if (!std::isfinite(len)) return;  // clipped to the axes, so only from non-finite ends
    const int n = std::max(1, static_cast<int>(len / kInkStepPx));
    for (int i = 0; i <= n; ++i) {
      const float t = static_cast<float>(i) / static_cast<float>(n);
      add({a.x + t * (b.x - a.x), a.y + t * (b.y - a.y)});
    }
  }
};

Ink data_ink(const Plot& plot, const PlotLayout& layout, const PlotStyle& style) {
  Ink ink;
  ink.axes = layout.axes;
  const AxisMap &xm = layout.x, &ym = layout.y;
  for (size_t si = 0; si < plot.series.size(); ++si) {
    const Series& s = plot.series[si];
    const auto& pts = si < layout.points.size() ? layout.points[si] : std::vector<Point>{};
    const float radius = s.marker.radius_px > 0 ? s.marker.radius_px : style.marker_radius_px;
    for (const Point& p : pts)
      if (s.marker.visible) ink.markers.push_back({p, radius});
    if (s.line)
      for (size_t i = 1; i < pts.size(); ++i) ink.add_segment(pts[i - 1], pts[i]);
    const size_t n = std::min({s.x.size(), s.y.size(), s.y_low.size(), s.y_high.size()});
    for (size_t i = 0; i < n; ++i) {
      if (!xm.valid(s.x[i]) || !ym.valid(s.y[i])) continue;
      const float x = xm.map(s.x[i]);
      const float y0 = ym.valid(s.y_low[i]) ? ym.map(s.y_low[i]) : layout.axes.y1;
      const float y1 = ym.valid(s.y_high[i]) ? ym.map(s.y_high[i]) : layout.axes.y1;
      ink.add_segment({x, y0}, {x, y1});
    }
  }
  return ink;
}

// What the box would hide: a line sample counts 1, a marker (a measurement) as much as a few
// pixels of line.
float hidden(const Ink& ink, PixelRect box) {
  constexpr float kMarkerWeight = 8;
  float sum = 0;
  for (const Point& p : ink.at)
    if (box.contains(p, 2)) sum += 1;
  for (const auto& m : ink.markers)
    if (box.contains(m.centre, m.radius + 2)) sum += kMarkerWeight;
  return sum;
}

std::vector<const Series*> labelled(const Plot& plot) {
  std::vector<const Series*> rows;
  for (const auto& s : plot.series)
    if (!s.label.empty()) rows.push_back(&s);
  return rows;
}

// The box's measures for a legend text size fs: padding, sample, gap and row height.
struct LegendMetrics {
  float row_h, pad, sample_w, gap;
  explicit LegendMetrics(float fs)
      : row_h(1.45f * fs), pad(0.5f * fs), sample_w(2.2f * fs), gap(0.5f * fs) {}
};

}  // namespace

float legend_margin(const PlotStyle& style) { return 0.6f * style.legend_px; }

float legend_width(const Plot& plot, const PlotStyle& style) {
  const std::vector<const Series*> rows = labelled(plot);
  if (plot.legend == LegendPosition::kNone || rows.empty()) return 0;
  const LegendMetrics m(style.legend_px);
  float label_w = 0;
  for (const Series* s : rows) label_w = std::max(label_w, text_width(s->label, style.legend_px));
  return m.pad + m.sample_w + m.gap + label_w + m.pad;
}

std::vector<LegendEntry> draw_legend(DrawList& out, const Plot& plot, const PlotLayout& layout,
                                     const PlotStyle& style) {
  const PixelRect axes = layout.axes;
  const std::vector<const Series*> rows = labelled(plot);
  if (plot.legend == LegendPosition::kNone || rows.empty()) return {};

  const float fs = style.legend_px;
  const LegendMetrics m(fs);
  const float row_h = m.row_h, pad = m.pad, sample_w = m.sample_w, gap = m.gap;
  const float box_w = legend_width(plot, style);
  const float box_h = pad + row_h * static_cast<float>(rows.size()) + pad;
  const float margin = legend_margin(style);

  const auto box_at = [&](LegendPosition where) {
    if (where == LegendPosition::kOutsideRight)
      return PixelRect{axes.x1 + margin, axes.y0, axes.x1 + margin + box_w, axes.y0 + box_h};
    const bool right = where == LegendPosition::kTopRight || where == LegendPosition::kBottomRight;
    const bool top = where == LegendPosition::kTopRight || where == LegendPosition::kTopLeft;
    const float x0 = right ? axes.x1 - margin - box_w : axes.x0 + margin;
    const float y0 = top ? axes.y0 + margin : axes.y1 - margin - box_h;
    return PixelRect{x0, y0, x0 + box_w, y0 + box_h};
  };
  LegendPosition where = plot.legend;
  if (where == LegendPosition::kBest) {
    const Ink ink = data_ink(plot, layout, style);
    const std::array<LegendPosition, 4> corners = {
        LegendPosition::kTopRight, LegendPosition::kTopLeft, LegendPosition::kBottomRight,
        LegendPosition::kBottomLeft};
    float least = hidden(ink, box_at(corners[0]));
    where = corners[0];
    for (size_t i = 1; i < corners.size(); ++i) {
      const float h = hidden(ink, box_at(corners[i]));
      if (h < least) least = h, where = corners[i];  // strictly less: ties keep the earlier corner
    }
  }
  const PixelRect box = box_at(where);
  const float bx0 = box.x0, by0 = box.y0;
  const Point tl{bx0, by0}, br{bx0 + box_w, by0 + box_h};
  out.fill_rect(tl, br, style.background);
  out.stroke_closed({tl, {br.x, tl.y}, br, {tl.x, br.y}}, 1.0f, style.grid);

  std::vector<LegendEntry> entries;
  for (size_t i = 0; i < rows.size(); ++i) {
    const Series& s = *rows[i];
    const float ry0 = by0 + pad + row_h * static_cast<float>(i);
    const float cy = ry0 + 0.5f * row_h;
    const float sx0 = bx0 + pad, sx1 = sx0 + sample_w;
    if (s.line) out.line({sx0, cy}, {sx1, cy}, s.line_px > 0 ? s.line_px : style.line_px, s.color);
    draw_marker(out, {0.5f * (sx0 + sx1), cy}, s.marker, s.color, style);
    out.text(TextItem{{sx1 + gap, cy + centre_to_baseline(fs)},
                      s.label,
                      fs,
                      style.text,
                      TextAnchor::kLeft,
                      false});
    entries.push_back({s.label, s.color, PixelRect{bx0, ry0, bx0 + box_w, ry0 + row_h}});
  }
  return entries;
}

}  // namespace clogbox::render::plot_detail

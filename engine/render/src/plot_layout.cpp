// One plot laid out in a rectangle: margins measured from the real label widths, then grid,
// series (clipped to the axes), frame, ticks, labels and legend, in that order so the frame and
// legend stay on top of the data.
#include <algorithm>
#include <cmath>

#include "plot_internal.h"

namespace clogbox::render {

using namespace plot_detail;

namespace {

// The values of every series that sets the auto range of one axis, error-bar ends included.
std::vector<double> range_values(const Plot& plot, bool x_axis, AxisScale scale) {
  std::vector<double> v;
  const auto take = [&](double d) {
    if (std::isfinite(d) && (scale == AxisScale::kLinear || d > 0)) v.push_back(d);
  };
  for (const auto& s : plot.series) {
    if (!s.affects_range) continue;
    const size_t n = std::min(s.x.size(), s.y.size());
    for (size_t i = 0; i < n; ++i) {
      const AxisMap other{x_axis ? plot.y.scale : plot.x.scale};
      // A point that cannot be drawn (e.g. y <= 0 on a log y axis) does not stretch the x axis.
      if (!other.valid(x_axis ? s.y[i] : s.x[i])) continue;
      if (x_axis) {
        take(s.x[i]);
      } else {
        take(s.y[i]);
        if (i < s.y_low.size()) take(s.y_low[i]);
        if (i < s.y_high.size()) take(s.y_high[i]);
      }
    }
  }
  return v;
}

void draw_series(DrawList& out, const Series& s, const AxisMap& xm, const AxisMap& ym,
                 const PlotStyle& style, PlotLayout& info, std::vector<Point>& pts) {
  const size_t n = std::min(s.x.size(), s.y.size());
  if (s.x.size() != s.y.size())
    info.warnings.push_back("series '" + s.label + "': x and y differ in length; extra ignored");
  std::vector<Point> run;  // a polyline broken wherever a point cannot be drawn
  const auto flush = [&] {
    out.set_tag("curve");
    if (s.line && run.size() >= 2)
      out.stroke_polyline(run, s.line_px > 0 ? s.line_px : style.line_px, s.color);
    run.clear();
  };
  for (size_t i = 0; i < n; ++i) {
    if (!xm.valid(s.x[i]) || !ym.valid(s.y[i])) {
      ++info.skipped_points;
      flush();
      continue;
    }
    const Point p{xm.map(s.x[i]), ym.map(s.y[i])};
    if (!info.axes.contains(p)) ++info.outside_points;
    pts.push_back(p);
    run.push_back(p);
  }
  flush();

  // Error bars: a bar end that cannot be drawn (<= 0 on a log axis) runs to the axis' bottom.
  const float cap = 0.8f * (s.marker.radius_px > 0 ? s.marker.radius_px : style.marker_radius_px);
  out.set_tag("errorbar");
  for (size_t i = 0; i < n; ++i) {
    if (i >= s.y_low.size() || i >= s.y_high.size()) break;
    if (!xm.valid(s.x[i]) || !ym.valid(s.y[i])) continue;
    const float x = xm.map(s.x[i]);
    const float y0 = ym.valid(s.y_low[i]) ? ym.map(s.y_low[i]) : info.axes.y1;
    const float y1 = ym.valid(s.y_high[i]) ? ym.map(s.y_high[i]) : info.axes.y1;
    out.line({x, y0}, {x, y1}, style.errorbar_px, s.color);
    out.line({x - cap, y0}, {x + cap, y0}, style.errorbar_px, s.color);
    out.line({x - cap, y1}, {x + cap, y1}, style.errorbar_px, s.color);
  }
  out.set_tag("marker");
  for (const Point& p : pts) draw_marker(out, p, s.marker, s.color, style);  // over its bars
}

float widest(const std::vector<Tick>& ticks, float size_px) {
  float w = 0;
  for (const auto& t : ticks)
    if (!t.label.empty()) w = std::max(w, text_width(t.label, size_px));
  return w;
}

// One warning per series and kind is enough for a reader; the count is in skipped_points.
void warn_unplottable(const Plot& plot, PlotLayout& info) {
  const auto warn_once = [&](const std::string& msg) {
    if (std::find(info.warnings.begin(), info.warnings.end(), msg) == info.warnings.end())
      info.warnings.push_back(msg);
  };
  for (const auto& s : plot.series) {
    const size_t n = std::min(s.x.size(), s.y.size());
    for (size_t i = 0; i < n; ++i) {
      if (plot.x.scale == AxisScale::kLog && std::isfinite(s.x[i]) && !(s.x[i] > 0))
        warn_once("series '" + s.label + "': x <= 0 on a log axis, not drawn");
      if (plot.y.scale == AxisScale::kLog && std::isfinite(s.y[i]) && !(s.y[i] > 0))
        warn_once("series '" + s.label + "': y <= 0 on a log axis, not drawn");
      if (!std::isfinite(s.x[i]) || !std::isfinite(s.y[i]))
        warn_once("series '" + s.label + "': non-finite value, not drawn");
    }
  }
}

// The title and annotation lines, centred, from `top` down; returns the new top.
float draw_titles(const Plot& plot, PixelRect area, const PlotStyle& st, float top, DrawList& out) {
  out.set_tag("title");
  if (!plot.title.empty()) {
    out.text(TextItem{{0.5f * (area.x0 + area.x1), top + ascent(st.title_px)},
                      plot.title,
                      st.title_px,
                      st.text,
                      TextAnchor::kCenter,
                      false});
    top += 1.3f * st.title_px;
  }
  for (const auto& line : plot.annotations) {
    out.text(TextItem{{0.5f * (area.x0 + area.x1), top + ascent(st.annotation_px)},
                      line,
                      st.annotation_px,
                      st.text,
                      TextAnchor::kCenter,
                      false});
    top += 1.3f * st.annotation_px;
  }
  return top;
}

// Long x labels (a category axis of many arms) that would run into each other when every
// `rows`-th label shares a row (label k in row k % rows).
bool labels_collide(const std::vector<Tick>& ticks, const AxisMap& x_map, const PlotStyle& st,
                    int rows) {
  std::vector<float> row_end(rows, -1e30f);
  int labelled = 0;
  for (const auto& t : ticks) {
    if (t.label.empty()) continue;
    float& prev_end = row_end[labelled++ % rows];
    if (!x_map.valid(t.value)) continue;
    const float half = 0.5f * text_width(t.label, st.tick_px), x = x_map.map(t.value);
    if (x - half < prev_end + 0.5f * st.tick_px) return true;
    prev_end = x + half;
  }
  return false;
}

// The fewest label rows (up to kMaxLabelRows) in which no two x labels of a row collide.
constexpr int kMaxLabelRows = 4;
int x_label_rows(const std::vector<Tick>& ticks, const AxisMap& x_map, const PlotStyle& st) {
  int rows = 1;
  while (rows < kMaxLabelRows && labels_collide(ticks, x_map, st, rows)) ++rows;
  return rows;
}

void draw_grid(const PlotLayout& info, const PlotStyle& st, DrawList& out) {
  const PixelRect& a = info.axes;
  for (const auto& t : info.x_ticks)
    if (t.major)
      out.line({info.x.map(t.value), a.y0}, {info.x.map(t.value), a.y1}, st.grid_px, st.grid);
  for (const auto& t : info.y_ticks)
    if (t.major)
      out.line({a.x0, info.y.map(t.value)}, {a.x1, info.y.map(t.value)}, st.grid_px, st.grid);
}

// The frame, inward ticks and their labels (x labels in `rows` rows, row_step apart).
void draw_frame_and_ticks(const PlotLayout& info, const PlotStyle& st, float label_gap, int rows,
                          float row_step, DrawList& out) {
  const float left = info.axes.x0, top = info.axes.y0, right = info.axes.x1, bottom = info.axes.y1;
  out.set_tag("frame");
  out.stroke_closed({{left, top}, {right, top}, {right, bottom}, {left, bottom}}, st.frame_px,
                    st.frame);
  int labelled = 0;
  for (const auto& t : info.x_ticks) {
    const float x = info.x.map(t.value), len = t.major ? st.tick_len_px : st.minor_tick_len_px;
    out.line({x, bottom}, {x, bottom - len}, st.frame_px, st.frame);
    const float row = static_cast<float>(labelled % rows) * row_step;
    if (!t.label.empty()) ++labelled;
    if (!t.label.empty())
      out.text(TextItem{{x, bottom + label_gap + ascent(st.tick_px) + row},
                        t.label,
                        st.tick_px,
                        st.text,
                        TextAnchor::kCenter,
                        false});
  }
  for (const auto& t : info.y_ticks) {
    const float y = info.y.map(t.value), len = t.major ? st.tick_len_px : st.minor_tick_len_px;
    out.line({left, y}, {left + len, y}, st.frame_px, st.frame);
    if (!t.label.empty())
      out.text(TextItem{{left - label_gap, y + centre_to_baseline(st.tick_px)},
                        t.label,
                        st.tick_px,
                        st.text,
                        TextAnchor::kRight,
                        false});
  }
}

// Axis titles: x under its labels, y rotated left of its labels (its ascent faces left).
void draw_axis_titles(const Plot& plot, PixelRect area, PixelRect axes, const PlotStyle& st,
                      DrawList& out) {
  const float left = axes.x0, top = axes.y0, right = axes.x1, bottom = axes.y1;
  const float pad = st.padding_px;
  out.set_tag("axis-title");
  if (!plot.x.title.empty())
    out.text(TextItem{{0.5f * (left + right), area.y1 - pad - descent(st.axis_title_px)},
                      plot.x.title,
                      st.axis_title_px,
                      st.text,
                      TextAnchor::kCenter,
                      false});
  if (!plot.y.title.empty())
    out.text(TextItem{{area.x0 + pad + ascent(st.axis_title_px), 0.5f * (top + bottom)},
                      plot.y.title,
                      st.axis_title_px,
                      st.text,
                      TextAnchor::kCenter,
                      true});
}

}  // namespace

PlotLayout layout_plot_into(const Plot& plot, PixelRect area, const PlotStyle& st, DrawList& out) {
  PlotLayout info;
  info.area = area;
  out.set_tag("background");
  out.fill_rect({area.x0, area.y0}, {area.x1, area.y1}, st.background);

  warn_unplottable(plot, info);

  const Range xr =
      resolve_range(plot.x, range_values(plot, true, plot.x.scale), info.warnings, "x");
  const Range yr =
      resolve_range(plot.y, range_values(plot, false, plot.y.scale), info.warnings, "y");
  info.x_ticks = ticks_for(plot.x, xr);
  info.y_ticks = ticks_for(plot.y, yr);

  // Vertical stack from the top: title, annotation lines, then the axes.
  const float pad = st.padding_px;
  float top = area.y0 + pad;
  top = draw_titles(plot, area, st, top, out);
  top += 0.6f * st.tick_px;  // the top y label is centred on the frame's top edge

  const float label_gap = 0.45f * st.tick_px;
  float left = area.x0 + pad + widest(info.y_ticks, st.tick_px) + label_gap;
  if (!plot.y.title.empty()) left += 1.35f * st.axis_title_px;
  // The last x label may reach half its width past the frame; a legend beside the axes needs
  // its own width and a margin each side.
  float right_room = 0.5f * widest(info.x_ticks, st.tick_px);
  if (plot.legend == LegendPosition::kOutsideRight)
    right_room = std::max(right_room, legend_width(plot, st) + 2 * legend_margin(st));
  const float right = area.x1 - pad - right_room;
  // Long x labels (a category axis of many arms) that would run into each other take turns
  // in as many rows as they need, each one line lower.
  const AxisMap x_map{plot.x.scale, xr.lo, xr.hi, left, right};
  const int label_rows = x_label_rows(info.x_ticks, x_map, st);
  const float row_step = 1.2f * st.tick_px;
  float bottom =
      area.y1 - pad - label_gap - st.tick_px - static_cast<float>(label_rows - 1) * row_step;
  if (!plot.x.title.empty()) bottom -= 1.35f * st.axis_title_px;
  info.axes = PixelRect{left, top, right, bottom};
  info.x = AxisMap{plot.x.scale, xr.lo, xr.hi, left, right};
  info.y = AxisMap{plot.y.scale, yr.lo, yr.hi, bottom, top};
  if (!(right - left > 10 && bottom - top > 10)) {
    info.warnings.push_back("plot area too small for its labels; nothing drawn");
    info.points.resize(plot.series.size());
    return info;
  }

  out.set_tag("grid");
  if (st.grid_lines) draw_grid(info, st, out);

  out.push_clip({left, top}, {right, bottom});
  info.points.resize(plot.series.size());
  for (size_t i = 0; i < plot.series.size(); ++i)
    draw_series(out, plot.series[i], info.x, info.y, st, info, info.points[i]);
  out.pop_clip();

  draw_frame_and_ticks(info, st, label_gap, label_rows, row_step, out);
  draw_axis_titles(plot, area, info.axes, st, out);

  out.set_tag("legend");
  info.legend = draw_legend(out, plot, info, st);
  out.set_tag("");
  return info;
}

DrawList layout_plot(const Plot& plot, int width_px, int height_px) {
  DrawList out;
  layout_plot_into(plot,
                   PixelRect{0, 0, static_cast<float>(width_px), static_cast<float>(height_px)},
                   default_plot_style(width_px, height_px), out);
  return out;
}

}  // namespace clogbox::render

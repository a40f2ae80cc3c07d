// Scientific plots as plain data, laid out into a DrawList: axes (linear or log) with nice-number
// ticks, series of markers / lines / error bars, a legend and annotation lines. Pure C++ (no GL),
// so the headless program, the viewer and the tests share one layout. figures.h builds the
// paper's Figures 2 and 3 on top of this.
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "clogbox/render/draw_list.h"

namespace clogbox::render {

enum class AxisScale { kLinear, kLog };

struct Axis {
  std::string title;
  AxisScale scale = AxisScale::kLinear;
  // Fixed ends; an unset end is the data's end widened by 4% of the data's span (of its log on a
  // log axis), so no marker sits on the frame. A log axis ignores a fixed end <= 0 and warns.
  std::optional<double> min, max;
  // Named positions (a category axis: arm 1 "default", arm 2 "restitution-0"): when given, these
  // are the axis's ticks and labels instead of the automatic ones (those outside the range drop).
  std::vector<std::pair<double, std::string>> categories;
};

struct Marker {
  bool visible = true;
  int vertices = 0;     // 0 = circle, 3..8 = regular polygon with the circle's area
  float radius_px = 0;  // 0 = PlotStyle::marker_radius_px
  bool filled = true;   // false: outline only, in the series colour
};

struct Series {
  std::string label;  // legend text; empty = not in the legend
  Color color;
  Marker marker;
  bool line = false;          // join consecutive drawable points
  float line_px = 0;          // 0 = PlotStyle::line_px
  bool affects_range = true;  // false for guides such as fits: auto ranges follow the data only
  std::vector<double> x, y;
  // Error bars as absolute ends (not offsets), same length as y, or empty for none.
  std::vector<double> y_low, y_high;
};

// kBest: the corner of the axes where the legend hides the least of the data (markers, lines and
// error bars), top right on a tie, as matplotlib's loc="best". For figures; a live plot keeps a
// fixed corner so its legend does not jump as data arrive.
// kOutsideRight: beside the axes, level with their top; the axes narrow to make room, so the
// legend never hides data (for plots whose data fill every corner, such as a category axis of
// many study arms). Panels stacked in one column that all use it stay aligned.
enum class LegendPosition {
  kNone,
  kTopRight,
  kTopLeft,
  kBottomRight,
  kBottomLeft,
  kBest,
  kOutsideRight
};

struct Plot {
  std::string title;
  Axis x, y;
  std::vector<Series> series;
  std::vector<std::string> annotations;  // lines under the title, e.g. "1500 avalanches per point"
  LegendPosition legend = LegendPosition::kTopRight;
};

// Sizes in pixels of the final image, and colours.
struct PlotStyle {
  float title_px = 24, axis_title_px = 21, tick_px = 18, legend_px = 17, annotation_px = 16;
  float line_px = 2.5f, frame_px = 1.5f, grid_px = 1, errorbar_px = 1.5f;
  float tick_len_px = 8, minor_tick_len_px = 4, marker_radius_px = 6.5f, padding_px = 14;
  Color background{1, 1, 1, 1};
  Color text{0.08f, 0.08f, 0.08f, 1};
  Color frame{0.15f, 0.15f, 0.15f, 1};
  Color grid{0.90f, 0.90f, 0.90f, 1};
  Color marker_outline{0.10f, 0.10f, 0.10f, 1};
  bool grid_lines = true;
};
// The default look scaled to the canvas: the sizes above at 1200 x 900 (talk slides), scaled by
// min(width / 1200, height / 900) and never below a readable floor.
PlotStyle default_plot_style(int width_px, int height_px);

struct Tick {
  double value = 0;
  std::string label;  // empty for minor ticks
  bool major = true;
};

// Heckbert's nice numbers: the 1, 2, 5 x 10^k nearest to x (round) or not below it (!round).
double nice_number(double x, bool round);
// Major ticks at the multiples inside [lo, hi] of the step nice_number((hi - lo) / target, true);
// labels carry as many decimals as the step needs. Returns {} for an empty or non-finite range.
std::vector<Tick> linear_ticks(double lo, double hi, int target = 5);
// Major ticks at the decades inside [lo, hi] (every k-th decade when there are many), minor ticks
// at 2..9 x 10^k; when fewer than two decades fall inside, 2 and 5 x 10^k are labelled too.
// Requires 0 < lo < hi; returns {} otherwise.
std::vector<Tick> log_ticks(double lo, double hi);
// "0.01", "1", "1000" for |k| <= 3, "10⁻⁵", "10⁴" beyond.
std::string decade_label(int exponent);

struct PixelRect {
  float x0 = 0, y0 = 0, x1 = 0, y1 = 0;  // top-left and bottom-right, y down
  bool contains(Point p, float tolerance = 0.01f) const;
};

// Data -> pixels along one axis: lo maps to px_lo, hi to px_hi (px_hi < px_lo on a y axis).
struct AxisMap {
  AxisScale scale = AxisScale::kLinear;
  double lo = 0, hi = 1;
  float px_lo = 0, px_hi = 1;
  bool valid(double v) const;  // finite, and > 0 on a log axis
  float map(double v) const;   // only for valid(v)
};

struct LegendEntry {
  std::string label;
  Color color;
  PixelRect box;  // the entry's row
};

// What a layout produced, for tests, for the viewer's hover read-out, and for warnings.
struct PlotLayout {
  PixelRect area;  // the plot's whole rectangle
  PixelRect axes;  // the data rectangle inside the frame
  AxisMap x, y;
  std::vector<Tick> x_ticks, y_ticks;
  // Per series, the pixel position of every drawable point (outside ones included).
  std::vector<std::vector<Point>> points;
  std::vector<LegendEntry> legend;
  int skipped_points = 0;  // non-finite, or <= 0 on a log axis: not drawn
  int outside_points = 0;  // drawable but outside a fixed range: clipped away
  std::vector<std::string> warnings;
};

// Lays `plot` out in `area` of `out` (background, frame, grid, ticks, series clipped to the axes,
// legend, titles). Never throws on bad data: it skips what cannot be drawn and says so in the
// returned warnings.
PlotLayout layout_plot_into(const Plot& plot, PixelRect area, const PlotStyle& style,
                            DrawList& out);
// One plot filling a width x height canvas with default_plot_style(width, height).
DrawList layout_plot(const Plot& plot, int width_px, int height_px);

// Several panels sharing one canvas and one style (so text sizes follow the whole canvas).
struct Figure {
  std::vector<Plot> panels;
  int columns = 0;  // 0: all panels in one row when the canvas is wider than tall, else a column
};
struct FigureLayout {
  DrawList draw;
  std::vector<PlotLayout> panels;
};
FigureLayout layout_figure_detailed(const Figure& figure, int width_px, int height_px);
DrawList layout_figure(const Figure& figure, int width_px, int height_px);

}  // namespace clogbox::render

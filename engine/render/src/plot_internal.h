// Pieces of the plot layout shared by its files; not part of the public API.
#pragma once

#include <string>
#include <vector>

#include "clogbox/render/plot.h"

namespace clogbox::render::plot_detail {

// DejaVu Sans at size_px (ascender-to-descender height): the part above the baseline. Used to place
// baselines so that text boxes, not baselines, line up with the layout's edges.
inline float ascent(float size_px) { return 0.8f * size_px; }
inline float descent(float size_px) { return 0.2f * size_px; }
// Offset from a line's y to the baseline of text centred on it (half the height of a digit).
inline float centre_to_baseline(float size_px) { return 0.36f * size_px; }

// One axis's resolved range: the fixed ends where usable, the data's padded ends elsewhere.
struct Range {
  double lo = 0, hi = 1;
};
// `values` are the data of every series that affects the range, already filtered to valid ones.
Range resolve_range(const Axis& axis, const std::vector<double>& values,
                    std::vector<std::string>& warnings, const char* axis_name);

std::vector<Tick> ticks_for(const Axis& axis, Range range);

// A marker centred at `p`, as the legend and the series draw it.
void draw_marker(DrawList& out, Point p, const Marker& marker, Color fill, const PlotStyle& style);

// The width in pixels of plot's legend box (0 when it has no labelled series or kNone), and the
// gap between a box and the axes' frame. The layout reserves width + 2 gaps right of the axes
// for kOutsideRight.
float legend_width(const Plot& plot, const PlotStyle& style);
float legend_margin(const PlotStyle& style);

// The legend box in the corner plot.legend of the axes (for kBest, the corner chosen from the
// data as `layout` maps them; for kOutsideRight, right of the axes); returns its entries.
std::vector<LegendEntry> draw_legend(DrawList& out, const Plot& plot, const PlotLayout& layout,
                                     const PlotStyle& style);

}  // namespace clogbox::render::plot_detail

// The legend: one row per labelled series (a line sample and / or its marker, then the label), in
// a box with the plot's background inside a corner of the axes.
#include <algorithm>

#include "plot_internal.h"

namespace clogbox::render::plot_detail {

std::vector<LegendEntry> draw_legend(DrawList& out, const Plot& plot, PixelRect axes,
                                     const PlotStyle& style) {
  std::vector<const Series*> rows;
  for (const auto& s : plot.series)
    if (!s.label.empty()) rows.push_back(&s);
  if (plot.legend == LegendPosition::kNone || rows.empty()) return {};

  const float fs = style.legend_px;
  const float row_h = 1.45f * fs, pad = 0.5f * fs, sample_w = 2.2f * fs, gap = 0.5f * fs;
  float label_w = 0;
  for (const Series* s : rows) label_w = std::max(label_w, text_width(s->label, fs));
  const float box_w = pad + sample_w + gap + label_w + pad;
  const float box_h = pad + row_h * static_cast<float>(rows.size()) + pad;
  const float margin = 0.6f * fs;

  const bool right =
      plot.legend == LegendPosition::kTopRight || plot.legend == LegendPosition::kBottomRight;
  const bool top =
      plot.legend == LegendPosition::kTopRight || plot.legend == LegendPosition::kTopLeft;
  const float bx0 = right ? axes.x1 - margin - box_w : axes.x0 + margin;
  const float by0 = top ? axes.y0 + margin : axes.y1 - margin - box_h;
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

// Multi-panel figures: a grid of plots on one canvas sharing the canvas's style.
#include <algorithm>

#include "clogbox/render/plot.h"

namespace clogbox::render {

FigureLayout layout_figure_detailed(const Figure& figure, int width_px, int height_px) {
  FigureLayout result;
  const float w = static_cast<float>(width_px), h = static_cast<float>(height_px);
  const PlotStyle style = default_plot_style(width_px, height_px);
  result.draw.set_tag("background");
  result.draw.fill_rect({0, 0}, {w, h}, style.background);
  const int n = static_cast<int>(figure.panels.size());
  if (n == 0) return result;
  const int columns = figure.columns > 0 ? std::min(figure.columns, n) : (w >= h ? n : 1);
  const int rows = (n + columns - 1) / columns;
  const float cw = w / static_cast<float>(columns), ch = h / static_cast<float>(rows);
  for (int i = 0; i < n; ++i) {
    const float x0 = cw * static_cast<float>(i % columns),
                y0 = ch * static_cast<float>(i / columns);
    result.panels.push_back(layout_plot_into(figure.panels[static_cast<size_t>(i)],
                                             PixelRect{x0, y0, x0 + cw, y0 + ch}, style,
                                             result.draw));
  }
  return result;
}

DrawList layout_figure(const Figure& figure, int width_px, int height_px) {
  return layout_figure_detailed(figure, width_px, height_px).draw;
}

}  // namespace clogbox::render

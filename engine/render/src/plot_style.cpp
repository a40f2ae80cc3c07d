// The plot look scaled to the canvas, so a 600 x 450 thumbnail and a 2400 x 1800 print look alike.
#include <algorithm>

#include "clogbox/render/plot.h"

namespace clogbox::render {

PlotStyle default_plot_style(int width_px, int height_px) {
  PlotStyle st;  // the defaults are the 1200 x 900 sizes
  const float k =
      std::min(static_cast<float>(width_px) / 1200.0f, static_cast<float>(height_px) / 900.0f);
  // Below about 10 px DejaVu stops being legible; lines thinner than 1 px vanish.
  const auto text = [k](float& v) { v = std::max(10.0f, v * k); };
  const auto length = [k](float& v) { v = std::max(1.0f, v * k); };
  text(st.title_px);
  text(st.axis_title_px);
  text(st.tick_px);
  text(st.legend_px);
  text(st.annotation_px);
  for (float* v : {&st.line_px, &st.frame_px, &st.grid_px, &st.errorbar_px, &st.tick_len_px,
                   &st.minor_tick_len_px, &st.marker_radius_px, &st.padding_px})
    length(*v);
  return st;
}

}  // namespace clogbox::render

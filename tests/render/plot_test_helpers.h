// What the plot layout tests share: a series from two vectors, a layout into a draw list, and a
// check that every vertex is finite.
#pragma once

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "clogbox/render/plot.h"

namespace clogbox::render {

inline Series series(const std::string& label, std::vector<double> x, std::vector<double> y) {
  Series s;
  s.label = label;
  s.color = {0.8f, 0.2f, 0.1f, 1};
  s.x = std::move(x);
  s.y = std::move(y);
  return s;
}

inline PlotLayout lay_out(const Plot& p, DrawList& out, int w = 1200, int h = 900) {
  return layout_plot_into(p, PixelRect{0, 0, static_cast<float>(w), static_cast<float>(h)},
                          default_plot_style(w, h), out);
}

inline bool all_vertices_finite(const DrawList& d) {
  for (const auto& b : d.batches())
    for (const auto& v : b.triangles)
      if (!std::isfinite(v.p.x) || !std::isfinite(v.p.y)) return false;
  for (const auto& t : d.texts())
    if (!std::isfinite(t.pos.x) || !std::isfinite(t.pos.y)) return false;
  return true;
}

}  // namespace clogbox::render

// Several silo snapshots side by side, each labelled above its panel: the layout of the paper's
// Figure 1 ("(a) triangles, (b) squares, (c) pentagons"; the region close to the aperture).
#pragma once

#include <string>
#include <vector>

#include "clogbox/frame.h"
#include "clogbox/render/camera.h"
#include "clogbox/render/draw_list.h"
#include "clogbox/render/style.h"

namespace clogbox::render {

struct Panel {
  Frame frame;
  std::string label;  // drawn centred above the panel, e.g. "(a) triangles"
};

struct PanelLayout {
  float margin_px = 16;  // around the figure
  float gap_px = 24;     // between panels (background)
  float label_px = 26;   // label text height
  View view = View::kAperture;
  Color border{0.55f, 0.55f, 0.58f, 1};  // thin frame around each panel
};

// The viewports of `count` equal panels in a width x height picture, left to right.
std::vector<Viewport> panel_viewports(int count, int width, int height, const PanelLayout& layout);

// The whole figure: background, one scene per panel (with `style`), labels and borders.
DrawList build_panels(const std::vector<Panel>& panels, int width, int height, const Style& style,
                      const PanelLayout& layout = {});

// "(a)", "(b)", ... for panel i.
std::string panel_letter(int index);

}  // namespace clogbox::render

// Figure 1's layout: equal panels in a row under a strip for their labels. Gaps between panels
// are pure background, so a reader (or a test) can count the panels by columns.
#include "clogbox/render/panels.h"

#include <algorithm>

#include "clogbox/render/scene.h"

namespace clogbox::render {

std::string panel_letter(int index) {
  return std::string("(") + static_cast<char>('a' + index % 26) + ")";
}

std::vector<Viewport> panel_viewports(int count, int width, int height, const PanelLayout& layout) {
  std::vector<Viewport> out;
  if (count <= 0) return out;
  const float header = layout.label_px * 1.7f;
  const float w =
      std::max(1.0f, (width - 2 * layout.margin_px - (count - 1) * layout.gap_px) / count);
  const float h = std::max(1.0f, height - 2 * layout.margin_px - header);
  for (int i = 0; i < count; ++i)
    out.push_back({layout.margin_px + i * (w + layout.gap_px), layout.margin_px + header, w, h});
  return out;
}

DrawList build_panels(const std::vector<Panel>& panels, int width, int height, const Style& style,
                      const PanelLayout& layout) {
  DrawList list;
  list.set_tag("background");
  list.fill_rect({0, 0}, {static_cast<float>(width), static_cast<float>(height)}, style.background);
  const std::vector<Viewport> vps =
      panel_viewports(static_cast<int>(panels.size()), width, height, layout);
  for (size_t i = 0; i < panels.size(); ++i) {
    const Viewport& vp = vps[i];
    build_scene(panels[i].frame, make_camera(layout.view, panels[i].frame, vp, style), style, list);
    const float x0 = vp.x, y0 = vp.y, x1 = vp.x + vp.width, y1 = vp.y + vp.height;
    list.set_tag("panel");
    list.stroke_closed({{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}}, 1.5f, layout.border);
    list.text({{vp.x + vp.width / 2, vp.y - layout.label_px * 0.5f},
               panels[i].label,
               layout.label_px,
               style.text,
               TextAnchor::kCenter,
               false});
  }
  list.set_tag("");
  return list;
}

}  // namespace clogbox::render

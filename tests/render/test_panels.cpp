// Figure 1's layout: equal panels, background gaps between them, one label each.
#include <gtest/gtest.h>

#include "clogbox/render/panels.h"
#include "frames.h"

namespace clogbox::render {
namespace {

TEST(Panels, ViewportsAreEqualAndSeparated) {
  PanelLayout layout;
  const auto vps = panel_viewports(3, 1800, 760, layout);
  ASSERT_EQ(vps.size(), 3u);
  for (size_t i = 0; i < 3; ++i) {
    EXPECT_FLOAT_EQ(vps[i].width, vps[0].width);
    EXPECT_FLOAT_EQ(vps[i].y, vps[0].y);
    EXPECT_GT(vps[i].y, layout.label_px);  // room for the label above
  }
  EXPECT_NEAR(vps[1].x - (vps[0].x + vps[0].width), layout.gap_px, 1e-3);
  EXPECT_NEAR(vps[2].x + vps[2].width, 1800 - layout.margin_px, 1e-3);
  EXPECT_NEAR(vps[0].y + vps[0].height, 760 - layout.margin_px, 1e-3);
  EXPECT_TRUE(panel_viewports(0, 100, 100, layout).empty());
}

TEST(Panels, OneSceneAndOneLabelPerPanel) {
  std::vector<Panel> panels;
  for (int i = 0; i < 3; ++i)
    panels.push_back({test::clogged_silo(), panel_letter(i) + " squares"});
  Style style;
  const DrawList list = build_panels(panels, 1200, 500, style);
  int labels = 0;
  for (const auto& t : list.texts())
    if (t.text.find(" squares") != std::string::npos) {
      ++labels;
      EXPECT_EQ(t.anchor, TextAnchor::kCenter);
    }
  EXPECT_EQ(labels, 3);
  EXPECT_EQ(panel_letter(0), "(a)");
  EXPECT_EQ(panel_letter(2), "(c)");
  // Each panel's scene is clipped to its own viewport.
  const auto vps = panel_viewports(3, 1200, 500, {});
  int clipped_to_panel[3] = {0, 0, 0};
  for (const auto& b : list.batches())
    for (int i = 0; i < 3; ++i)
      if (b.clipped && b.clip_min.x == vps[i].x) ++clipped_to_panel[i];
  for (int n : clipped_to_panel) EXPECT_GE(n, 1);
}

}  // namespace
}  // namespace clogbox::render

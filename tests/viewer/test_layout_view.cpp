// Window layout and the silo camera's zoom and pan.
#include <gtest/gtest.h>

#include "layout.h"
#include "test_helpers.h"
#include "view_control.h"

using namespace clogbox;
using namespace clogbox::viewer;

TEST(Layout, PanelsBesideTheScene) {
  const Layout l = layout_window(1600, 1000, 1);
  EXPECT_FLOAT_EQ(l.left.x, 0);
  EXPECT_FLOAT_EQ(l.left.w, kLeftPanelWidth);
  EXPECT_FLOAT_EQ(l.right.x + l.right.w, 1600);
  EXPECT_FLOAT_EQ(l.scene.x, l.left.w);
  EXPECT_FLOAT_EQ(l.scene.x + l.scene.w, l.right.x);
  EXPECT_FLOAT_EQ(l.scene.h, 1000);
}

TEST(Layout, NarrowOrHiDpiWindowKeepsAThirdForTheSilo) {
  for (float scale : {1.0f, 2.0f}) {
    const Layout l = layout_window(900, 600, scale);
    EXPECT_GE(l.scene.w, 900 / 3.0f - 0.5f) << scale;
    EXPECT_GT(l.left.w, 0);
  }
  const Layout hidpi = layout_window(4000, 2000, 2);
  EXPECT_FLOAT_EQ(hidpi.left.w, 2 * kLeftPanelWidth);
}

namespace {
Frame small_frame() {
  Frame f;
  f.width = 10;
  f.height = 25;
  f.wall_top = 25;
  f.aperture = 3;
  f.geometry = make_grain_geometry(Shape::kSquare, SizeCriterion::kArea);
  return f;
}
}  // namespace

TEST(ViewControl, FramingsFollowTheWindowSize) {
  ViewControl view;
  Frame f = small_frame();
  f.width = 20;  // the paper's tall silo: its whole view is limited by the height
  f.height = f.wall_top = 180;
  const render::Style style;
  const render::Camera a = view.update(f, {0, 0, 400, 800}, style);
  const double scale_small = a.scale;
  const render::Camera b = view.update(f, {0, 0, 800, 1600}, style);
  EXPECT_GT(b.scale, scale_small);  // resize: the whole silo still fits
  view.show_aperture();
  const render::Camera c = view.update(f, {0, 0, 800, 1600}, style);
  EXPECT_GT(c.scale, b.scale);  // closer
  EXPECT_NEAR(c.centre_x, 10, 1e-9);
}

TEST(ViewControl, WheelZoomKeepsThePointUnderTheCursor) {
  ViewControl view;
  const Frame f = small_frame();
  view.update(f, {100, 0, 600, 900}, render::Style{});
  const render::Point cursor{250, 700};
  const Vec2 before = view.camera().to_world(cursor);
  view.zoom(cursor, 3);
  EXPECT_EQ(view.framing(), Framing::kFree);
  const Vec2 after = view.camera().to_world(cursor);
  EXPECT_NEAR(before.x, after.x, 1e-6);
  EXPECT_NEAR(before.y, after.y, 1e-6);
  // A free camera keeps its scale when the window changes.
  const double scale = view.camera().scale;
  view.update(f, {100, 0, 700, 1000}, render::Style{});
  EXPECT_DOUBLE_EQ(view.camera().scale, scale);
}

TEST(ViewControl, DragMovesThePictureWithTheMouse) {
  ViewControl view;
  const Frame f = small_frame();
  view.update(f, {0, 0, 600, 900}, render::Style{});
  const render::Point p = view.camera().to_pixels(5, 3);
  view.pan(30, -20);
  const render::Point q = view.camera().to_pixels(5, 3);
  EXPECT_NEAR(q.x - p.x, 30, 1e-3);
  EXPECT_NEAR(q.y - p.y, -20, 1e-3);
  view.show_silo();
  EXPECT_EQ(view.framing(), Framing::kSilo);
}

// Cameras: the world <-> pixel mapping, the two framings of a snapshot, zoom and pan.
#include <gtest/gtest.h>

#include "clogbox/render/camera.h"
#include "frames.h"

namespace clogbox::render {
namespace {

TEST(Camera, PixelsAndWorldAreInverse) {
  Camera cam;
  cam.viewport = {10, 20, 300, 200};
  cam.centre_x = 5;
  cam.centre_y = 7;
  cam.scale = 12.5;
  const Point p = cam.to_pixels(5, 7);
  EXPECT_FLOAT_EQ(p.x, 160);
  EXPECT_FLOAT_EQ(p.y, 120);
  const Point up = cam.to_pixels(5, 8);  // y up in the world is y down in pixels
  EXPECT_FLOAT_EQ(up.y, 120 - 12.5f);
  const Vec2 w = cam.to_world({37, 91});
  const Point back = cam.to_pixels(w.x, w.y);
  EXPECT_NEAR(back.x, 37, 1e-4);
  EXPECT_NEAR(back.y, 91, 1e-4);
}

TEST(Camera, ZoomKeepsThePointUnderTheCursor) {
  Camera cam;
  cam.viewport = {0, 0, 400, 300};
  cam.scale = 10;
  const Point cursor{123, 45};
  const Vec2 before = cam.to_world(cursor);
  cam.zoom_at(cursor, 2.5);
  EXPECT_DOUBLE_EQ(cam.scale, 25);
  const Vec2 after = cam.to_world(cursor);
  EXPECT_NEAR(after.x, before.x, 1e-9);
  EXPECT_NEAR(after.y, before.y, 1e-9);
  const Vec2 at = cam.to_world({200, 150});
  cam.pan(50, -20);
  const Point moved = cam.to_pixels(at.x, at.y);
  EXPECT_NEAR(moved.x, 250, 1e-4);
  EXPECT_NEAR(moved.y, 130, 1e-4);
}

TEST(Camera, ViewNamesRoundTrip) {
  EXPECT_EQ(parse_view("silo"), View::kSilo);
  EXPECT_EQ(parse_view("aperture"), View::kAperture);
  EXPECT_FALSE(parse_view("sideways").has_value());
  EXPECT_STREQ(view_name(View::kSilo), "silo");
}

TEST(Camera, ApertureViewIsDPlusTenWideCentredOnTheAperture) {
  Frame f = test::empty_silo(40, 100, 3.5);
  Style style;
  const Camera cam = aperture_camera(f, {0, 0, 1600, 1200}, style);
  EXPECT_NEAR(cam.visible_width(), 13.5, 1e-9);
  EXPECT_NEAR(cam.centre_x, 20, 1e-9);
  // The base and its slab are in view, with the annotation strip below them.
  const Point base = cam.to_pixels(20, -style.wall_thickness);
  EXPECT_NEAR(base.y, 1200 - style.annotation_px, 1e-3);
  // An explicit window width wins; it is capped at the silo and its walls.
  EXPECT_NEAR(aperture_camera(f, {0, 0, 1600, 1200}, style, 20).visible_width(), 20, 1e-9);
  EXPECT_NEAR(aperture_camera(f, {0, 0, 1600, 1200}, style, 100).visible_width(),
              40 + 2 * style.wall_thickness, 1e-9);
}

TEST(Camera, ApertureViewZoomsOutToKeepAHighArchInView) {
  Frame f = test::clogged_silo();
  Style style;
  // A wide, short picture: by width alone the arch at 1.5 d plus 3 d above would not fit.
  const Camera wide = aperture_camera(f, {0, 0, 1000, 200}, style);
  for (GrainState& g : f.grains)
    if (g.in_arch) g.y += 6;  // lift the arch
  const Camera lifted = aperture_camera(f, {0, 0, 1000, 200}, style);
  EXPECT_LT(lifted.scale, wide.scale);
  const Point top = lifted.to_pixels(6, 7.5 + f.geometry.circumradius);
  EXPECT_GT(top.y, 0);  // still inside the picture
}

TEST(Camera, SiloViewShowsTheWholeSiloWithItsWalls) {
  Frame f = test::empty_silo(20, 180, 3.5);
  Style style;
  const Camera cam = silo_camera(f, {0, 0, 480, 1600}, style);
  const Point top_left = cam.to_pixels(-style.wall_thickness, 180);
  const Point bottom_right = cam.to_pixels(20 + style.wall_thickness, -style.wall_thickness);
  EXPECT_GE(top_left.x, 0);
  EXPECT_GE(top_left.y, 0);
  EXPECT_LE(bottom_right.x, 480);
  EXPECT_LE(bottom_right.y, 1600 - style.annotation_px);
  EXPECT_NEAR(cam.centre_x, 10, 1e-9);
  // Grains placed above the walls (during a fill) stay in view too.
  GrainState high;
  high.y = 200;
  f.grains.push_back(high);
  const Camera taller = silo_camera(f, {0, 0, 480, 1600}, style);
  EXPECT_GE(taller.to_pixels(0, 200 + f.geometry.circumradius).y, 0);
  EXPECT_LT(taller.scale, cam.scale);
}

}  // namespace
}  // namespace clogbox::render

// The GL backend under OSMesa (llvmpipe), through the same path the headless program uses:
// hand-built frames drawn to images, then checked pixel by pixel where the geometry says.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>

#include "clogbox/render/camera.h"
#include "clogbox/render/render.h"
#include "clogbox/render/scene.h"
#include "frames.h"
#include "offscreen/offscreen_context.h"
#include "offscreen/offscreen_render.h"
#include "pixels.h"

namespace clogbox::render {
namespace {

using test::near_color;

constexpr int kW = 400, kH = 300;

struct Rendered {
  Frame frame;
  Style style;
  Camera camera;
  Image image;
};

Rendered render(const Frame& frame, Style style = {}, View view = View::kAperture) {
  Rendered r{frame, style, make_camera(view, frame, {0, 0, kW, kH}, style), {}};
  r.image = offscreen::render_frame_offscreen(frame, view, style, kW, kH);
  return r;
}

TEST(GlRender, ImageHasTheRequestedSize) {
  const Rendered r = render(test::clogged_silo());
  EXPECT_EQ(r.image.width, kW);
  EXPECT_EQ(r.image.height, kH);
  EXPECT_EQ(r.image.rgba.size(), static_cast<size_t>(kW) * kH * 4);
}

TEST(GlRender, GrainsAreFilledWithTheGrainColour) {
  const Rendered r = render(test::clogged_silo());
  for (const GrainState& g : r.frame.grains) {
    const Point p = r.camera.to_pixels(g.x, g.y);
    if (p.x < 0 || p.y < 0 || p.x >= kW || p.y >= kH) continue;
    EXPECT_TRUE(near_color(r.image, p.x, p.y, g.in_arch ? r.style.arch : r.style.grain))
        << "grain " << g.id << " at (" << g.x << ", " << g.y << ")";
  }
}

TEST(GlRender, WallsAndBaseWhereTheGeometrySays) {
  const Rendered r = render(test::clogged_silo());
  const double t = r.style.wall_thickness;
  // Base slab left and right of the aperture, half a thickness below y = 0.
  for (double x : {2.0, 3.5, 8.5, 10.0}) {
    const Point p = r.camera.to_pixels(x, -t / 2);
    EXPECT_TRUE(near_color(r.image, p.x, p.y, r.style.wall)) << "base at x = " << x;
  }
  // The aperture's gap: background right below the base, across the middle of the opening.
  for (double x : {5.0, 6.0, 7.0}) {
    const Point p = r.camera.to_pixels(x, -t / 2);
    EXPECT_TRUE(near_color(r.image, p.x, p.y, r.style.background)) << "gap at x = " << x;
  }
  // Below the arch and above the base (the empty lowest row over the aperture): background.
  const Point below_arch = r.camera.to_pixels(6.0, 0.4);
  EXPECT_TRUE(near_color(r.image, below_arch.x, below_arch.y, r.style.background));
}

TEST(GlRender, WholeSiloShowsSideWallsAndEmptyBackgroundAbove) {
  const Rendered r = render(test::clogged_silo(), {}, View::kSilo);
  const double t = r.style.wall_thickness;
  for (double y : {5.0, 15.0, 28.0}) {
    const Point left = r.camera.to_pixels(-t / 2, y), right = r.camera.to_pixels(12 + t / 2, y);
    EXPECT_TRUE(near_color(r.image, left.x, left.y, r.style.wall)) << "left wall at y = " << y;
    EXPECT_TRUE(near_color(r.image, right.x, right.y, r.style.wall)) << "right wall at y = " << y;
  }
  // Far from the pile (upper half of the silo, outside the walls): background only.
  const Point top = r.camera.to_pixels(0, 29);
  EXPECT_GT(test::fraction_color(r.image, 0, 0, kW, static_cast<int>(top.y), r.style.background),
            0.95);
}

TEST(GlRender, ArchColourPresentAfterAClogAbsentAfterADischarge) {
  const Rendered clog = render(test::clogged_silo());
  const Rendered empty = render(test::discharged_silo());
  EXPECT_GT(test::count_color(clog.image, clog.style.arch, 20), 500);
  EXPECT_EQ(test::count_color(empty.image, empty.style.arch, 60), 0);
}

TEST(GlRender, SameStateGivesIdenticalPixels) {
  const Image a = render(test::clogged_silo()).image;
  const Image b = render(test::clogged_silo()).image;
  EXPECT_TRUE(a.rgba == b.rgba);
}

TEST(GlRender, EdgesAreAntiAliased) {
  // Supersampling leaves intermediate shades along edges; without it there would be only the
  // handful of flat colours of the scene.
  const Rendered r = render(test::clogged_silo());
  long intermediate = 0;
  for (int y = 0; y < kH; ++y)
    for (int x = 0; x < kW; ++x) {
      const uint8_t* p = r.image.pixel(x, y);
      if (!near_color(p, r.style.background, 2) && !near_color(p, r.style.grain, 2) &&
          !near_color(p, r.style.arch, 2) && !near_color(p, r.style.outline, 2) &&
          !near_color(p, r.style.wall, 2) && !near_color(p, r.style.text, 2))
        ++intermediate;
    }
  EXPECT_GT(intermediate, 1000);
}

TEST(GlRender, ColourModesChangeTheFill) {
  Style speed;
  speed.color = ColorMode::kSpeed;
  speed.legend = false;
  const Rendered r = render(test::clogged_silo(), speed);
  const double vmax = scene_speed_max(r.frame, r.style);
  for (const GrainState& g : r.frame.grains) {
    const Point p = r.camera.to_pixels(g.x, g.y);
    if (g.in_arch || p.x < 0 || p.y < 0 || p.x >= kW || p.y >= kH) continue;
    EXPECT_TRUE(near_color(r.image, p.x, p.y, speed_color(g.speed / vmax))) << "grain " << g.id;
  }
  Style contacts;
  contacts.color = ColorMode::kContacts;
  contacts.legend = false;
  const Rendered c = render(test::clogged_silo(), contacts);
  for (const GrainState& g : c.frame.grains) {
    const Point p = c.camera.to_pixels(g.x, g.y);
    if (g.in_arch || p.x < 0 || p.y < 0 || p.x >= kW || p.y >= kH) continue;
    EXPECT_TRUE(near_color(c.image, p.x, p.y, contacts_color(g.contacts))) << "grain " << g.id;
  }
}

TEST(GlRender, LabelTextIsDrawnOnAWhiteBox) {
  Style labelled;
  labelled.label = "(a) squares";
  const Image img = render(test::clogged_silo(), labelled).image;
  // The label's box starts 12 px from the top-left corner and is as wide as the text plus 0.8 em.
  const float f = labelled.font_px;
  const int x1 = 12 + static_cast<int>(text_width(labelled.label, f) + 0.8f * f);
  const int y1 = 12 + static_cast<int>(1.5f * f);
  const double white = test::fraction_color(img, 12, 12, x1, y1, labelled.background, 8);
  const double dark = test::fraction_color(img, 12, 12, x1, y1, labelled.text, 90);
  EXPECT_GT(white, 0.6);  // the box hides the grains behind it
  EXPECT_GT(dark, 0.05);  // the glyphs
}

TEST(GlRender, TilesGiveTheSameImageAsOneBuffer) {
  // A picture bigger than the drawable is drawn in tiles (the viewer's window, a bounded OSMesa
  // buffer); seams must not show. 3x supersampled 400 x 300 = 1200 x 900 drawn through a
  // 512 x 384 buffer needs 3 x 3 tiles, some of them partial.
  const Frame frame = test::clogged_silo();
  Style style;
  style.label = "(b) tiles";
  const Camera cam = make_camera(View::kAperture, frame, {0, 0, kW, kH}, style);
  DrawList list;
  build_scene(frame, cam, style, list);
  const Image whole = offscreen::render_offscreen(list, kW, kH, 3);

  auto small = offscreen::create_offscreen_context(512, 384);
  GlRenderer renderer;
  RenderOptions options;
  options.supersample = 3;
  options.drawable_width = small->width();
  options.drawable_height = small->height();
  const Image tiled = render_to_image(list, kW, kH, renderer, options);
  renderer.release();
  ASSERT_EQ(tiled.width, whole.width);
  ASSERT_EQ(tiled.height, whole.height);
  // Shifting the projection by whole pixels can move a rasterised edge by a rounding step at
  // most: allow a few channel levels, on a handful of pixels.
  long differing = 0;
  int worst = 0;
  for (size_t i = 0; i < whole.rgba.size(); ++i) {
    const int d = std::abs(whole.rgba[i] - tiled.rgba[i]);
    worst = std::max(worst, d);
    differing += d > 0;
  }
  EXPECT_LT(differing, static_cast<long>(whole.rgba.size() / 200));
  EXPECT_LE(worst, 40);
}

}  // namespace
}  // namespace clogbox::render

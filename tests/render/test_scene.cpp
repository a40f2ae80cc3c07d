// The scene as a draw list: what is drawn, where, in which colour, without any GL.
#include <gtest/gtest.h>

#include <algorithm>

#include "clogbox/render/scene.h"
#include "draw_list_checks.h"
#include "frames.h"

namespace clogbox::render {
namespace {

using test::same;
using test::vertices_of;

TEST(Scene, EveryVisibleGrainIsDrawnWithAnOutline) {
  const Frame f = test::clogged_silo();
  Style style;
  const Camera cam = make_camera(View::kSilo, f, {0, 0, 300, 600}, style);
  DrawList list;
  build_scene(f, cam, style, list);
  // Each square: a 4-vertex outline polygon (2 triangles) and a fill polygon (2 triangles).
  const long arch = static_cast<long>(f.arch.size());
  const long plain = static_cast<long>(f.grains.size()) - arch;
  EXPECT_EQ(vertices_of(list, style.arch), arch * 6);
  EXPECT_EQ(vertices_of(list, style.grain), plain * 6);
  EXPECT_GE(vertices_of(list, style.outline), static_cast<long>(f.grains.size()) * 6);
}

TEST(Scene, GrainsOutsideTheViewAreSkipped) {
  Frame f = test::clogged_silo();
  GrainState far;
  far.id = 999;
  far.x = 6;
  far.y = 25;  // high up in the silo, out of the aperture view
  f.grains.push_back(far);
  Style style;
  DrawList with, without;
  build_scene(f, make_camera(View::kAperture, f, {0, 0, 400, 300}, style), style, with);
  f.grains.pop_back();
  build_scene(f, make_camera(View::kAperture, f, {0, 0, 400, 300}, style), style, without);
  EXPECT_EQ(vertices_of(with, style.grain), vertices_of(without, style.grain));
}

TEST(Scene, DisksAreCircles) {
  Frame f = test::empty_silo();
  f.geometry = make_grain_geometry(Shape::kDisk, SizeCriterion::kArea);
  GrainState g;
  g.x = 6;
  g.y = 2;
  f.grains.push_back(g);
  Style style;
  DrawList list;
  build_scene(f, make_camera(View::kAperture, f, {0, 0, 400, 300}, style), style, list);
  EXPECT_GE(vertices_of(list, style.grain), 3 * 10);  // many-sided fan
}

TEST(Scene, WallsAreSlabsOutsideTheSiloWithTheGapLeftOpen) {
  const Frame f = test::empty_silo(12, 30, 3);
  Style style;
  style.scale_bar = false;
  style.aperture_label = false;
  const Camera cam = make_camera(View::kAperture, f, {0, 0, 400, 300}, style);
  DrawList list;
  build_scene(f, cam, style, list);
  // Collect the wall triangles' extent in world x under the base: nothing between the edges.
  const Point l = cam.to_pixels(4.5, 0), r = cam.to_pixels(7.5, 0);
  for (const auto& b : list.batches())
    for (const auto& v : b.triangles)
      if (same(v.c, style.wall) && v.p.y > l.y + 0.5f) {
        EXPECT_FALSE(v.p.x > l.x + 0.01f && v.p.x < r.x - 0.01f) << v.p.x;
      }
  EXPECT_EQ(vertices_of(list, style.wall), 4 * 6);  // four segments, one quad each
}

TEST(Scene, ColourModes) {
  GrainState g;
  g.speed = 2;
  g.contacts = 4;
  Style style;
  EXPECT_TRUE(same(grain_color(g, false, style, 4), style.grain));
  EXPECT_TRUE(same(grain_color(g, true, style, 4), style.arch));
  style.color = ColorMode::kSpeed;
  EXPECT_TRUE(same(grain_color(g, false, style, 4), speed_color(0.5)));
  style.color = ColorMode::kContacts;
  EXPECT_TRUE(same(grain_color(g, false, style, 4), contacts_color(4)));
  style.highlight_arch = false;
  EXPECT_TRUE(same(grain_color(g, true, style, 4), contacts_color(4)));
  // The scales are ordered and clamped.
  EXPECT_TRUE(same(speed_color(-1), speed_color(0)));
  EXPECT_TRUE(same(speed_color(7), speed_color(1)));
  EXPECT_GT(speed_color(1).r + speed_color(1).g, speed_color(0).r + speed_color(0).g);
  EXPECT_TRUE(same(contacts_color(9), contacts_color(6)));
  EXPECT_EQ(parse_color_mode("speed"), ColorMode::kSpeed);
  EXPECT_FALSE(parse_color_mode("rainbow").has_value());
}

TEST(Scene, SpeedScaleTopIsTheFastestGrainUnlessSet) {
  Frame f = test::clogged_silo();
  Style style;
  EXPECT_NEAR(scene_speed_max(f, style), 0.7, 1e-9);
  style.speed_max = 3;
  EXPECT_EQ(scene_speed_max(f, style), 3);
  for (auto& g : f.grains) g.speed = 0;
  style.speed_max = 0;
  EXPECT_EQ(scene_speed_max(f, style), 1);  // a still pile: avoid dividing by zero
}

TEST(Scene, AnnotationsAreScaleBarApertureAndLabel) {
  const Frame f = test::clogged_silo();
  Style style;
  style.label = "(a) squares";
  DrawList list;
  build_scene(f, make_camera(View::kAperture, f, {0, 0, 400, 300}, style), style, list);
  std::vector<std::string> texts;
  for (const auto& t : list.texts()) texts.push_back(t.text);
  EXPECT_NE(std::find(texts.begin(), texts.end(), "2 d"), texts.end());  // 13 d wide: a 2 d bar
  EXPECT_NE(std::find(texts.begin(), texts.end(), "D = 3 d"), texts.end());
  EXPECT_NE(std::find(texts.begin(), texts.end(), "(a) squares"), texts.end());
  style.color = ColorMode::kSpeed;
  DrawList legend;
  build_scene(f, make_camera(View::kAperture, f, {0, 0, 400, 300}, style), style, legend);
  EXPECT_EQ(legend.texts().size(), list.texts().size() + 3);  // caption, 0, max
}

// While discharging, the arch of the last check is drawn in the paler arch colour with a note
// of the count; once the clog is declared the same grains are the arch, in the arch's red.
TEST(Scene, TheLiveArchIsPaleWhileDischargingAndRedOnceItHolds) {
  Frame f = test::clogged_silo();
  f.phase = Phase::kDischarging;
  f.live_arch = f.arch;
  f.arch.clear();
  for (GrainState& g : f.grains) g.in_arch = false;
  f.transient_arches = 2;
  Style style;
  const Camera cam = make_camera(View::kSilo, f, {0, 0, 300, 600}, style);
  DrawList list;
  build_scene(f, cam, style, list);
  const long live = static_cast<long>(f.live_arch.size());
  ASSERT_GT(live, 0);
  EXPECT_EQ(vertices_of(list, style.transient_arch), live * 6 + 6);  // + the note's swatch
  EXPECT_EQ(vertices_of(list, style.arch), 0);
  // The note, wrapped to the 300 px view: its lines put back together say it all.
  std::string note;
  for (const auto& t : list.texts())
    if (t.text.find("arch") != std::string::npos || !note.empty())
      note += (note.empty() ? "" : " ") + t.text;
  EXPECT_NE(note.find("arch standing (may still break); 2 arches formed and broke"),
            std::string::npos)
      << note;
  f.phase = Phase::kClogged;  // the clog declared: the frame carries the arch, no live one
  f.arch = f.live_arch;
  f.live_arch.clear();
  DrawList held;
  build_scene(f, cam, style, held);
  EXPECT_EQ(vertices_of(held, style.arch), live * 6);
  EXPECT_EQ(vertices_of(held, style.transient_arch), 0);
}

// A note longer than the view is wide (a zoomed or small view) wraps at spaces onto more lines:
// no text runs past the view's right edge, and one line still holds it where it fits.
TEST(Scene, LongNotesWrapInsideTheView) {
  Frame f = test::clogged_silo();
  f.phase = Phase::kDischarging;
  f.live_arch = f.arch;
  f.transient_arches = 12;
  Style style;
  const std::string note = "arch standing (may still break); 12 arches formed and broke";
  for (float width : {160.0f, 260.0f, 2000.0f}) {
    const Viewport vp{30, 0, width, 400};
    DrawList list;
    build_scene(f, make_camera(View::kAperture, f, vp, style), style, list);
    std::string joined;
    int lines = 0;
    for (const auto& t : list.texts()) {
      if (t.anchor == TextAnchor::kLeft && !t.vertical) {
        EXPECT_LE(t.pos.x + text_width(t.text, t.size_px), vp.x + vp.width)
            << "\"" << t.text << "\" runs past the right edge of a " << width << " px view";
      }
      if (note.find(t.text) != std::string::npos && t.text.size() > 2) {
        joined += (joined.empty() ? "" : " ") + t.text;
        ++lines;
      }
    }
    EXPECT_EQ(joined, note) << width;
    if (width >= 2000) {
      EXPECT_EQ(lines, 1);
    } else {
      EXPECT_GT(lines, 1) << width;
    }
  }
}

TEST(Scene, EverythingIsClippedToTheViewport) {
  const Frame f = test::clogged_silo();
  Style style;
  const Viewport vp{50, 40, 200, 150};
  DrawList list;
  build_scene(f, make_camera(View::kAperture, f, vp, style), style, list);
  for (const auto& b : list.batches()) {
    EXPECT_TRUE(b.clipped);
    EXPECT_FLOAT_EQ(b.clip_min.x, 50);
    EXPECT_FLOAT_EQ(b.clip_max.y, 190);
  }
}

}  // namespace
}  // namespace clogbox::render

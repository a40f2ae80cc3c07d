// The protocols' drawing: the unclog protocol's line-of-sight grains in their own colour with a
// legend line, the tap protocol's moving box and its "tap k of K" note. Hand-built frames, no GL.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "clogbox/render/scene.h"
#include "draw_list_checks.h"
#include "frames.h"

namespace clogbox::render {
namespace {

using test::same;
using test::vertices_of;

std::vector<std::string> texts_of(const DrawList& list) {
  std::vector<std::string> out;
  for (const auto& t : list.texts()) out.push_back(t.text);
  return out;
}

bool has_text_starting(const DrawList& list, const std::string& prefix) {
  for (const auto& t : list.texts())
    if (t.text.rfind(prefix, 0) == 0) return true;
  return false;
}

DrawList draw(const Frame& f, const Style& style, View view = View::kAperture) {
  DrawList list;
  build_scene(f, make_camera(view, f, {0, 0, 400, 300}, style), style, list);
  return list;
}

// The clogged pile with the arch and the grain row above it flagged as the line of sight.
Frame with_line_of_sight(int& flagged, int& flagged_in_arch) {
  Frame f = test::clogged_silo();
  flagged = flagged_in_arch = 0;
  for (auto& g : f.grains) {
    if (std::abs(g.x - 6) < 1.6 && (g.y == 1.5 || g.y == 2.5)) {
      g.line_of_sight = true;
      ++flagged;
      if (g.in_arch) ++flagged_in_arch;
    }
  }
  return f;
}

TEST(ProtocolDrawing, NoLineOfSightColourUnlessFlagged) {
  const Frame f = test::clogged_silo();
  const Style style;
  const DrawList list = draw(f, style);
  EXPECT_EQ(vertices_of(list, style.line_of_sight), 0);
  EXPECT_EQ(vertices_of(list, style.line_of_sight_fill), 0);
  EXPECT_FALSE(has_text_starting(list, "line of sight"));
}

TEST(ProtocolDrawing, LineOfSightGrainsGetTheirRingAndFillWithALegend) {
  int flagged = 0, in_arch = 0;
  const Frame f = with_line_of_sight(flagged, in_arch);
  ASSERT_GT(flagged, in_arch);
  ASSERT_GT(in_arch, 0);
  const Style style;
  const DrawList list = draw(f, style);
  // Every flagged square: a 4-quad ring (24 vertices) in the highlight colour, and the legend's
  // swatch (6 vertices).
  EXPECT_EQ(vertices_of(list, style.line_of_sight), flagged * 24 + 6);
  // Flagged grains outside the arch are filled yellow; arch grains keep the arch red.
  EXPECT_EQ(vertices_of(list, style.line_of_sight_fill), (flagged - in_arch) * 6);
  EXPECT_EQ(vertices_of(list, style.arch), static_cast<long>(f.arch.size()) * 6);
  // The legend, wrapped onto as many lines as the 400 px view needs: its lines, in order.
  const std::string legend =
      "line of sight: " + std::to_string(flagged) + " grains, removed by the next perturbation";
  const auto texts = texts_of(list);
  auto it = std::find_if(texts.begin(), texts.end(),
                         [](const std::string& t) { return t.rfind("line of sight", 0) == 0; });
  std::string joined;
  for (; it != texts.end() && joined.size() < legend.size(); ++it)
    joined += (joined.empty() ? "" : " ") + *it;
  EXPECT_EQ(joined, legend);
}

TEST(ProtocolDrawing, LineOfSightHighlightCanBeTurnedOff) {
  int flagged = 0, in_arch = 0;
  const Frame f = with_line_of_sight(flagged, in_arch);
  Style style;
  style.highlight_line_of_sight = false;
  const DrawList list = draw(f, style);
  EXPECT_EQ(vertices_of(list, style.line_of_sight), 0);
  EXPECT_EQ(vertices_of(list, style.line_of_sight_fill), 0);
  EXPECT_FALSE(has_text_starting(list, "line of sight"));
}

TEST(ProtocolDrawing, TheHighlightIsNotTheArchRed) {
  const Style style;
  EXPECT_FALSE(same(style.line_of_sight, style.arch));
  EXPECT_FALSE(same(style.line_of_sight_fill, style.arch));
  GrainState g;
  g.line_of_sight = true;
  EXPECT_TRUE(same(grain_color(g, false, style, 1), style.line_of_sight_fill));
  EXPECT_TRUE(same(grain_color(g, true, style, 1), style.arch));
}

// A settled pile with the box lifted by `offset`, as Simulation::frame() gives it during a tap:
// the walls (from SiloWorld::wall_segments) and the grains carry the displacement.
Frame tapped_silo(double offset, int taps_done) {
  Frame f = test::clogged_silo();
  f.arch.clear();
  for (auto& g : f.grains) {
    g.in_arch = false;
    g.y += offset;
  }
  for (auto& w : f.walls) w.a.y += offset, w.b.y += offset;
  f.base_offset = offset;
  f.aperture_open = false;
  f.taps_done = taps_done;
  f.phase = Phase::kTapping;
  return f;
}

TEST(ProtocolDrawing, TapNoteCountsTheTapUnderWay) {
  Style style;
  EXPECT_TRUE(has_text_starting(draw(tapped_silo(0.3, 1), style), "tap 2"));
  style.taps_planned = 5;
  const auto texts = texts_of(draw(tapped_silo(0.3, 1), style));
  EXPECT_NE(std::find(texts.begin(), texts.end(), "tap 2 of 5"), texts.end());
  // Between taps the pile settles again; after the last one, nothing about taps.
  Frame between = tapped_silo(0, 2);
  between.phase = Phase::kSettling;
  const auto t2 = texts_of(draw(between, style));
  EXPECT_NE(std::find(t2.begin(), t2.end(), "settling after tap 2 of 5"), t2.end());
  Frame refill = test::clogged_silo();
  EXPECT_FALSE(has_text_starting(draw(refill, style), "tap"));
}

TEST(ProtocolDrawing, TheBoxMovesWithTheOffsetAndTheAnnotationsStay) {
  const Style style;
  const Frame rest = tapped_silo(0, 0);
  const Frame lifted = tapped_silo(0.5, 0);
  // One camera for both (the cameras hold the rest position during a tap: next test).
  const Camera cam = make_camera(View::kAperture, rest, {0, 0, 400, 300}, style);
  DrawList a, b;
  build_scene(rest, cam, style, a);
  build_scene(lifted, cam, style, b);
  auto lowest_wall_pixel = [&](const DrawList& list) {
    float y = -1e9f;
    for (const auto& batch : list.batches())
      for (const auto& v : batch.triangles)
        if (same(v.c, style.wall)) y = std::max(y, v.p.y);
    return y;
  };
  // Up by 0.5 d: the base slab's bottom edge is 0.5 d higher on screen (smaller pixel y).
  EXPECT_NEAR(lowest_wall_pixel(a) - lowest_wall_pixel(b), 0.5 * cam.scale, 1e-3);
  EXPECT_EQ(vertices_of(a, style.wall), vertices_of(b, style.wall));
  // The scale bar and the aperture label are placed in pixels: identical in both pictures.
  for (const std::string label : {"D = 3 d", "2 d"}) {
    auto find = [&](const DrawList& list) {
      for (const auto& t : list.texts())
        if (t.text == label) return t.pos;
      return Point{-1, -1};
    };
    EXPECT_FLOAT_EQ(find(a).x, find(b).x) << label;
    EXPECT_FLOAT_EQ(find(a).y, find(b).y) << label;
    EXPECT_GE(find(a).x, 0) << label;
  }
  // Only the displaced box gets the line marking where the base rests.
  EXPECT_GT(b.batches().front().triangles.size(), a.batches().front().triangles.size());
}

// A snapshot or a viewer frame taken mid-tap must show the box lifted, so neither framing may
// follow the box: the camera of the lifted silo is the camera of the silo at rest.
TEST(ProtocolDrawing, CamerasHoldTheRestPositionDuringATap) {
  const Style style;
  const Viewport viewport{0, 0, 400, 300};
  for (View view : {View::kAperture, View::kSilo}) {
    const Camera rest = make_camera(view, tapped_silo(0, 0), viewport, style);
    const Camera lifted = make_camera(view, tapped_silo(0.5, 0), viewport, style);
    EXPECT_DOUBLE_EQ(lifted.centre_y, rest.centre_y) << view_name(view);
    EXPECT_DOUBLE_EQ(lifted.centre_x, rest.centre_x) << view_name(view);
    EXPECT_DOUBLE_EQ(lifted.scale, rest.scale) << view_name(view);
    // And the lifted base really is drawn higher: its rest line at y = 0 and the slab above it.
    EXPECT_LT(lifted.to_pixels(0, 0.5).y, rest.to_pixels(0, 0).y) << view_name(view);
  }
}

}  // namespace
}  // namespace clogbox::render

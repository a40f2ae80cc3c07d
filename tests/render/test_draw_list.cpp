// DrawList: every primitive becomes triangles covering exactly the intended area; clip
// rectangles split batches; text is kept aside for the backend.
#include <gtest/gtest.h>

#include <cmath>

#include "clogbox/render/draw_list.h"

namespace clogbox::render {
namespace {

double triangle_area(const std::vector<DrawList::Vertex>& tris) {
  double area = 0;
  for (size_t i = 0; i + 2 < tris.size(); i += 3) {
    const Point a = tris[i].p, b = tris[i + 1].p, c = tris[i + 2].p;
    area += std::abs((b.x - a.x) * (c.y - a.y) - (c.x - a.x) * (b.y - a.y)) / 2;
  }
  return area;
}

TEST(DrawList, ConvexFillIsAFanOfTheRightArea) {
  DrawList list;
  list.fill_convex({{0, 0}, {10, 0}, {10, 5}, {0, 5}}, {1, 0, 0, 1});
  ASSERT_EQ(list.batches().size(), 1u);
  EXPECT_EQ(list.batches()[0].triangles.size(), 6u);
  EXPECT_NEAR(triangle_area(list.batches()[0].triangles), 50, 1e-4);
  EXPECT_FLOAT_EQ(list.batches()[0].triangles[0].c.r, 1);
}

TEST(DrawList, DegeneratePolygonsDrawNothing) {
  DrawList list;
  list.fill_convex({{0, 0}, {1, 1}}, {});
  list.fill_circle({0, 0}, 0, {});
  list.line({0, 0}, {1, 0}, 0, {});
  EXPECT_TRUE(list.batches().empty() || list.batches()[0].triangles.empty());
}

TEST(DrawList, CircleAreaApproachesPiRSquared) {
  DrawList list;
  list.fill_circle({50, 50}, 10, {}, 96);
  EXPECT_NEAR(triangle_area(list.batches()[0].triangles), 3.14159265 * 100, 1.0);
}

TEST(DrawList, ClosedStrokeOfASquareCoversTheRingWithMitredCorners) {
  // A 10 x 10 square stroked 2 px wide: the ring between the 12 x 12 and 8 x 8 squares.
  DrawList list;
  list.stroke_closed({{0, 0}, {10, 0}, {10, 10}, {0, 10}}, 2, {});
  EXPECT_NEAR(triangle_area(list.batches()[0].triangles), 144 - 64, 1e-3);
}

TEST(DrawList, SharpCornersAreBevelledNotSpiked) {
  // A very thin triangle: its acute tip would need a long miter; the stroke stays near the tip.
  DrawList list;
  list.stroke_closed({{0, 0}, {100, 2}, {0, 4}}, 2, {});
  float max_x = 0;
  for (const auto& v : list.batches()[0].triangles) max_x = std::max(max_x, v.p.x);
  EXPECT_LT(max_x, 100 + 4 * 1.0f + 1e-3f);
}

TEST(DrawList, PolylineAndLineHaveWidthTimesLength) {
  DrawList a;
  a.line({0, 0}, {10, 0}, 3, {});
  EXPECT_NEAR(triangle_area(a.batches()[0].triangles), 30, 1e-4);
  DrawList b;
  b.stroke_polyline({{0, 0}, {10, 0}, {20, 0}}, 2, {});
  EXPECT_NEAR(triangle_area(b.batches()[0].triangles), 40, 1e-3);
}

TEST(DrawList, ClipRectanglesStartNewBatches) {
  DrawList list;
  list.fill_rect({0, 0}, {1, 1}, {});
  list.push_clip({10, 10}, {20, 20});
  list.fill_rect({12, 12}, {13, 13}, {});
  list.fill_rect({14, 14}, {15, 15}, {});  // same clip: same batch
  list.pop_clip();
  list.fill_rect({2, 2}, {3, 3}, {});
  ASSERT_EQ(list.batches().size(), 3u);
  EXPECT_FALSE(list.batches()[0].clipped);
  EXPECT_TRUE(list.batches()[1].clipped);
  EXPECT_EQ(list.batches()[1].triangles.size(), 12u);
  EXPECT_FLOAT_EQ(list.batches()[1].clip_max.x, 20);
  EXPECT_FALSE(list.batches()[2].clipped);
}

TEST(DrawList, TextIsKeptForTheBackendAndClearEmptiesEverything) {
  DrawList list;
  list.text({{5, 5}, "D = 3 d", 20, {}, TextAnchor::kRight, false});
  list.fill_rect({0, 0}, {1, 1}, {});
  ASSERT_EQ(list.texts().size(), 1u);
  EXPECT_EQ(list.texts()[0].text, "D = 3 d");
  list.clear();
  EXPECT_TRUE(list.texts().empty());
  EXPECT_TRUE(list.batches().empty());
}

TEST(DrawList, TextWidthGrowsWithLengthAndSize) {
  const float one = text_width("d", 20);
  EXPECT_GT(one, 5);
  EXPECT_LT(one, 20);
  EXPECT_NEAR(text_width("dd", 20), 2 * one, 1e-3);
  EXPECT_NEAR(text_width("d", 40), 2 * one, 1e-2);
  EXPECT_EQ(text_width("", 20), 0);
  // Non-ASCII text the labels use (tau, >=) has glyphs of its own width.
  EXPECT_GT(text_width("τ ≥", 20), text_width(" ", 20));
}

}  // namespace
}  // namespace clogbox::render

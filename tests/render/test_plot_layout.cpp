// Plot layout without GL: data -> pixel mapping, series inside the axes, ranges, category axes
// and log axes with bad data. Legends, text and panels: test_plot_legend_and_text.cpp.
#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include "clogbox/render/plot.h"
#include "plot_test_helpers.h"

namespace clogbox::render {
namespace {

TEST(PlotLayout, AxisMapLinearAndInverted) {
  const AxisMap x{AxisScale::kLinear, 2, 6, 100, 500};
  EXPECT_FLOAT_EQ(x.map(2), 100);
  EXPECT_FLOAT_EQ(x.map(6), 500);
  EXPECT_FLOAT_EQ(x.map(3), 200);
  const AxisMap y{AxisScale::kLinear, 0, 1, 800, 100};  // y grows upwards on screen
  EXPECT_FLOAT_EQ(y.map(0), 800);
  EXPECT_FLOAT_EQ(y.map(0.5), 450);
  EXPECT_TRUE(y.valid(-3));
  EXPECT_FALSE(y.valid(NAN));
}

TEST(PlotLayout, AxisMapLog) {
  const AxisMap y{AxisScale::kLog, 1e-4, 1, 900, 100};
  EXPECT_FLOAT_EQ(y.map(1e-4), 900);
  EXPECT_FLOAT_EQ(y.map(1), 100);
  EXPECT_NEAR(y.map(1e-2), 500, 1e-3);  // equal decades, equal distances
  EXPECT_NEAR(y.map(1e-3) - y.map(1e-2), y.map(1e-2) - y.map(1e-1), 1e-3);
  EXPECT_FALSE(y.valid(0));
  EXPECT_FALSE(y.valid(-1));
  EXPECT_TRUE(y.valid(1e-300));
}

TEST(PlotLayout, EveryPointOfEverySeriesInsideTheAxes) {
  Plot p;
  p.title = "t";
  p.x.title = "x";
  p.y.title = "y";
  p.series.push_back(series("a", {0, 1, 2, 3, 10}, {5, -3, 8, 2, 0}));
  p.series.push_back(series("b", {-4, 7}, {100, -50}));
  p.series[1].y_low = {90, -70};  // error bars stretch the auto range
  p.series[1].y_high = {130, -40};
  DrawList out;
  const auto info = lay_out(p, out);
  ASSERT_EQ(info.points.size(), 2u);
  EXPECT_EQ(info.points[0].size(), 5u);
  EXPECT_EQ(info.points[1].size(), 2u);
  for (const auto& pts : info.points)
    for (const auto& pt : pts) EXPECT_TRUE(info.axes.contains(pt)) << pt.x << " " << pt.y;
  EXPECT_EQ(info.outside_points, 0);
  EXPECT_EQ(info.skipped_points, 0);
  EXPECT_TRUE(info.warnings.empty());
  // The range covers the error bars, with a margin: no bar end on the frame.
  EXPECT_LT(info.y.lo, -70);
  EXPECT_GT(info.y.hi, 130);
  EXPECT_GT(info.y.map(-70), info.axes.y0);
  EXPECT_LT(info.y.map(-70), info.axes.y1);
  // The axes sit inside the canvas, and the mapping uses exactly the axes rectangle.
  EXPECT_TRUE(info.area.contains({info.axes.x0, info.axes.y0}));
  EXPECT_TRUE(info.area.contains({info.axes.x1, info.axes.y1}));
  EXPECT_FLOAT_EQ(info.x.map(info.x.lo), info.axes.x0);
  EXPECT_FLOAT_EQ(info.y.map(info.y.hi), info.axes.y0);
  EXPECT_TRUE(all_vertices_finite(out));
}

TEST(PlotLayout, FixedRangeIsKeptAndOutsidePointsCounted) {
  Plot p;
  p.x.min = 0;
  p.x.max = 5;
  p.y.min = 0;
  p.y.max = 1;
  p.series.push_back(series("a", {1, 2, 9}, {0.5, 1.5, 0.5}));
  DrawList out;
  const auto info = lay_out(p, out);
  EXPECT_DOUBLE_EQ(info.x.lo, 0);
  EXPECT_DOUBLE_EQ(info.x.hi, 5);
  EXPECT_DOUBLE_EQ(info.y.hi, 1);
  EXPECT_EQ(info.outside_points, 2);
  // What falls outside the axes is drawn under the axes' clip rectangle.
  bool clipped_batch = false;
  for (const auto& b : out.batches())
    if (b.clipped) {
      clipped_batch = true;
      EXPECT_FLOAT_EQ(b.clip_min.x, info.axes.x0);
      EXPECT_FLOAT_EQ(b.clip_max.y, info.axes.y1);
    }
  EXPECT_TRUE(clipped_batch);
}

// A category axis (the study report's arms): its named positions are the ticks, drawn as their
// names under the axis at the mapped x; a name outside the range is left out.
TEST(PlotLayout, CategoryAxisLabelsItsPositionsByName) {
  Plot p;
  p.x.min = 0.5;
  p.x.max = 2.5;
  p.x.categories = {{1, "default"}, {2, "restitution-0"}, {3, "outside"}};
  p.series.push_back(series("a", {1, 2}, {0.2, 0.4}));
  DrawList out;
  const auto info = lay_out(p, out);
  ASSERT_EQ(info.x_ticks.size(), 2u);
  EXPECT_EQ(info.x_ticks[0].label, "default");
  EXPECT_EQ(info.x_ticks[1].label, "restitution-0");
  int found = 0;
  for (const auto& t : out.texts()) {
    if (t.text == "default" || t.text == "restitution-0") {
      ++found;
      EXPECT_NEAR(t.pos.x, info.x.map(t.text == "default" ? 1 : 2), 1.0) << t.text;
      EXPECT_GT(t.pos.y, info.axes.y1) << "a category name above the axis";
    }
    EXPECT_NE(t.text, "outside");
    EXPECT_NE(t.text, "1.5");  // no automatic ticks beside the names
  }
  EXPECT_EQ(found, 2);
}

// Many long names (a screening's twelve arms) alternate between two rows rather than overlap.
TEST(PlotLayout, CrowdedCategoryNamesTakeTwoRows) {
  Plot p;
  p.x.title = "arm";
  p.x.min = 0.5;
  p.x.max = 12.5;
  for (int i = 1; i <= 12; ++i) p.x.categories.push_back({i, "settle-energy-" + std::to_string(i)});
  p.series.push_back(series("a", {1, 12}, {0.2, 0.4}));
  DrawList out;
  const auto info = lay_out(p, out, 1600, 900);
  std::map<float, std::vector<const TextItem*>> rows;  // baseline -> the names on it
  for (const auto& t : out.texts())
    if (t.text.rfind("settle-energy-", 0) == 0) rows[t.pos.y].push_back(&t);
  ASSERT_EQ(rows.size(), 2u) << "the names should take exactly two rows";
  for (const auto& [y, names] : rows) {
    EXPECT_GT(y, info.axes.y1);
    for (size_t i = 1; i < names.size(); ++i) {
      const float gap =
          (names[i]->pos.x - 0.5f * text_width(names[i]->text, names[i]->size_px)) -
          (names[i - 1]->pos.x + 0.5f * text_width(names[i - 1]->text, names[i - 1]->size_px));
      EXPECT_GT(gap, 0) << names[i - 1]->text << " runs into " << names[i]->text;
    }
  }
  // And the axis title stays below both rows.
  for (const auto& t : out.texts()) {
    if (t.text == "arm") {
      EXPECT_GT(t.pos.y, rows.rbegin()->first);
    }
  }
}

// Names too long for two rows (twenty arms, one of them 25 characters) take three, and no two
// names of a row touch: every row's names are the ones two rows apart.
TEST(PlotLayout, NamesTooLongForTwoRowsTakeThree) {
  Plot p;
  p.x.min = 0.5;
  p.x.max = 20.5;
  for (int i = 1; i <= 20; ++i)
    p.x.categories.push_back(
        {i, i == 19 ? "reference-face-hill-climb" : "block-limit-" + std::to_string(i)});
  p.series.push_back(series("a", {1, 20}, {0.2, 0.4}));
  DrawList out;
  const auto info = lay_out(p, out, 1600, 900);
  std::map<float, std::vector<const TextItem*>> rows;
  for (const auto& t : out.texts())
    if (t.pos.y > info.axes.y1) rows[t.pos.y].push_back(&t);
  ASSERT_EQ(rows.size(), 3u);
  for (const auto& [y, names] : rows)
    for (size_t i = 1; i < names.size(); ++i) {
      const float gap =
          (names[i]->pos.x - 0.5f * text_width(names[i]->text, names[i]->size_px)) -
          (names[i - 1]->pos.x + 0.5f * text_width(names[i - 1]->text, names[i - 1]->size_px));
      EXPECT_GT(gap, 0) << names[i - 1]->text << " runs into " << names[i]->text;
    }
}

TEST(PlotLayout, LogAxisSkipsNonPositiveDataCleanly) {
  Plot p;
  p.y.scale = AxisScale::kLog;
  p.series.push_back(series("a", {1, 2, 3, 4, 5}, {0, -1, 1e-3, 0.1, NAN}));
  p.series[0].line = true;
  DrawList out;
  const auto info = lay_out(p, out);
  EXPECT_EQ(info.skipped_points, 3);
  EXPECT_EQ(info.points[0].size(), 2u);
  EXPECT_FALSE(info.warnings.empty());
  bool names_it = false;
  for (const auto& w : info.warnings)
    names_it |= w.find("y <= 0 on a log axis") != std::string::npos;
  EXPECT_TRUE(names_it);
  EXPECT_GT(info.y.lo, 0);
  EXPECT_LT(info.y.lo, 1e-3);
  EXPECT_GT(info.y.hi, 0.1);
  // The skipped points' x values do not stretch the x axis either.
  EXPECT_GT(info.x.lo, 2.5);
  EXPECT_TRUE(all_vertices_finite(out));
  for (const auto& pt : info.points[0]) EXPECT_TRUE(info.axes.contains(pt));
}

TEST(PlotLayout, LogAxisWithNothingDrawableFallsBackToOneDecade) {
  Plot p;
  p.y.scale = AxisScale::kLog;
  p.y.min = -1;  // unusable on a log axis
  p.series.push_back(series("a", {1, 2}, {0, -5}));
  DrawList out;
  const auto info = lay_out(p, out);
  EXPECT_EQ(info.skipped_points, 2);
  EXPECT_DOUBLE_EQ(info.y.lo, 1);
  EXPECT_DOUBLE_EQ(info.y.hi, 10);
  bool fixed_warning = false;
  for (const auto& w : info.warnings) fixed_warning |= w.find("fixed minimum") != std::string::npos;
  EXPECT_TRUE(fixed_warning);
  EXPECT_FALSE(info.y_ticks.empty());
  EXPECT_TRUE(all_vertices_finite(out));
}

// Figure 2 with 8 avalanches per shape: n_s between 1/8 and 3/8, less than a decade. The axis
// must still be readable: its ends go out to 1, 2, 5 x 10^k and carry labels.
TEST(PlotLayout, ShortLogAxisGetsLabelledEnds) {
  Plot p;
  p.y.scale = AxisScale::kLog;
  p.series.push_back(series("a", {1, 2, 3}, {0.125, 0.25, 0.375}));
  DrawList out;
  const auto info = lay_out(p, out);
  EXPECT_DOUBLE_EQ(info.y.lo, 0.1);
  EXPECT_DOUBLE_EQ(info.y.hi, 0.5);
  std::vector<std::string> labels;
  for (const auto& t : info.y_ticks)
    if (!t.label.empty()) labels.push_back(t.label);
  EXPECT_EQ(labels, (std::vector<std::string>{"0.1", "0.2", "0.5"}));
  for (const auto& pt : info.points[0]) EXPECT_TRUE(info.axes.contains(pt));
  // A fixed end is the user's and stays where it was put.
  p.y.max = 0.4;
  const auto fixed = lay_out(p, out);
  EXPECT_DOUBLE_EQ(fixed.y.lo, 0.1);
  EXPECT_DOUBLE_EQ(fixed.y.hi, 0.4);
}

}  // namespace
}  // namespace clogbox::render

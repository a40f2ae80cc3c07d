// Plot layout without GL: data -> pixel mapping, series inside the axes, log axes and bad data,
// legend entries, and text sizes at talk size.
#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include "clogbox/render/plot.h"

namespace clogbox::render {
namespace {

Series series(const std::string& label, std::vector<double> x, std::vector<double> y) {
  Series s;
  s.label = label;
  s.color = {0.8f, 0.2f, 0.1f, 1};
  s.x = std::move(x);
  s.y = std::move(y);
  return s;
}

PlotLayout lay_out(const Plot& p, DrawList& out, int w = 1200, int h = 900) {
  return layout_plot_into(p, PixelRect{0, 0, static_cast<float>(w), static_cast<float>(h)},
                          default_plot_style(w, h), out);
}

bool all_vertices_finite(const DrawList& d) {
  for (const auto& b : d.batches())
    for (const auto& v : b.triangles)
      if (!std::isfinite(v.p.x) || !std::isfinite(v.p.y)) return false;
  for (const auto& t : d.texts())
    if (!std::isfinite(t.pos.x) || !std::isfinite(t.pos.y)) return false;
  return true;
}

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

TEST(PlotLayout, LegendHasOneEntryPerLabelledSeries) {
  Plot p;
  for (int i = 0; i < 4; ++i)
    p.series.push_back(series("series " + std::to_string(i), {0, 1}, {double(i), double(i + 1)}));
  p.series.push_back(series("", {0, 1}, {0, 2}));  // a guide line: not in the legend
  DrawList out;
  const auto info = lay_out(p, out);
  ASSERT_EQ(info.legend.size(), 4u);
  for (size_t i = 0; i < 4; ++i) {
    EXPECT_EQ(info.legend[i].label, "series " + std::to_string(i));
    EXPECT_TRUE(info.axes.contains({info.legend[i].box.x0, info.legend[i].box.y0}));
    EXPECT_TRUE(info.axes.contains({info.legend[i].box.x1, info.legend[i].box.y1}));
    if (i > 0) {
      EXPECT_GE(info.legend[i].box.y0, info.legend[i - 1].box.y1 - 0.01f);
    }
  }
  // Top right by default.
  EXPECT_GT(info.legend[0].box.x0, 0.5f * (info.axes.x0 + info.axes.x1));
  EXPECT_LT(info.legend[0].box.y0, 0.5f * (info.axes.y0 + info.axes.y1));
  int label_texts = 0;
  for (const auto& t : out.texts()) label_texts += t.text.rfind("series ", 0) == 0;
  EXPECT_EQ(label_texts, 4);

  p.legend = LegendPosition::kBottomLeft;
  DrawList out2;
  const auto bl = lay_out(p, out2);
  ASSERT_EQ(bl.legend.size(), 4u);
  EXPECT_LT(bl.legend[0].box.x0, 0.5f * (bl.axes.x0 + bl.axes.x1));
  EXPECT_GT(bl.legend[3].box.y1, 0.5f * (bl.axes.y0 + bl.axes.y1));
  p.legend = LegendPosition::kNone;
  DrawList out3;
  EXPECT_TRUE(lay_out(p, out3).legend.empty());
}

// Which quarter of the axes a legend box sits in.
std::pair<bool, bool> right_and_top(const PlotLayout& info) {
  const PixelRect& b = info.legend.front().box;
  return {b.x0 > 0.5f * (info.axes.x0 + info.axes.x1), b.y0 < 0.5f * (info.axes.y0 + info.axes.y1)};
}

TEST(PlotLayout, BestLegendGoesWhereItHidesNoData) {
  // J_N-like curves: 1 at small D, falling at large D, with wide error bars there (0.1 to 0.95):
  // the only empty corner is the bottom left.
  Plot p;
  p.legend = LegendPosition::kBest;
  for (int k = 0; k < 3; ++k) {
    Series s = series("shape " + std::to_string(k), {1, 2, 3, 4}, {1, 1, 1, 0.5 - 0.1 * k});
    s.line = true;
    s.y_low = {0.7, 0.7, 0.6, 0.1};
    s.y_high = {1, 1, 1, 0.95};
    p.series.push_back(s);
  }
  p.y.min = 0;
  p.y.max = 1.05;
  DrawList out;
  const auto info = lay_out(p, out);
  ASSERT_EQ(info.legend.size(), 3u);
  EXPECT_EQ(right_and_top(info), std::make_pair(false, false)) << "bottom left";
  // Nothing it could hide in the legend's rows: no data point inside its box.
  PixelRect box = info.legend.front().box;
  box.y1 = info.legend.back().box.y1;
  for (const auto& pts : info.points)
    for (const Point& q : pts) EXPECT_FALSE(box.contains(q, 0)) << q.x << ", " << q.y;

  // Rising curves fill the top right and the bottom left: the top left is free.
  Plot rising;
  rising.legend = LegendPosition::kBest;
  rising.series.push_back(series("up", {0, 1, 2, 3, 4}, {0, 0.05, 0.1, 0.6, 1}));
  rising.series.back().line = true;
  DrawList out2;
  EXPECT_EQ(right_and_top(lay_out(rising, out2)), std::make_pair(false, true)) << "top left";

  // A fit line running 10^300 decades off a log axis is clipped before it is sampled.
  Plot steep;
  steep.legend = LegendPosition::kBest;
  steep.y.scale = AxisScale::kLog;
  steep.y.min = 1e-3, steep.y.max = 1;
  steep.series.push_back(series("fit", {0, 100}, {0.5, 1e-300}));
  steep.series.back().line = true;
  steep.series.back().marker.visible = false;
  DrawList out4;
  const auto info4 = lay_out(steep, out4);
  EXPECT_EQ(info4.legend.size(), 1u);
  EXPECT_TRUE(all_vertices_finite(out4));

  // Data nowhere near any corner: a tie, and the top right wins, as the fixed default.
  Plot middle;
  middle.legend = LegendPosition::kBest;
  middle.series.push_back(series("mid", {0, 0.5, 1}, {0.5, 0.5, 0.5}));
  middle.x.min = -5, middle.x.max = 6, middle.y.min = -5, middle.y.max = 6;
  DrawList out3;
  EXPECT_EQ(right_and_top(lay_out(middle, out3)), std::make_pair(true, true)) << "top right";
}

TEST(PlotLayout, TalkSizeTextIsReadableAndInsideTheCanvas) {
  Plot p;
  p.title = "Jamming probability";
  p.annotations = {"1500 avalanches per point"};
  p.x.title = "aperture D / d";
  p.y.title = "J₁₅(D)";
  p.series.push_back(series("disk", {1.5, 2, 3, 4, 5, 6}, {1, 0.95, 0.7, 0.3, 0.1, 0.01}));
  const DrawList out = layout_plot(p, 1200, 900);
  ASSERT_FALSE(out.texts().empty());
  for (const auto& t : out.texts()) {
    EXPECT_GE(t.size_px, 14.0f) << t.text;
    if (t.vertical) continue;
    const float w = text_width(t.text, t.size_px);
    const float x0 = t.anchor == TextAnchor::kLeft     ? t.pos.x
                     : t.anchor == TextAnchor::kCenter ? t.pos.x - w / 2
                                                       : t.pos.x - w;
    EXPECT_GE(x0, 0.0f) << t.text;
    EXPECT_LE(x0 + w, 1200.0f) << t.text;
    EXPECT_GT(t.pos.y - t.size_px, 0.0f) << t.text;
    EXPECT_LE(t.pos.y, 900.0f) << t.text;
  }
}

TEST(PlotLayout, TickLabelsDoNotOverlap) {
  Plot p;
  p.series.push_back(series("a", {0, 1234567}, {1e-7, 2e-3}));
  p.y.scale = AxisScale::kLog;
  DrawList out;
  const auto info = lay_out(p, out, 800, 600);
  const PlotStyle st = default_plot_style(800, 600);
  float prev_right = -1e9f;
  for (const auto& t : info.x_ticks) {
    if (t.label.empty()) continue;
    const float x = info.x.map(t.value), w = text_width(t.label, st.tick_px);
    EXPECT_GT(x - w / 2, prev_right) << t.label;
    prev_right = x + w / 2;
  }
  float prev_y = 1e9f;
  for (const auto& t : info.y_ticks) {
    if (t.label.empty()) continue;
    const float y = info.y.map(t.value);
    EXPECT_LT(y, prev_y - st.tick_px) << t.label;  // ticks go up the screen
    prev_y = y;
  }
}

TEST(PlotLayout, DefaultStyleScalesWithTheCanvas) {
  const auto talk = default_plot_style(1200, 900);
  EXPECT_FLOAT_EQ(talk.tick_px, 18);
  EXPECT_GE(talk.tick_px, 14);
  const auto big = default_plot_style(2400, 1800);
  EXPECT_FLOAT_EQ(big.tick_px, 36);
  EXPECT_FLOAT_EQ(big.line_px, 2 * talk.line_px);
  const auto tiny = default_plot_style(300, 200);
  EXPECT_FLOAT_EQ(tiny.tick_px, 10);  // the floor
  EXPECT_GE(tiny.frame_px, 1);
}

TEST(PlotLayout, TooSmallAreaDrawsNoSeriesButSaysSo) {
  Plot p;
  p.x.title = "x";
  p.y.title = "y";
  p.series.push_back(series("a", {0, 1}, {0, 1}));
  DrawList out;
  const auto info =
      layout_plot_into(p, PixelRect{0, 0, 40, 30}, default_plot_style(1200, 900), out);
  EXPECT_FALSE(info.warnings.empty());
  EXPECT_TRUE(all_vertices_finite(out));
}

TEST(PlotLayout, FigurePanelsTileTheCanvas) {
  Figure f;
  for (int i = 0; i < 2; ++i) {
    Plot p;
    p.title = "panel " + std::to_string(i);
    p.series.push_back(series("a", {0, 1}, {0, 1}));
    f.panels.push_back(p);
  }
  const auto wide = layout_figure_detailed(f, 1200, 900);
  ASSERT_EQ(wide.panels.size(), 2u);
  EXPECT_FLOAT_EQ(wide.panels[0].area.x1, 600);  // side by side on a wide canvas
  EXPECT_FLOAT_EQ(wide.panels[1].area.x0, 600);
  EXPECT_FLOAT_EQ(wide.panels[1].area.y1, 900);
  EXPECT_LE(wide.panels[0].axes.x1, wide.panels[1].axes.x0);
  for (const auto& t : wide.draw.texts()) EXPECT_GE(t.size_px, 14.0f) << t.text;
  const auto tall = layout_figure_detailed(f, 800, 1200);
  EXPECT_FLOAT_EQ(tall.panels[0].area.y1, 600);  // stacked on a tall one
  f.columns = 2;
  EXPECT_FLOAT_EQ(layout_figure_detailed(f, 800, 1200).panels[1].area.x0, 400);
  EXPECT_TRUE(layout_figure_detailed(Figure{}, 100, 100).panels.empty());
}

}  // namespace
}  // namespace clogbox::render

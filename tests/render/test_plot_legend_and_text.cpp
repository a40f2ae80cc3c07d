// The plot layout's legend, text sizes, styles and figure panels.
#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include "clogbox/render/plot.h"
#include "plot_test_helpers.h"

namespace clogbox::render {
namespace {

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

TEST(PlotLayout, OutsideLegendSitsBesideTheAxesAndHidesNoData) {
  // Markers and error bars in every corner, as a study's arms on a category axis: no corner is
  // free, and beside the axes the legend covers none of them.
  Plot p;
  for (int k = 0; k < 2; ++k) {
    Series s = series("point " + std::to_string(k), {1, 2, 3, 4}, {0.05, 0.95, 0.05, 0.95});
    s.y_low = {0, 0.8, 0, 0.8};
    s.y_high = {0.2, 1, 0.2, 1};
    p.series.push_back(s);
  }
  p.x.min = 0.9, p.x.max = 4.1, p.y.min = 0, p.y.max = 1;
  DrawList inside_out;
  const PlotLayout inside = lay_out(p, inside_out);  // top right, over the data
  p.legend = LegendPosition::kOutsideRight;
  DrawList out;
  const PlotLayout info = lay_out(p, out);
  ASSERT_EQ(info.legend.size(), 2u);
  const PixelRect first = info.legend.front().box, last = info.legend.back().box;
  EXPECT_GT(first.x0, info.axes.x1) << "right of the frame";
  EXPECT_LE(first.x1, info.area.x1) << "inside the canvas";
  EXPECT_GE(first.y0, info.axes.y0) << "level with the axes' top (its first row, under padding)";
  EXPECT_LT(first.y0, info.axes.y0 + 20);
  EXPECT_LT(info.axes.x1, inside.axes.x1) << "the axes narrowed to make room";
  EXPECT_NEAR(info.axes.x0, inside.axes.x0, 0.01f);
  PixelRect box = first;
  box.y1 = last.y1;
  for (const auto& pts : info.points)
    for (const Point& q : pts) EXPECT_FALSE(box.contains(q, 0)) << q.x << ", " << q.y;
  // The same plot with the legend in the top right corner does cover a marker: the test's scene
  // really has no free corner there.
  PixelRect corner = inside.legend.front().box;
  corner.y1 = inside.legend.back().box.y1;
  bool covered = false;
  for (const auto& pts : inside.points)
    for (const Point& q : pts) covered = covered || corner.contains(q, 4);
  EXPECT_TRUE(covered);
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

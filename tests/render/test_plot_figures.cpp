// The paper's Figures 2 and 3 built from statistics: series per shape, fitted tails, error bars,
// legends, and the shared shape palette.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <set>
#include <tuple>
#include <utility>

#include "clogbox/render/figures.h"
#include "draw_list_checks.h"
// The font module is private to clogbox_render; its header needs nothing beyond the standard
// library, so the glyph-coverage test below reads it from the source tree.
#include "../../engine/render/src/font.h"

namespace clogbox::render {
namespace {

using test::same;

// Geometric sizes with decay length `scale`, a few censored at `cap` (the silo emptied).
std::vector<AvalancheSample> avalanches(double scale, int count, uint64_t seed, int cap = 2000) {
  std::mt19937_64 rng(seed);
  std::geometric_distribution<int> geo(1 - std::exp(-1 / scale));
  std::vector<AvalancheSample> out;
  for (int i = 0; i < count; ++i) {
    const int s = 1 + geo(rng);
    out.push_back(s >= cap ? AvalancheSample{cap, true} : AvalancheSample{s, false});
  }
  return out;
}

// A study's figure shows one shape at several apertures side by side: each of six looks
// different (colour or fill), keeps the shape's marker, and the smallest is the shape's own look.
TEST(PlotFigures, OneShapeAtSixAperturesGivesSixDifferentLooks) {
  for (Shape shape : all_shapes()) {
    std::set<std::tuple<float, float, float, bool>> looks;
    for (int rank = 0; rank < 6; ++rank) {
      Series s;
      style_shape_at_aperture(s, shape, rank);
      EXPECT_EQ(s.marker.vertices, shape_marker(shape).vertices) << shape_name(shape);
      EXPECT_TRUE(s.marker.visible);
      EXPECT_FLOAT_EQ(s.color.a, 1.0f);
      looks.insert({s.color.r, s.color.g, s.color.b, s.marker.filled});
      if (rank == 0) {
        EXPECT_TRUE(same(s.color, shape_color(shape))) << shape_name(shape);
        EXPECT_TRUE(s.marker.filled);
      }
      // Never more than 60% of the way to white (visible on the white plot), and the same way
      // for every channel (the hue stays the shape's).
      const Color c = shape_color(shape);
      const float tr = c.r < 1 ? (s.color.r - c.r) / (1 - c.r) : -1;
      for (const auto& [mine, own] : {std::pair{s.color.g, c.g}, std::pair{s.color.b, c.b}})
        if (own < 1 && tr >= 0) {
          EXPECT_NEAR((mine - own) / (1 - own), tr, 1e-5f);
        }
      EXPECT_LE(tr, 0.6f + 1e-5f);
    }
    EXPECT_EQ(looks.size(), 6u) << shape_name(shape);
  }
}

TEST(PlotFigures, ShapePaletteIsDistinctAndMarkersAreTheShapes) {
  std::set<std::tuple<float, float, float>> colours;
  for (Shape s : all_shapes()) {
    const Color c = shape_color(s);
    colours.insert({c.r, c.g, c.b});
    EXPECT_FLOAT_EQ(c.a, 1.0f);
    EXPECT_EQ(shape_marker(s).vertices, static_cast<int>(s));  // a built-in id is its n (0: disk)
    // Okabe-Ito's yellow (240, 228, 66) is left out: too pale on white.
    EXPECT_FALSE(std::abs(c.r - 240 / 255.0f) < 1e-3 && std::abs(c.g - 228 / 255.0f) < 1e-3);
  }
  EXPECT_EQ(colours.size(), all_shapes().size());
  // Shapes registered at run time (ids from 100, as tests/engine/test_shape_parts.cpp's domino)
  // get colours of their own, neither grey nor a built-in's, and two neighbours differ.
  for (int id = 100; id < 106; ++id) {
    const Color c = shape_color(static_cast<Shape>(id));
    EXPECT_EQ(colours.count({c.r, c.g, c.b}), 0u) << id;
    EXPECT_FALSE(c.r == c.g && c.g == c.b) << id << ": grey";
    const Color next = shape_color(static_cast<Shape>(id + 1));
    EXPECT_FALSE(same(c, next)) << id;
  }
  const Color orange = shape_color(Shape::kTriangle);  // Okabe-Ito orange
  EXPECT_NEAR(orange.r, 230 / 255.0, 1e-6);
  EXPECT_NEAR(orange.g, 159 / 255.0, 1e-6);
  EXPECT_NEAR(orange.b, 0.0, 1e-6);
}

TEST(PlotFigures, TextHelpers) {
  EXPECT_EQ(count_range_text({1500, 1500}), "1500");
  EXPECT_EQ(count_range_text({1500, 1480, 1490}), "1480–1500");
  EXPECT_EQ(count_range_text({}), "0");
  EXPECT_EQ(avalanche_count_text({1, 1}), "1 avalanche");
  EXPECT_EQ(avalanche_count_text({8}), "8 avalanches");
  EXPECT_EQ(avalanche_count_text({1, 8}), "1–8 avalanches");
  EXPECT_EQ(avalanche_count_text({}), "0 avalanches");
  EXPECT_EQ(subscript_number(15), "₁₅");
  EXPECT_EQ(subscript_number(50), "₅₀");
}

TEST(PlotFigures, ShapeDistributionBinsAndFits) {
  const auto a = avalanches(30, 1500, 3);
  const auto d = make_shape_distribution(Shape::kSquare, a);
  EXPECT_EQ(d.avalanches, 1500);
  ASSERT_FALSE(d.bins.empty());
  const double width = d.bins[0].high - d.bins[0].low;
  EXPECT_GE(d.bins.size(), 20u);  // about 40 bins to the largest size
  EXPECT_LE(d.bins.size(), 100u);
  EXPECT_DOUBLE_EQ(width, nice_number(width, true));
  ASSERT_TRUE(d.tail.ok);
  EXPECT_NEAR(d.tail.scale, 30, 3 * d.tail.scale_error);
  EXPECT_EQ(make_shape_distribution(Shape::kSquare, a, 5).bins[0].high, 5);
}

TEST(PlotFigures, Figure2HasAMarkerSeriesAndATailLinePerShape) {
  std::vector<ShapeDistribution> shapes;
  uint64_t seed = 10;
  for (Shape s : {Shape::kDisk, Shape::kTriangle, Shape::kSquare, Shape::kPentagon, Shape::kHexagon,
                  Shape::kHeptagon}) {
    const double scale = s == Shape::kDisk ? 120 : 25;
    shapes.push_back(make_shape_distribution(s, avalanches(scale, 1500, ++seed)));
  }
  const Plot p = figure2_plot(shapes, 3.5);
  EXPECT_EQ(p.y.scale, AxisScale::kLog);
  EXPECT_EQ(p.x.scale, AxisScale::kLinear);
  ASSERT_EQ(p.series.size(), 12u);  // data + fit for each shape
  ASSERT_FALSE(p.annotations.empty());
  EXPECT_NE(p.annotations[0].find("D = 3.5 d"), std::string::npos);
  EXPECT_NE(p.annotations[0].find("1500 avalanches per shape"), std::string::npos);
  for (size_t i = 0; i < shapes.size(); ++i) {
    const Series& data = p.series[2 * i];
    const Series& fit = p.series[2 * i + 1];
    EXPECT_TRUE(same(data.color, shape_color(shapes[i].shape)));
    EXPECT_TRUE(same(fit.color, data.color));
    EXPECT_EQ(data.label.rfind(shape_name(shapes[i].shape), 0), 0u) << data.label;
    EXPECT_NE(data.label.find("s₀ ="), std::string::npos);
    for (double y : data.y) EXPECT_GT(y, 0);  // empty bins left out of a log plot
    EXPECT_TRUE(fit.label.empty());
    EXPECT_TRUE(fit.line);
    EXPECT_FALSE(fit.marker.visible);
    EXPECT_FALSE(fit.affects_range);
    ASSERT_EQ(fit.x.size(), 2u);
    EXPECT_DOUBLE_EQ(fit.x[0], shapes[i].tail.s_min);
    EXPECT_DOUBLE_EQ(fit.y[0], shapes[i].tail.density(fit.x[0]));
    // The slope on the log axis is the fitted decay rate.
    EXPECT_NEAR(std::log(fit.y[1] / fit.y[0]) / (fit.x[1] - fit.x[0]), std::log(shapes[i].tail.q),
                1e-9);
  }
  DrawList out;
  const auto info =
      layout_plot_into(p, PixelRect{0, 0, 1200, 900}, default_plot_style(1200, 900), out);
  EXPECT_EQ(info.legend.size(), shapes.size());
  EXPECT_EQ(info.skipped_points, 0);
  for (size_t i = 0; i < p.series.size(); i += 2)
    for (const auto& pt : info.points[i]) EXPECT_TRUE(info.axes.contains(pt));
  for (const auto& t : out.texts()) EXPECT_GE(t.size_px, 14.0f) << t.text;
}

// With ~20 avalanches (the paper's size, a first look) a fit can start under the lowest bin or
// over the highest; the axis must reach it, or the fit is clipped away whole.
TEST(PlotFigures, Figure2ShowsTheStartOfEveryFit) {
  int lowered = 0;
  for (uint64_t seed = 1; seed <= 30; ++seed) {
    const std::vector<ShapeDistribution> shapes = {
        make_shape_distribution(Shape::kDisk, avalanches(26, 23, seed)),
        make_shape_distribution(Shape::kSquare, avalanches(3, 22, seed + 100))};
    const Plot p = figure2_plot(shapes, 3.5);
    lowered += p.y.min.has_value() || p.y.max.has_value();
    DrawList out;
    const auto info =
        layout_plot_into(p, PixelRect{0, 0, 1200, 900}, default_plot_style(1200, 900), out);
    for (size_t i = 0; i < p.series.size(); ++i) {
      if (!p.series[i].line || info.points[i].empty()) continue;
      EXPECT_TRUE(info.axes.contains(info.points[i].front(), 0.5f))
          << "seed " << seed << " series " << i << " at " << info.points[i].front().x << ", "
          << info.points[i].front().y << " axes " << info.axes.x0 << ".." << info.axes.x1 << ", "
          << info.axes.y0 << ".." << info.axes.y1 << " y " << p.series[i].y.front() << " x "
          << p.series[i].x.front();
    }
  }
  EXPECT_GT(lowered, 0) << "no sample needed a wider axis: the test shows nothing";
}

TEST(PlotFigures, Figure3HasTwoPanelsWithWilsonBars) {
  std::vector<ShapeSweep> sweeps;
  for (Shape s : {Shape::kDisk, Shape::kSquare, Shape::kHeptagon}) {
    ShapeSweep sw{s, {}};
    for (double D : {4.0, 2.0, 3.0, 5.0}) {  // unsorted on purpose
      SweepPoint pt{D, {}};
      const auto k15 = static_cast<int64_t>(1500 * std::exp(-(D - 2) / 1.2));
      pt.jamming[15] = wilson_interval(k15, 1500);
      pt.jamming[50] = wilson_interval(std::min<int64_t>(1500, k15 * 2), 1500);
      sw.points.push_back(pt);
    }
    sweeps.push_back(sw);
  }
  sweeps[1].points.push_back({6.0, {}});  // no J_N here: left out
  const Figure f = figure3(sweeps);
  ASSERT_EQ(f.panels.size(), 2u);
  EXPECT_EQ(f.panels[0].title, "(a) N = 15");
  EXPECT_EQ(f.panels[1].title, "(b) N = 50");
  EXPECT_EQ(f.panels[0].y.title, "J₁₅(D)");
  EXPECT_EQ(f.panels[1].legend, LegendPosition::kNone);
  ASSERT_EQ(f.panels[0].annotations.size(), 1u);
  EXPECT_EQ(f.panels[0].annotations[0].rfind("1500 avalanches per point", 0), 0u);
  for (const Plot& p : f.panels) {
    ASSERT_EQ(p.series.size(), 3u);
    EXPECT_LE(*p.y.min, 0.0);
    EXPECT_GE(*p.y.max, 1.0);
    for (const Series& s : p.series) {
      ASSERT_EQ(s.x.size(), 4u);
      ASSERT_EQ(s.y_low.size(), 4u);
      ASSERT_EQ(s.y_high.size(), 4u);
      for (size_t i = 0; i < 4; ++i) {
        EXPECT_LE(s.y_low[i], s.y[i]);
        EXPECT_GE(s.y_high[i], s.y[i]);
        if (i > 0) {
          EXPECT_GT(s.x[i], s.x[i - 1]);  // sorted by D for the joining line
        }
      }
    }
  }
  // The sideways spread is small and keeps the shapes apart.
  const auto& a = f.panels[0].series;
  EXPECT_LT(a[0].x[0], a[1].x[0]);
  EXPECT_LT(a[1].x[0], a[2].x[0]);
  EXPECT_LE(a[2].x[0] - a[0].x[0], 0.03 * 3.0 + 1e-12);
  EXPECT_NEAR(0.5 * (a[0].x[0] + a[2].x[0]), 2.0, 1e-12);
  // Panel (a)'s J_15 at D = 2 is the Wilson interval of 1500 / 1500.
  EXPECT_DOUBLE_EQ(a[0].y[0], 1.0);
  EXPECT_DOUBLE_EQ(a[0].y_high[0], 1.0);

  const auto lay = layout_figure_detailed(f, 1200, 900);
  ASSERT_EQ(lay.panels.size(), 2u);
  EXPECT_EQ(lay.panels[0].legend.size(), 3u);
  EXPECT_TRUE(lay.panels[1].legend.empty());
  for (const auto& panel : lay.panels) {
    EXPECT_EQ(panel.outside_points, 0);
    for (const auto& pts : panel.points)
      for (const auto& pt : pts) EXPECT_TRUE(panel.axes.contains(pt));
  }
  for (const auto& t : lay.draw.texts()) EXPECT_GE(t.size_px, 14.0f) << t.text;
}

// Every character the figures write (superscripts, subscripts, minus, plus-minus, en dash) is in
// the font's atlas: a missing one would be drawn as '?'.
TEST(PlotFigures, EveryCharacterOfTheFiguresHasAGlyph) {
  std::vector<ShapeDistribution> shapes;
  std::vector<ShapeSweep> sweeps;
  uint64_t seed = 40;
  for (Shape s : all_shapes()) {
    ++seed;
    shapes.push_back(
        make_shape_distribution(s, avalanches(20, 300 + static_cast<int>(seed), seed)));
    ShapeSweep sw{s, {}};
    for (double D : {2.0, 3.0}) {
      SweepPoint pt{D, {}};
      pt.jamming[15] = wilson_interval(100, 300 + static_cast<int64_t>(seed));
      pt.jamming[50] = wilson_interval(200, 300 + static_cast<int64_t>(seed));
      sw.points.push_back(pt);
    }
    sweeps.push_back(sw);
  }
  Plot p2 = figure2_plot(shapes, 3.5);
  p2.y.min = 1e-7;  // a decade label with superscripts
  const DrawList d2 = layout_plot(p2, 1200, 900);
  const DrawList d3 = layout_figure(figure3(sweeps), 1200, 900);
  int checked = 0;
  for (const DrawList* d : {&d2, &d3})
    for (const auto& t : d->texts()) {
      const int size = static_cast<int>(std::lround(t.size_px));
      for (uint32_t cp : decode_utf8(t.text)) {
        const GlyphAtlas& atlas = Font::shared().atlas(size, Font::page_of(cp));
        EXPECT_TRUE(atlas.glyphs.count(cp)) << "U+" << std::hex << cp << " in '" << t.text << "'";
        ++checked;
      }
    }
  EXPECT_GT(checked, 500);
}

TEST(PlotFigures, EmptyDataStillLaysOut) {
  const Plot p2 = figure2_plot({}, 3.5);
  EXPECT_TRUE(p2.series.empty());
  DrawList out;
  const auto info =
      layout_plot_into(p2, PixelRect{0, 0, 640, 480}, default_plot_style(640, 480), out);
  EXPECT_TRUE(info.legend.empty());
  const Figure f3 = figure3({});
  ASSERT_EQ(f3.panels.size(), 2u);
  EXPECT_EQ(f3.panels[0].annotations[0].rfind("0 avalanches", 0), 0u);
  const auto all_censored = make_shape_distribution(Shape::kDisk, {{2000, true}, {1990, true}});
  EXPECT_TRUE(all_censored.bins.empty());
  EXPECT_FALSE(all_censored.tail.ok);
  const Plot p = figure2_plot({all_censored}, 6);
  ASSERT_EQ(p.series.size(), 1u);  // no fit line
  EXPECT_NE(p.series[0].label.find("no tail fit"), std::string::npos);
}

}  // namespace
}  // namespace clogbox::render

// The SVG writer on hand-built scenes and plots: the document parses as XML (libxml2), and the
// grains, walls, arch, texts and curves of the draw list are all there as vector elements, in
// the colours and at the places the raster path draws them.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <set>
#include <sstream>

#include "clogbox/render/camera.h"
#include "clogbox/render/figures.h"
#include "clogbox/render/plot.h"
#include "clogbox/render/scene.h"
#include "clogbox/render/style.h"
#include "clogbox/render/svg.h"
#include "frames.h"
#include "svg_reader.h"

namespace clogbox::render {
namespace {

std::string hex(Color c) {
  char buf[8];
  std::snprintf(buf, sizeof buf, "#%02x%02x%02x", static_cast<int>(std::lround(c.r * 255)),
                static_cast<int>(std::lround(c.g * 255)), static_cast<int>(std::lround(c.b * 255)));
  return buf;
}

std::vector<Point> parse_points(const std::string& text) {
  std::vector<Point> pts;
  std::istringstream in(text);
  std::string pair;
  while (in >> pair) {
    const size_t comma = pair.find(',');
    pts.push_back({std::stof(pair.substr(0, comma)), std::stof(pair.substr(comma + 1))});
  }
  return pts;
}

struct SceneSvg {
  DrawList list;
  Camera cam;
  Style style;
  test::SvgDocument doc;
};

SceneSvg scene_svg(const Frame& frame, int w, int h, ColorMode color = ColorMode::kPlain) {
  SceneSvg s;
  s.style = default_style(w, h);
  s.style.color = color;
  s.cam = silo_camera(frame, {0, 0, float(w), float(h)}, s.style);
  build_scene(frame, s.cam, s.style, s.list);
  s.doc = test::parse_svg(svg_document(s.list, w, h));
  return s;
}

TEST(Svg, SceneHasEveryGrainWallArchAndLabelAsVectorElements) {
  const Frame frame = test::clogged_silo();
  const SceneSvg s = scene_svg(frame, 300, 700);
  ASSERT_TRUE(s.doc.ok) << s.doc.error;
  EXPECT_EQ(s.doc.root, "svg");
  EXPECT_EQ(s.doc.root_attributes.at("width"), "300");
  EXPECT_EQ(s.doc.root_attributes.at("viewBox"), "0 0 300 700");
  // Squares are polygons of four points, one element per grain, the arch's in the arch colour.
  const auto grains = s.doc.find("polygon", "grain");
  ASSERT_EQ(grains.size(), frame.grains.size());
  for (const auto* g : grains) EXPECT_EQ(parse_points(g->attr("points")).size(), 4u);
  const auto arch = s.doc.find("", "arch");
  ASSERT_EQ(arch.size(), frame.arch.size());
  for (const auto* g : arch) EXPECT_EQ(g->attr("fill"), hex(s.style.arch));
  for (const auto* g : s.doc.find("polygon", "grain"))
    if (g->attr("class") == "grain") {
      EXPECT_EQ(g->attr("fill"), hex(s.style.grain));
    }
  // Four wall slabs (two walls, the base on both sides of the aperture), in the wall colour.
  const auto walls = s.doc.find("polygon", "wall");
  ASSERT_EQ(walls.size(), frame.walls.size());
  for (const auto* w : walls) EXPECT_EQ(w->attr("fill"), hex(s.style.wall));
  // Text stays text: the aperture label and the scale bar's length.
  std::set<std::string> texts;
  for (const auto* t : s.doc.find("text")) texts.insert(t->text);
  EXPECT_EQ(s.doc.find("text").size(), s.list.texts().size());
  EXPECT_TRUE(texts.count("D = 3 d")) << s.doc.find("text").size();
}

TEST(Svg, GrainOutlineCoversExactlyTheBandTheRasterPathFills) {
  Frame frame = test::clogged_silo();
  frame.grains.resize(1);
  frame.arch.clear();
  frame.grains[0].in_arch = false;
  const SceneSvg s = scene_svg(frame, 300, 700);
  ASSERT_TRUE(s.doc.ok) << s.doc.error;
  const auto grains = s.doc.find("polygon", "grain");
  ASSERT_EQ(grains.size(), 1u);
  // The stroke is centred on the band: its outer edge is the grain's true outline, at the
  // circumradius from the centre.
  const std::vector<Point> mid = parse_points(grains[0]->attr("points"));
  const float width = std::stof(grains[0]->attr("stroke-width"));
  const Point c = s.cam.to_pixels(frame.grains[0].x, frame.grains[0].y);
  const double r_px = frame.geometry.circumradius * s.cam.scale;
  const double in_px = frame.geometry.inradius * s.cam.scale;
  for (const Point& p : mid) {
    const double d = std::hypot(p.x - c.x, p.y - c.y);
    // The midline vertex sits half the band inside the outer vertex (along the bisector, scaled).
    EXPECT_NEAR(d, r_px * (1 - 0.5 * width / in_px), 0.02);
  }
  EXPECT_EQ(grains[0]->attr("stroke"), hex(s.style.outline));
}

TEST(Svg, DisksAreCircles) {
  Frame frame = test::clogged_silo();
  frame.geometry = make_grain_geometry(Shape::kDisk, SizeCriterion::kArea);
  const SceneSvg s = scene_svg(frame, 300, 700);
  ASSERT_TRUE(s.doc.ok) << s.doc.error;
  const auto disks = s.doc.find("circle", "grain");
  ASSERT_EQ(disks.size(), frame.grains.size());
  const float r = std::stof(disks[0]->attr("r")), w = std::stof(disks[0]->attr("stroke-width"));
  EXPECT_NEAR(r + w / 2, frame.geometry.circumradius * s.cam.scale, 0.02);
  EXPECT_TRUE(s.doc.find("polygon", "grain").empty());
}

TEST(Svg, SpeedLegendKeepsItsTextAndSwatches) {
  const SceneSvg s = scene_svg(test::clogged_silo(), 300, 700, ColorMode::kSpeed);
  ASSERT_TRUE(s.doc.ok) << s.doc.error;
  std::set<std::string> texts;
  for (const auto* t : s.doc.find("text", "legend")) texts.insert(t->text);
  EXPECT_TRUE(texts.count("speed (d/s)"));
  EXPECT_GE(s.doc.find("polygon", "legend").size(), 32u);  // the colour bar's steps
}

TEST(Svg, TextIsEscapedAndControlCharactersReplaced) {
  DrawList list;
  list.text({{10, 20}, "a < b & \"c\"\x01", 14, {0, 0, 0, 1}, TextAnchor::kLeft, true});
  const std::string svg = svg_document(list, 100, 50);
  const test::SvgDocument doc = test::parse_svg(svg);
  ASSERT_TRUE(doc.ok) << doc.error << "\n" << svg;
  const auto texts = doc.find("text");
  ASSERT_EQ(texts.size(), 1u);
  EXPECT_EQ(texts[0]->text, "a < b & \"c\"\xEF\xBF\xBD");
  EXPECT_EQ(texts[0]->attr("transform"), "rotate(-90 10 20)");
  EXPECT_THROW(svg_document(list, 0, 10), std::invalid_argument);
}

TEST(Svg, PlotCurvesMarkersAndErrorBarsAreThere) {
  std::vector<ShapeSweep> sweeps;
  for (Shape shape : {Shape::kDisk, Shape::kSquare}) {
    ShapeSweep sw{shape, {}};
    for (double d : {2.0, 3.0, 4.0}) {
      SweepPoint p{d, {}};
      p.jamming[15] = wilson_interval(shape == Shape::kDisk ? 3 : 6, 8);
      sw.points.push_back(p);
    }
    sweeps.push_back(sw);
  }
  const Figure fig = figure3(sweeps, {15});
  const FigureLayout layout = layout_figure_detailed(fig, 800, 600);
  const test::SvgDocument doc = test::parse_svg(svg_document(layout.draw, 800, 600));
  ASSERT_TRUE(doc.ok) << doc.error;
  int lines = 0;
  for (const auto& s : fig.panels[0].series) lines += s.line ? 1 : 0;
  EXPECT_EQ(static_cast<int>(doc.find("polyline", "curve").size()), lines);
  EXPECT_GT(lines, 0);
  // A marker per point (each a filled shape plus its outline), three bar lines per point.
  EXPECT_EQ(doc.find("line", "errorbar").size(), 2u * 3u * 3u);
  EXPECT_GE(doc.find("", "marker").size(), 2u * 3u);
  // Curves are clipped to the axes.
  const auto clipped = doc.find("g");
  bool any_clip = false;
  for (const auto* g : clipped) any_clip |= !g->attr("clip-path").empty();
  EXPECT_TRUE(any_clip);
  EXPECT_FALSE(doc.find("text", "axis-title").empty());
}

}  // namespace
}  // namespace clogbox::render

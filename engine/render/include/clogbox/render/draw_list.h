// A draw list: plain 2D primitives in pixel coordinates (origin top-left, y down), with colours.
// Scenes (the silo) and plots (Figures 2 and 3) are turned into draw lists by pure C++ code; only
// the GL backend (gl_backend.h) touches OpenGL, so the same list draws into the viewer's window,
// into an OSMesa buffer, or is inspected by tests. Every call is also kept as one shape (a polygon,
// a circle, a stroke) for vector output (svg.h): the triangles and the shapes come from the same
// calls, so the layout exists once for both.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace clogbox::render {

struct Color {
  float r = 0, g = 0, b = 0, a = 1;
};

struct Point {
  float x = 0, y = 0;
};

enum class TextAnchor { kLeft, kCenter, kRight };

struct TextItem {
  Point pos;  // baseline start (kLeft), baseline centre (kCenter) or baseline end (kRight)
  std::string text;
  float size_px = 14;
  Color color;
  TextAnchor anchor = TextAnchor::kLeft;
  bool vertical = false;  // rotated 90 degrees counter-clockwise (y-axis titles)
};

class DrawList {
 public:
  // Filled convex polygon (triangle fan from the first point).
  void fill_convex(const std::vector<Point>& pts, Color c);
  // Filled circle approximated by `segments` sides.
  void fill_circle(Point centre, float radius, Color c, int segments = 48);
  // The band between two closed polygons with corresponding vertices (an outline drawn inside a
  // shape, with no overdraw of the shape's fill): quads from outer[i], outer[i+1] to inner[i+1],
  // inner[i]. Both must have the same number of points.
  void fill_ring(const std::vector<Point>& outer, const std::vector<Point>& inner, Color c);
  // Circle of `segments` points (the ones fill_circle uses), for rings and custom shapes.
  static std::vector<Point> circle_points(Point centre, float radius, int segments);
  // Closed outline of a polygon, `width` pixels wide (drawn as quads, so any width works).
  void stroke_closed(const std::vector<Point>& pts, float width, Color c);
  // Open polyline.
  void stroke_polyline(const std::vector<Point>& pts, float width, Color c);
  void line(Point a, Point b, float width, Color c);
  void fill_rect(Point top_left, Point bottom_right, Color c);
  void text(TextItem item);
  // A shape filled with `fill` inside an outline band of `outline` colour: `inner` is `outer`
  // inset by `ring_px` (same number of points). The band and the inset fill are drawn with no
  // overlap (a grain: its outline lies inside its true boundary).
  void fill_outlined(const std::vector<Point>& outer, const std::vector<Point>& inner,
                     float ring_px, Color fill, Color outline);
  // The same for a circle of radius `radius` (the band from radius - ring_px to radius).
  void fill_outlined_circle(Point centre, float radius, float ring_px, Color fill, Color outline,
                            int segments = 48);
  // Clip rectangle for what follows (plots clip curves to their axes); empty = no clip.
  void push_clip(Point top_left, Point bottom_right);
  void pop_clip();
  // The class of what follows ("grain", "wall", "curve", ...), kept with every shape and text for
  // vector output and tests; empty = none.
  void set_tag(const std::string& tag);

  // What the backend consumes: triangles (3 vertices each, with colours) in order, text after.
  struct Vertex {
    Point p;
    Color c;
  };
  struct Batch {  // triangles sharing one clip rectangle
    bool clipped = false;
    Point clip_min, clip_max;
    std::vector<Vertex> triangles;
  };
  const std::vector<Batch>& batches() const { return batches_; }
  const std::vector<TextItem>& texts() const { return texts_; }

  // The same drawing as shapes, in order (what svg.h writes). Points are in shape_points().
  enum class ShapeKind {
    kPolygon,         // filled convex polygon (fill_convex, fill_rect)
    kCircle,          // filled circle: centre, radius
    kRing,            // the band between points [first, first + count) and the next `count`
    kStrokeClosed,    // closed outline `width` wide
    kPolyline,        // open polyline `width` wide (line() too)
    kOutlined,        // polygon: outer points then inner points (count each); width = ring
    kOutlinedCircle,  // circle: centre, radius, width = ring
  };
  struct Shape {
    ShapeKind kind = ShapeKind::kPolygon;
    uint32_t first = 0, count = 0;
    Point centre;
    float radius = 0, width = 0;
    Color fill, stroke;  // kOutlined*: fill inside, stroke the band; others: fill only
    int clip = -1;       // index into clips(), -1 = none
    int tag = 0;         // index into tags(); 0 is the empty tag
  };
  const std::vector<Shape>& shapes() const { return shapes_; }
  const std::vector<Point>& shape_points() const { return shape_points_; }
  const std::vector<std::pair<Point, Point>>& clips() const { return clips_; }
  const std::vector<std::string>& tags() const { return tags_; }
  const std::vector<int>& text_tags() const { return text_tags_; }  // one per text()
  void clear();

 private:
  Batch& current();
  Shape& record(ShapeKind kind, const std::vector<Point>& pts, Color c);
  void tessellate_convex(const std::vector<Point>& pts, Color c);
  void tessellate_ring(const std::vector<Point>& outer, const std::vector<Point>& inner, Color c);
  std::vector<Batch> batches_;
  std::vector<TextItem> texts_;
  std::vector<std::pair<Point, Point>> clip_stack_;
  std::vector<Shape> shapes_;
  std::vector<Point> shape_points_;
  std::vector<std::pair<Point, Point>> clips_;
  std::vector<int> clip_index_stack_;
  std::vector<std::string> tags_{std::string()};
  std::vector<int> text_tags_;
  int tag_ = 0;
};

// The font's em size in pixels for text drawn `size_px` high (ascender to descender): what a
// vector format's font-size is.
float font_em_px(float size_px);

// Width in pixels of `text` drawn at `size_px` with the project's font (for layout).
float text_width(const std::string& text, float size_px);

}  // namespace clogbox::render

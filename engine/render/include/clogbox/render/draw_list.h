// A draw list: plain 2D primitives in pixel coordinates (origin top-left, y down), with colours.
// Scenes (the silo) and plots (Figures 2 and 3) are turned into draw lists by pure C++ code; only
// the GL backend (gl_backend.h) touches OpenGL, so the same list draws into the viewer's window,
// into an OSMesa buffer, or is inspected by tests.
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
  // Clip rectangle for what follows (plots clip curves to their axes); empty = no clip.
  void push_clip(Point top_left, Point bottom_right);
  void pop_clip();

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
  void clear();

 private:
  Batch& current();
  std::vector<Batch> batches_;
  std::vector<TextItem> texts_;
  std::vector<std::pair<Point, Point>> clip_stack_;
};

// Width in pixels of `text` drawn at `size_px` with the project's font (for layout).
float text_width(const std::string& text, float size_px);

}  // namespace clogbox::render

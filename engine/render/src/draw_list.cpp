// DrawList: every primitive becomes triangles at once, so the GL backend and tests only ever see
// one kind of geometry. Strokes are built as quads with mitred joins (bevelled when the miter would
// be long), so outlines of any width have no gaps at the corners.
#include "clogbox/render/draw_list.h"

#include <algorithm>
#include <cmath>

namespace clogbox::render {
namespace {

constexpr float kPi = 3.14159265358979f;

Point sub(Point a, Point b) { return {a.x - b.x, a.y - b.y}; }
Point add(Point a, Point b) { return {a.x + b.x, a.y + b.y}; }
Point mul(Point a, float s) { return {a.x * s, a.y * s}; }

Point unit_normal(Point a, Point b) {
  const Point d = sub(b, a);
  const float len = std::hypot(d.x, d.y);
  if (len <= 0) return {0, 0};
  return {-d.y / len, d.x / len};
}

void push_quad(std::vector<DrawList::Vertex>& out, Point a, Point b, Point c, Point d, Color col) {
  out.push_back({a, col});
  out.push_back({b, col});
  out.push_back({c, col});
  out.push_back({a, col});
  out.push_back({c, col});
  out.push_back({d, col});
}

// The two offset points of a stroke at vertex `p` joining incoming normal n0 and outgoing n1.
// Returns false when the miter is too long (sharp corners): the caller bevels instead.
bool miter(Point p, Point n0, Point n1, float half, Point& left, Point& right) {
  const Point m = add(n0, n1);
  const float mlen2 = m.x * m.x + m.y * m.y;
  if (mlen2 < 1e-6f) return false;
  // The miter length is half / cos(theta/2); cos(theta/2) = |m| / 2.
  const float k = 2.0f * half / mlen2;
  if (k * std::sqrt(mlen2) > 4.0f * half) return false;  // miter limit 4
  left = add(p, mul(m, k));
  right = sub(p, mul(m, k));
  return true;
}

// The offset points of a stroke at each of its vertices: where the segment before the vertex
// ends (in_) and the one after it starts (out_), on its left and right. They coincide at a
// mitred vertex and at an open end.
struct StrokeJoints {
  explicit StrokeJoints(size_t n) : in_l(n), in_r(n), out_l(n), out_r(n) {}
  std::vector<Point> in_l, in_r, out_l, out_r;

  void set(size_t i, Point left, Point right) {
    in_l[i] = out_l[i] = left;
    in_r[i] = out_r[i] = right;
  }
  // Vertex i at p, too sharp to mitre: each segment ends square on its own normal, and the
  // wedges between the two ends are filled on both sides.
  void bevel(size_t i, Point p, Point n0, Point n1, float half, Color c,
             std::vector<DrawList::Vertex>& tris) {
    in_l[i] = add(p, mul(n0, half));
    in_r[i] = sub(p, mul(n0, half));
    out_l[i] = add(p, mul(n1, half));
    out_r[i] = sub(p, mul(n1, half));
    for (const Point& v : {p, in_l[i], out_l[i], p, in_r[i], out_r[i]}) tris.push_back({v, c});
  }
  // The quad of the segment from vertex i to vertex j.
  void segment(size_t i, size_t j, Color c, std::vector<DrawList::Vertex>& tris) const {
    push_quad(tris, out_l[i], in_l[j], in_r[j], out_r[i], c);
  }
};

}  // namespace

DrawList::Batch& DrawList::current() {
  const bool clipped = !clip_stack_.empty();
  const Point lo = clipped ? clip_stack_.back().first : Point{};
  const Point hi = clipped ? clip_stack_.back().second : Point{};
  if (batches_.empty() || batches_.back().clipped != clipped ||
      (clipped && (batches_.back().clip_min.x != lo.x || batches_.back().clip_min.y != lo.y ||
                   batches_.back().clip_max.x != hi.x || batches_.back().clip_max.y != hi.y))) {
    batches_.push_back(Batch{clipped, lo, hi, {}});
  }
  return batches_.back();
}

DrawList::Shape& DrawList::record(ShapeKind kind, const std::vector<Point>& pts, Color c) {
  Shape shape;
  shape.kind = kind;
  shape.first = static_cast<uint32_t>(shape_points_.size());
  shape.count = static_cast<uint32_t>(pts.size());
  shape.fill = c;
  shape.clip = clip_index_stack_.empty() ? -1 : clip_index_stack_.back();
  shape.tag = tag_;
  shape_points_.insert(shape_points_.end(), pts.begin(), pts.end());
  shapes_.push_back(shape);
  return shapes_.back();
}

void DrawList::tessellate_convex(const std::vector<Point>& pts, Color c) {
  auto& tris = current().triangles;
  for (size_t i = 1; i + 1 < pts.size(); ++i) {
    tris.push_back({pts[0], c});
    tris.push_back({pts[i], c});
    tris.push_back({pts[i + 1], c});
  }
}

void DrawList::tessellate_ring(const std::vector<Point>& outer, const std::vector<Point>& inner,
                               Color c) {
  const size_t n = outer.size();
  auto& tris = current().triangles;
  for (size_t i = 0; i < n; ++i) {
    const size_t j = (i + 1) % n;
    push_quad(tris, outer[i], outer[j], inner[j], inner[i], c);
  }
}

void DrawList::fill_convex(const std::vector<Point>& pts, Color c) {
  if (pts.size() < 3) return;
  tessellate_convex(pts, c);
  record(ShapeKind::kPolygon, pts, c);
}

std::vector<Point> DrawList::circle_points(Point centre, float radius, int segments) {
  if (segments < 3) segments = 3;
  std::vector<Point> pts(static_cast<size_t>(segments));
  for (int i = 0; i < segments; ++i) {
    const float a = 2.0f * kPi * static_cast<float>(i) / static_cast<float>(segments);
    pts[static_cast<size_t>(i)] = {centre.x + radius * std::cos(a),
                                   centre.y + radius * std::sin(a)};
  }
  return pts;
}

void DrawList::fill_circle(Point centre, float radius, Color c, int segments) {
  if (radius <= 0) return;
  tessellate_convex(circle_points(centre, radius, segments), c);
  Shape& s = record(ShapeKind::kCircle, {}, c);
  s.centre = centre;
  s.radius = radius;
}

void DrawList::fill_ring(const std::vector<Point>& outer, const std::vector<Point>& inner,
                         Color c) {
  const size_t n = outer.size();
  if (n < 3 || inner.size() != n) return;
  tessellate_ring(outer, inner, c);
  record(ShapeKind::kRing, outer, c);
  shape_points_.insert(shape_points_.end(), inner.begin(), inner.end());
}

void DrawList::fill_outlined(const std::vector<Point>& outer, const std::vector<Point>& inner,
                             float ring_px, Color fill, Color outline) {
  const size_t n = outer.size();
  if (n < 3 || inner.size() != n) return;
  tessellate_ring(outer, inner, outline);
  tessellate_convex(inner, fill);
  Shape& s = record(ShapeKind::kOutlined, outer, fill);
  shape_points_.insert(shape_points_.end(), inner.begin(), inner.end());
  s.stroke = outline;
  s.width = ring_px;
}

void DrawList::fill_outlined_circle(Point centre, float radius, float ring_px, Color fill,
                                    Color outline, int segments) {
  if (radius <= 0) return;
  const std::vector<Point> outer = circle_points(centre, radius, segments);
  const std::vector<Point> inner =
      circle_points(centre, std::max(0.0f, radius - ring_px), segments);
  tessellate_ring(outer, inner, outline);
  tessellate_convex(inner, fill);
  Shape& s = record(ShapeKind::kOutlinedCircle, {}, fill);
  s.stroke = outline;
  s.centre = centre;
  s.radius = radius;
  s.width = std::min(ring_px, radius);
}

void DrawList::stroke_closed(const std::vector<Point>& pts, float width, Color c) {
  const size_t n = pts.size();
  if (n < 2 || width <= 0) return;
  if (n == 2) {
    line(pts[0], pts[1], width, c);
    return;
  }
  record(ShapeKind::kStrokeClosed, pts, c).width = width;
  const float half = width / 2;
  auto& tris = current().triangles;
  // Offset points at every vertex; a bevelled vertex gets separate points for its two edges.
  StrokeJoints joints(n);
  for (size_t i = 0; i < n; ++i) {
    const Point prev = pts[(i + n - 1) % n], p = pts[i], next = pts[(i + 1) % n];
    const Point n0 = unit_normal(prev, p), n1 = unit_normal(p, next);
    Point l, r;
    if (miter(p, n0, n1, half, l, r))
      joints.set(i, l, r);
    else
      joints.bevel(i, p, n0, n1, half, c, tris);
  }
  for (size_t i = 0; i < n; ++i) joints.segment(i, (i + 1) % n, c, tris);
}

void DrawList::stroke_polyline(const std::vector<Point>& pts, float width, Color c) {
  const size_t n = pts.size();
  if (n < 2 || width <= 0) return;
  record(ShapeKind::kPolyline, pts, c).width = width;
  const float half = width / 2;
  auto& tris = current().triangles;
  StrokeJoints joints(n);
  for (size_t i = 0; i < n; ++i) {
    const Point p = pts[i];
    const Point n0 = i > 0 ? unit_normal(pts[i - 1], p) : unit_normal(p, pts[i + 1]);
    const Point n1 = i + 1 < n ? unit_normal(p, pts[i + 1]) : n0;
    Point l, r;
    if (i == 0 || i + 1 == n)  // butt ends
      joints.set(i, add(p, mul(n0, half)), sub(p, mul(n0, half)));
    else if (miter(p, n0, n1, half, l, r))
      joints.set(i, l, r);
    else
      joints.bevel(i, p, n0, n1, half, c, tris);
  }
  for (size_t i = 0; i + 1 < n; ++i) joints.segment(i, i + 1, c, tris);
}

void DrawList::line(Point a, Point b, float width, Color c) {
  if (width <= 0) return;
  const Point n = mul(unit_normal(a, b), width / 2);
  push_quad(current().triangles, add(a, n), add(b, n), sub(b, n), sub(a, n), c);
  record(ShapeKind::kPolyline, {a, b}, c).width = width;
}

void DrawList::fill_rect(Point top_left, Point bottom_right, Color c) {
  const Point tr{bottom_right.x, top_left.y}, bl{top_left.x, bottom_right.y};
  push_quad(current().triangles, top_left, tr, bottom_right, bl, c);
  record(ShapeKind::kPolygon, {top_left, tr, bottom_right, bl}, c);
}

void DrawList::text(TextItem item) {
  texts_.push_back(std::move(item));
  text_tags_.push_back(tag_);
}

void DrawList::push_clip(Point top_left, Point bottom_right) {
  clip_stack_.emplace_back(top_left, bottom_right);
  clip_index_stack_.push_back(static_cast<int>(clips_.size()));
  clips_.emplace_back(top_left, bottom_right);
}

void DrawList::pop_clip() {
  if (!clip_stack_.empty()) clip_stack_.pop_back();
  if (!clip_index_stack_.empty()) clip_index_stack_.pop_back();
}

void DrawList::set_tag(const std::string& tag) {
  for (size_t i = 0; i < tags_.size(); ++i)
    if (tags_[i] == tag) {
      tag_ = static_cast<int>(i);
      return;
    }
  tag_ = static_cast<int>(tags_.size());
  tags_.push_back(tag);
}

void DrawList::clear() {
  batches_.clear();
  texts_.clear();
  clip_stack_.clear();
  shapes_.clear();
  shape_points_.clear();
  clips_.clear();
  clip_index_stack_.clear();
  tags_.assign(1, std::string());
  text_tags_.clear();
  tag_ = 0;
}

}  // namespace clogbox::render

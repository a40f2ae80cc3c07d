// Regular polygons sized by criterion against the disk of diameter 1 (docs/physics.md, "Grains"):
// equal area (the paper's), equal circumdiameter or equal perimeter.
#include "shapes/regular_polygon.h"

#include <cmath>
#include <stdexcept>

namespace clogbox {

namespace {

constexpr double kPi = 3.14159265358979323846;

// R_n such that the n-gon matches the unit disk by `criterion`.
double circumradius_for(int n, SizeCriterion criterion) {
  switch (criterion) {
    case SizeCriterion::kArea:  // (n/2) R^2 sin(2 pi/n) = pi/4
      return std::sqrt(2 * (kPi / 4) / (n * std::sin(2 * kPi / n)));
    case SizeCriterion::kCircumdiameter:  // 2 R = 1
      return 0.5;
    case SizeCriterion::kPerimeter:  // 2 n R sin(pi/n) = pi
      return kPi / (2 * n * std::sin(kPi / n));
  }
  return 0.5;
}

GrainGeometry polygon_geometry(Shape id, int n, SizeCriterion criterion) {
  GrainGeometry g;
  g.shape = id;
  g.round = false;
  const double r = circumradius_for(n, criterion);
  g.circumradius = r;
  g.inradius = r * std::cos(kPi / n);
  // The narrowest caliper width: vertex to opposite side when n is odd, side to side when even.
  g.min_width = n % 2 == 1 ? g.inradius + g.circumradius : 2 * g.inradius;
  g.area = 0.5 * n * r * r * std::sin(2 * kPi / n);
  g.perimeter = 2 * n * r * std::sin(kPi / n);
  for (int i = 0; i < n; ++i) {  // counter-clockwise, one vertex on the +x axis
    const double a = 2 * kPi * i / n;
    g.local_vertices.push_back({r * std::cos(a), r * std::sin(a)});
  }
  return g;
}

class RegularPolygon final : public GrainShape {
 public:
  RegularPolygon(Shape id, int n, SizeCriterion criterion, float skin)
      : GrainShape(polygon_geometry(id, n, criterion)) {
    b2Vec2 v[b2_maxPolygonVertices];
    for (int i = 0; i < n; ++i)
      v[i].Set(static_cast<float>(geometry().local_vertices[i].x),
               static_cast<float>(geometry().local_vertices[i].y));
    polygon_.Set(v, n);
    polygon_.m_radius = skin;  // Box2D's own: 0.01 (stock)
    set_box2d_shapes({&polygon_});
  }
  double skin() const override { return polygon_.m_radius; }

  bool overlaps(const Placement& p, const Placement& q) const override {
    const double dx = p.x - q.x, dy = p.y - q.y, r_in = geometry().inradius;
    if (dx * dx + dy * dy < 4 * r_in * r_in) return true;  // inscribed circles overlap: certainly
    return GrainShape::overlaps(p, q);
  }

 private:
  b2PolygonShape polygon_;
};

}  // namespace

std::unique_ptr<GrainShape> make_regular_polygon(Shape id, int vertices, SizeCriterion criterion,
                                                 float skin) {
  if (vertices < 3 || vertices > b2_maxPolygonVertices)
    throw std::invalid_argument("a regular polygon of " + std::to_string(vertices) +
                                " vertices; allowed: 3 to " +
                                std::to_string(b2_maxPolygonVertices));
  return std::make_unique<RegularPolygon>(id, vertices, criterion, skin);
}

}  // namespace clogbox

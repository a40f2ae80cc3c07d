// Equal-area (and equal circumdiameter / perimeter) grains: docs/physics.md, "Grains".
#include <gtest/gtest.h>

#include <cmath>

#include "clogbox/geometry.h"

using namespace clogbox;

namespace {
constexpr double kPi = 3.14159265358979323846;

// Shoelace area and edge-length perimeter of the generated vertices: checks the vertices
// themselves, not the formulas that made them.
double polygon_area(const GrainGeometry& g) {
  double a = 0;
  const auto& v = g.local_vertices;
  for (size_t i = 0; i < v.size(); ++i) {
    const Vec2 p = v[i], q = v[(i + 1) % v.size()];
    a += p.x * q.y - q.x * p.y;
  }
  return a / 2;
}
double polygon_perimeter(const GrainGeometry& g) {
  double p = 0;
  const auto& v = g.local_vertices;
  for (size_t i = 0; i < v.size(); ++i) {
    const Vec2 a = v[i], b = v[(i + 1) % v.size()];
    p += std::hypot(a.x - b.x, a.y - b.y);
  }
  return p;
}
double max_vertex_distance(const GrainGeometry& g) {
  double m = 0;
  for (const Vec2& v : g.local_vertices) m = std::max(m, std::hypot(v.x, v.y));
  return m;
}
}  // namespace

TEST(Geometry, DiskIsTheUnit) {
  const GrainGeometry d = make_grain_geometry(Shape::kDisk, SizeCriterion::kArea);
  EXPECT_TRUE(d.round);
  EXPECT_TRUE(d.local_vertices.empty());
  EXPECT_DOUBLE_EQ(d.min_width, 1.0);
  EXPECT_DOUBLE_EQ(d.circumradius, 0.5);
  EXPECT_NEAR(d.area, kPi / 4, 1e-12);
}

TEST(Geometry, EveryPolygonHasTheDisksAreaByDefault) {
  for (Shape s : all_shapes()) {
    if (s == Shape::kDisk) continue;
    const GrainGeometry g = make_grain_geometry(s, SizeCriterion::kArea);
    EXPECT_FALSE(g.round);
    ASSERT_EQ(int(g.local_vertices.size()), static_cast<int>(s)) << shape_name(s);  // id = n
    EXPECT_NEAR(polygon_area(g), kPi / 4, 1e-6) << shape_name(s);
    EXPECT_NEAR(g.area, kPi / 4, 1e-6) << shape_name(s);
    EXPECT_GT(polygon_area(g), 0) << "vertices must be counter-clockwise for Box2D";
  }
}

TEST(Geometry, CircumdiameterCriterionMatchesTheDisksDiameter) {
  for (Shape s : all_shapes()) {
    if (s == Shape::kDisk) continue;
    const GrainGeometry g = make_grain_geometry(s, SizeCriterion::kCircumdiameter);
    EXPECT_NEAR(2 * max_vertex_distance(g), 1.0, 1e-6) << shape_name(s);
  }
}

TEST(Geometry, PerimeterCriterionMatchesTheDisksPerimeter) {
  for (Shape s : all_shapes()) {
    if (s == Shape::kDisk) continue;
    const GrainGeometry g = make_grain_geometry(s, SizeCriterion::kPerimeter);
    EXPECT_NEAR(polygon_perimeter(g), kPi, 1e-6) << shape_name(s);
  }
}

TEST(Geometry, KnownTriangleSize) {
  // Equal-area triangle: R_3 = sqrt(2A / (3 sin 120deg)) = 0.7776 d (the README's physics section
  // formula).
  const GrainGeometry g = make_grain_geometry(Shape::kTriangle, SizeCriterion::kArea);
  EXPECT_NEAR(g.circumradius, std::sqrt(2 * (kPi / 4) / (3 * std::sin(2 * kPi / 3))), 1e-12);
  EXPECT_NEAR(g.circumradius, 0.7776, 1e-4);
  EXPECT_NEAR(g.inradius, g.circumradius / 2, 1e-12);
}

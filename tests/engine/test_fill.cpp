// The random fill: exact shapes, no overlaps, inside the box, walls extended when needed.
#include <box2d/box2d.h>
#include <gtest/gtest.h>

#include "fill.h"
#include "silo_world.h"
#include "test_helpers.h"

using namespace clogbox;

namespace {
FillResult fill_for(const Config& c, uint64_t seed) {
  SiloWorld silo(c, c.height);
  return random_fill(c, silo.grain_shape(), seed);
}
}  // namespace

TEST(Fill, PlacesEveryGrainWithoutOverlapInsideTheBox) {
  for (Shape s : {Shape::kDisk, Shape::kTriangle, Shape::kSquare, Shape::kHeptagon}) {
    Config c = small_silo(s, 3);
    SiloWorld silo(c, c.height);
    const FillResult f = random_fill(c, silo.grain_shape(), 11);
    ASSERT_EQ(int(f.grains.size()), c.grains) << shape_name(s);
    const double R = silo.geometry().circumradius;
    ASSERT_EQ(silo.grain_shape().box2d_shapes().size(), 1u);  // the built-in shapes are one fixture
    const b2Shape* grain = silo.grain_shape().box2d_shapes().front();
    for (size_t i = 0; i < f.grains.size(); ++i) {
      b2Transform a;
      a.Set(b2Vec2(f.grains[i].x, f.grains[i].y), f.grains[i].angle);
      EXPECT_GT(f.grains[i].x, 0);
      EXPECT_LT(f.grains[i].x, c.width);
      EXPECT_GT(f.grains[i].y, 0);
      for (size_t j = i + 1; j < f.grains.size(); ++j) {
        const double dx = f.grains[i].x - f.grains[j].x, dy = f.grains[i].y - f.grains[j].y;
        if (dx * dx + dy * dy > 4 * R * R + 1) continue;
        b2Transform b;
        b.Set(b2Vec2(f.grains[j].x, f.grains[j].y), f.grains[j].angle);
        ASSERT_FALSE(b2TestOverlap(grain, 0, grain, 0, a, b))
            << shape_name(s) << " grains " << i << " and " << j << " overlap";
      }
    }
    // And clear of the walls: no grain overlaps the wall or base segments.
    b2EdgeShape left, right, base;
    left.SetTwoSided({0, 0}, {0, float(f.wall_top)});
    right.SetTwoSided({float(c.width), 0}, {float(c.width), float(f.wall_top)});
    base.SetTwoSided({0, 0}, {float(c.width), 0});
    b2Transform id;
    id.SetIdentity();
    for (const Placement& p : f.grains) {
      b2Transform a;
      a.Set(b2Vec2(p.x, p.y), p.angle);
      for (const b2EdgeShape* e : {&left, &right, &base})
        EXPECT_FALSE(b2TestOverlap(grain, 0, e, 0, a, id)) << shape_name(s);
    }
  }
}

TEST(Fill, GoesAboveTheBoxWhenItIsFullAndRecordsTheHeight) {
  Config c = small_silo(Shape::kTriangle, 3);
  c.height = 8;  // 150 triangles cannot fit in 10 x 8 d
  const FillResult f = fill_for(c, 3);
  EXPECT_EQ(int(f.grains.size()), c.grains);
  EXPECT_GT(f.fill_height, c.height);
  EXPECT_GE(f.wall_top, f.fill_height);
  for (const Placement& p : f.grains) EXPECT_LT(p.y, f.wall_top);
}

TEST(Fill, PapersSiloFillsCompactly) {
  for (Shape s : {Shape::kDisk, Shape::kTriangle, Shape::kSquare}) {
    Config c;  // 20 x 180 d, 2000 grains
    c.shape = s;
    const FillResult f = fill_for(c, 1);
    EXPECT_EQ(int(f.grains.size()), 2000);
    // Exact overlap tests pack far more than circumscribed disks would (about 980 triangles in
    // the box, the README's physics section): the column above the box stays short.
    EXPECT_LE(f.fill_height, 1.25 * c.height) << shape_name(s);
    int in_box = 0;
    for (const Placement& p : f.grains) in_box += p.y < c.height;
    EXPECT_GT(in_box, s == Shape::kTriangle ? 1500 : 1700) << shape_name(s);
  }
}

TEST(Fill, SameSeedSamePlacementOtherSeedOther) {
  const Config c = small_silo(Shape::kSquare, 3);
  const FillResult a = fill_for(c, 5), b = fill_for(c, 5), d = fill_for(c, 6);
  ASSERT_EQ(a.grains.size(), b.grains.size());
  for (size_t i = 0; i < a.grains.size(); ++i) {
    EXPECT_EQ(a.grains[i].x, b.grains[i].x);
    EXPECT_EQ(a.grains[i].angle, b.grains[i].angle);
  }
  EXPECT_NE(a.grains[0].x, d.grains[0].x);
}

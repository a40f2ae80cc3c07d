// Diagnostics on hand-built scenes: side-to-side against vertex-to-side arch contacts, the bond
// order of a perfect lattice and of random bonds, what is awake when a window closes.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "diagnostics.h"
#include "test_helpers.h"

using namespace clogbox;

namespace {

constexpr double kPi = 3.14159265358979323846;

// Two squares of the area-equal size, one resting on the other; the upper one turned by `angle`.
// A few steps let Box2D build their contact manifold.
double side_share_of_stack(float angle) {
  Config c = small_silo(Shape::kSquare, 3);
  SiloWorld silo(c, c.height);
  const double half = silo.geometry().inradius;  // half the side
  silo.add_grain(0, 5.0f, float(half) + 0.01f, 0.0f);
  // Face on face: the centre one side above; vertex down: the half-diagonal above the face.
  const double lift = angle == 0.0f ? 2 * half : half + half * std::sqrt(2.0);
  silo.add_grain(1, 5.0f, float(half + lift) + 0.02f, angle);
  for (int i = 0; i < 3; ++i) silo.step();
  return arch_side_share(silo, {0, 1});
}

}  // namespace

TEST(Diagnostics, TwoSquaresFaceToFaceAreOneSideToSideContact) {
  EXPECT_DOUBLE_EQ(side_share_of_stack(0.0f), 1.0);
}

TEST(Diagnostics, AVertexOnAFaceIsNotSideToSide) {
  EXPECT_DOUBLE_EQ(side_share_of_stack(float(kPi / 4)), 0.0);
}

TEST(Diagnostics, DisksNeverTouchSideToSide) {
  Config c = small_silo(Shape::kDisk, 3);
  SiloWorld silo(c, c.height);
  silo.add_grain(0, 5.0f, 0.51f, 0.0f);
  silo.add_grain(1, 5.0f, 1.52f, 0.0f);
  for (int i = 0; i < 3; ++i) silo.step();
  EXPECT_DOUBLE_EQ(arch_side_share(silo, {0, 1}), 0.0);
}

TEST(Diagnostics, PerfectTriangularLatticeHasBondOrderOne) {
  for (double rotation : {0.0, 0.3, kPi / 2}) {
    std::vector<Bond> bonds;
    const double c = std::cos(rotation), s = std::sin(rotation);
    for (int i = 0; i < 12; ++i)
      for (int j = 0; j < 30; ++j) {
        const double x = i + 0.5 * (j % 2), y = j * std::sqrt(3.0) / 2;
        for (double a : {0.0, kPi / 3, 2 * kPi / 3}) {
          const double bx = x + std::cos(a), by = y + std::sin(a);
          auto turn = [&](double px, double py) {
            return Vec2{10 + c * (px - 6) - s * (py - 12), 14 + s * (px - 6) + c * (py - 12)};
          };
          bonds.push_back({turn(x, y), turn(bx, by)});
        }
      }
    EXPECT_NEAR(bond_order(bonds, 20, 40), 1.0, 1e-9) << rotation;
  }
}

TEST(Diagnostics, BondsAtRandomAnglesHaveOrderNearZero) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(0, 1);
  std::vector<Bond> bonds;
  for (int k = 0; k < 4000; ++k) {
    const double x = 3 + 14 * u(rng), y = 3 + 30 * u(rng), a = 2 * kPi * u(rng);
    bonds.push_back({{x, y}, {x + std::cos(a), y + std::sin(a)}});
  }
  EXPECT_LT(bond_order(bonds, 20, 40), 0.06);  // ~ 1/sqrt(4000) = 0.016 expected
}

TEST(Diagnostics, BondOrderCountsOnlyTheBulk) {
  // Bonds near a wall or above the surface are left out: none in the bulk gives 0.
  std::vector<Bond> bonds = {{{0.5, 10}, {1.5, 10}}, {{10, 39}, {11, 39}}};
  EXPECT_EQ(bond_order(bonds, 20, 40), 0.0);
}

TEST(Diagnostics, AwakeSummaryCountsAwakeGrainsAndWhere) {
  Config c = small_silo(Shape::kDisk, 3);
  SiloWorld silo(c, c.height);
  std::vector<b2Body*> bodies = {silo.add_grain(0, 5, 4, 0), silo.add_grain(1, 5, 8, 0),
                                 silo.add_grain(2, 2, 10, 0)};
  std::vector<char> passed = {0, 0, 1};  // the third has passed: not counted
  bodies[1]->SetAwake(false);
  const AwakeSummary s = awake_summary(silo, bodies, passed);
  EXPECT_EQ(s.grains, 1);
  EXPECT_NEAR(s.height, 4, 1e-6);
  EXPECT_NEAR(s.distance, 4, 1e-6);  // straight above the aperture's centre (x = 5)
}

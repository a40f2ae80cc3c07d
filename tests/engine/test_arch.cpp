// The arch algorithm on hand-built contact graphs (docs/physics.md, "The arch").
#include <gtest/gtest.h>

#include "arch.h"

using namespace clogbox;

namespace {
ContactGraph graph(std::vector<std::pair<double, double>> xy) {
  ContactGraph g;
  for (auto [x, y] : xy) {
    g.x.push_back(x);
    g.y.push_back(y);
  }
  g.neighbours.assign(xy.size(), {});
  g.touches_base_left.assign(xy.size(), false);
  g.touches_base_right.assign(xy.size(), false);
  return g;
}
void bond(ContactGraph& g, int a, int b) {
  g.neighbours[a].push_back(b);
  g.neighbours[b].push_back(a);
}
}  // namespace

TEST(Arch, ShortestPathFromLeftBaseToRightBase) {
  // 0 and 4 rest on the base either side of an aperture centred at x = 5; a three-grain arch
  // 1-2-3 joins them. A longer detour 0-5-6-7-4 exists too.
  ContactGraph g =
      graph({{3, 0.5}, {4, 1.2}, {5, 1.5}, {6, 1.2}, {7, 0.5}, {3.5, 2.5}, {5, 3.0}, {6.5, 2.5}});
  g.touches_base_left[0] = true;
  g.touches_base_right[4] = true;
  bond(g, 0, 1);
  bond(g, 1, 2);
  bond(g, 2, 3);
  bond(g, 3, 4);
  bond(g, 0, 5);
  bond(g, 5, 6);
  bond(g, 6, 7);
  bond(g, 7, 4);
  bond(g, 1, 5);
  const Arch a = find_arch(g, 5.0);
  EXPECT_EQ(a.path, (std::vector<int>{0, 1, 2, 3, 4}));
  EXPECT_EQ(a.grains, (std::vector<int>{0, 1, 2, 3, 4}));
  EXPECT_DOUBLE_EQ(a.span, 4.0);
  EXPECT_NEAR(a.height, (0.5 + 1.2 + 1.5 + 1.2 + 0.5) / 5, 1e-12);
}

TEST(Arch, AmongEquallyShortPathsTheLowestWins) {
  // Two four-grain paths from 0 to 3: through 1 (high) or through 2 (low).
  ContactGraph g = graph({{3, 0.5}, {5, 3.0}, {5, 1.0}, {7, 0.5}});
  g.touches_base_left[0] = true;
  g.touches_base_right[3] = true;
  bond(g, 0, 1);
  bond(g, 1, 3);
  bond(g, 0, 2);
  bond(g, 2, 3);
  EXPECT_EQ(find_arch(g, 5.0).path, (std::vector<int>{0, 2, 3}));
}

TEST(Arch, TrimmedWhereThePathTurnsBack) {
  // The path climbs past the right end then comes back left to reach the right base: the arch
  // proper stops before the grain that lies left of its predecessor.
  ContactGraph g = graph({{3, 0.5}, {4.5, 1.0}, {6, 1.5}, {7.5, 1.5}, {7.0, 0.5}});
  g.touches_base_left[0] = true;
  g.touches_base_right[4] = true;
  bond(g, 0, 1);
  bond(g, 1, 2);
  bond(g, 2, 3);
  bond(g, 3, 4);
  const Arch a = find_arch(g, 5.0);
  EXPECT_EQ(a.path, (std::vector<int>{0, 1, 2, 3, 4}));
  EXPECT_EQ(a.grains, (std::vector<int>{0, 1, 2, 3}));
}

TEST(Arch, NoPathNoArch) {
  ContactGraph g = graph({{3, 0.5}, {7, 0.5}});
  g.touches_base_left[0] = true;
  g.touches_base_right[1] = true;
  const Arch a = find_arch(g, 5.0);
  EXPECT_TRUE(a.path.empty());
  EXPECT_TRUE(a.grains.empty());
}

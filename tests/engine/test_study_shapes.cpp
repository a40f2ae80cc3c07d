// The difference of two independent proportions (Newcombe's interval) and the shapes of a study
// sweep compared with it, on hand-made inputs.
#include <gtest/gtest.h>

#include <sstream>
#include <string>
#include <vector>

#include "clogbox/statistics.h"
#include "clogbox/study_shapes.h"

using namespace clogbox;

namespace {

// Newcombe's own worked examples (Stat. Med. 17 (1998) 873-890, Table II, method 10), to the
// four decimals he gives.
TEST(ProportionDifference, NewcombesHybridScoreIntervalMatchesHisExamples) {
  struct Case {
    int64_t k1, n1, k2, n2;
    double low, high;
  };
  const Case cases[] = {
      {56, 70, 48, 80, 0.0524, 0.3339},
      {9, 10, 3, 10, 0.1705, 0.8090},
      {6, 7, 2, 7, 0.0582, 0.8062},
      {5, 56, 0, 29, -0.0381, 0.1926},
  };
  for (const Case& c : cases) {
    const ProportionDifference d =
        newcombe_difference(wilson_interval(c.k1, c.n1), wilson_interval(c.k2, c.n2));
    EXPECT_DOUBLE_EQ(d.value, double(c.k1) / c.n1 - double(c.k2) / c.n2);
    EXPECT_NEAR(d.low, c.low, 5e-5) << c.k1 << "/" << c.n1 << " - " << c.k2 << "/" << c.n2;
    EXPECT_NEAR(d.high, c.high, 5e-5) << c.k1 << "/" << c.n1 << " - " << c.k2 << "/" << c.n2;
  }
}

TEST(ProportionDifference, IsAntisymmetricAndKnowsNothingWithoutTrials) {
  const Proportion a = wilson_interval(31, 48), b = wilson_interval(44, 48);
  const ProportionDifference ab = newcombe_difference(a, b), ba = newcombe_difference(b, a);
  EXPECT_DOUBLE_EQ(ab.value, -ba.value);
  EXPECT_DOUBLE_EQ(ab.low, -ba.high);
  EXPECT_DOUBLE_EQ(ab.high, -ba.low);
  const ProportionDifference none = newcombe_difference(a, Proportion{});
  EXPECT_EQ(none.value, 0);
  EXPECT_EQ(none.low, -1);
  EXPECT_EQ(none.high, 1);
}

TEST(ProportionDifference, ResolvesWhatTwoOverlappingIntervalsDoNot) {
  // 31/48 against 40/48: the Wilson intervals overlap, the difference's interval excludes 0.
  const Proportion a = wilson_interval(31, 48), b = wilson_interval(40, 48);
  ASSERT_GT(a.high, b.low);
  EXPECT_LT(newcombe_difference(a, b).high, 0);
}

GroupStatistics group(Shape shape, double aperture, int64_t jammed_15, int64_t runs) {
  GroupStatistics g;
  g.shape = shape;
  g.aperture = aperture;
  g.avalanches = runs;
  g.summary.jamming[15] = wilson_interval(jammed_15, runs);
  g.summary.jamming[50] = wilson_interval(runs, runs);
  return g;
}

TEST(StudyShapes, PairsTheShapesAtEachApertureTheyShare) {
  // Disks at 3.5 and 4.5, heptagons at 3.5 only, squares at 4.5 with no avalanche yet.
  const std::vector<GroupStatistics> groups = {
      group(Shape::kDisk, 3.5, 31, 48), group(Shape::kDisk, 4.5, 6, 48),
      group(Shape::kHeptagon, 3.5, 44, 48), group(Shape::kSquare, 4.5, 0, 0)};
  const auto d = study_shape_differences("default", "small", groups, {15, 50});
  ASSERT_EQ(d.size(), 2u);  // disk - heptagon at 3.5, at both N; nothing at 4.5
  for (const auto& x : d) {
    EXPECT_EQ(x.arm, "default");
    EXPECT_EQ(x.sweep, "small");
    EXPECT_EQ(x.aperture, 3.5);
    EXPECT_EQ(x.first, Shape::kDisk);
    EXPECT_EQ(x.second, Shape::kHeptagon);
  }
  EXPECT_EQ(d[0].n, 15);
  EXPECT_EQ(d[1].n, 50);
  EXPECT_DOUBLE_EQ(d[0].difference.value, 31.0 / 48 - 44.0 / 48);
  EXPECT_LT(d[0].difference.high, 0);   // disks jam less here, resolved
  EXPECT_EQ(d[1].difference.value, 0);  // both 48 of 48 at N = 50
  const std::string csv = study_shapes_csv(d);
  EXPECT_EQ(csv.substr(0, csv.find('\n')),
            "arm,sweep,aperture,N,first_shape,first_runs,first_J,second_shape,second_runs,"
            "second_J,difference,low,high");
  EXPECT_NE(csv.find("\ndefault,small,3.5,15,disk,48,"), std::string::npos) << csv;
  // A title, a header, then one line per difference: only the N = 15 one is apart.
  std::vector<std::string> lines;
  std::istringstream table(study_shapes_table(d));
  for (std::string line; std::getline(table, line);) lines.push_back(line);
  ASSERT_EQ(lines.size(), 4u);
  EXPECT_NE(lines[2].find("  apart"), std::string::npos) << lines[2];
  EXPECT_EQ(lines[3].find("apart"), std::string::npos) << lines[3];
}

}  // namespace

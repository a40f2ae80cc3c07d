// `validate`'s verdicts on made-up journals: the numbers decide holds / fails / not resolved.
#include <gtest/gtest.h>

#include <cstdio>

#include "clogbox/claims.h"
#include "clogbox/journal.h"

using namespace clogbox;

namespace {

// `clogs_small` of `runs` avalanches end below 15 grains (s = 3), the others pass 100.
void add(std::vector<JournalRecord>& out, Shape shape, double d, int runs, int clogs_small) {
  for (int i = 0; i < runs; ++i) {
    JournalRecord r;
    r.shape = shape;
    r.aperture = d;
    r.run = i;
    r.outcome = Outcome::kClogged;
    r.s = i < clogs_small ? 3 : 100;
    r.arch_size = 5;
    out.push_back(r);
  }
}

const Claim& find(const std::vector<Claim>& claims, const std::string& id) {
  for (const auto& c : claims)
    if (c.id == id) return c;
  throw std::runtime_error("no claim " + id);
}

// J_15 per shape at D = 3.5 as fractions of 200 runs.
std::vector<Claim> claims_for(const std::vector<std::pair<Shape, int>>& small_of_200,
                              VerdictRule rule = VerdictRule::kIntervals) {
  std::vector<JournalRecord> records;
  for (const auto& [shape, k] : small_of_200) add(records, shape, 3.5, 200, k);
  return evaluate_paper_claims(journal_statistics(records, {15, 50}), rule);
}

}  // namespace

TEST(Claims, CompareLessByIntervals) {
  const Proportion low{10, 100, 0.1, 0.05, 0.17}, high{80, 100, 0.8, 0.71, 0.87},
      mid{15, 100, 0.15, 0.09, 0.23};
  EXPECT_EQ(compare_less(low, high), Verdict::kHolds);
  EXPECT_EQ(compare_less(high, low), Verdict::kFails);
  EXPECT_EQ(compare_less(low, mid), Verdict::kNotResolved);            // overlapping intervals
  EXPECT_EQ(compare_less(Proportion{}, high), Verdict::kNotResolved);  // no data
}

TEST(Claims, CompareLessByTheDifference) {
  // 97 of 200 against 120 of 200 (heptagons' and hexagons' J_50 at D = 6 in the paper's silo):
  // the Wilson intervals [0.417, 0.554] and [0.531, 0.665] overlap, but the difference,
  // -0.115 [-0.210, -0.017], excludes 0.
  const Proportion a = wilson_interval(97, 200), b = wilson_interval(120, 200);
  ASSERT_LT(b.low, a.high);
  EXPECT_EQ(compare_less(a, b), Verdict::kNotResolved);
  EXPECT_EQ(compare_less(a, b, VerdictRule::kDifference), Verdict::kHolds);
  EXPECT_EQ(compare_less(b, a, VerdictRule::kDifference), Verdict::kFails);
  // 0.5 against 0.6 at 40 each: the difference interval straddles 0 as well.
  EXPECT_EQ(
      compare_less(wilson_interval(20, 40), wilson_interval(24, 40), VerdictRule::kDifference),
      Verdict::kNotResolved);
  EXPECT_EQ(compare_less(Proportion{}, b, VerdictRule::kDifference), Verdict::kNotResolved);
  EXPECT_EQ(compare_less(a, Proportion{}, VerdictRule::kDifference), Verdict::kNotResolved);
}

TEST(Claims, TheDifferenceRuleResolvesWhatTheIntervalsLeaveOpen) {
  // Squares 0.95, hexagons and pentagons 0.875: the Wilson intervals ([0.910, 0.973] and
  // [0.822, 0.913]) touch, the difference (about -0.075 [-0.135, -0.016]) does not.
  const std::vector<std::pair<Shape, int>> numbers = {
      {Shape::kSquare, 190},   {Shape::kHexagon, 175}, {Shape::kPentagon, 175},
      {Shape::kTriangle, 110}, {Shape::kDisk, 60},     {Shape::kHeptagon, 20}};
  const auto by_intervals = claims_for(numbers);
  const auto by_difference = claims_for(numbers, VerdictRule::kDifference);
  EXPECT_EQ(find(by_intervals, "j15-ordering").verdict, Verdict::kNotResolved)
      << format_claims(by_intervals);
  EXPECT_EQ(find(by_difference, "j15-ordering").verdict, Verdict::kHolds)
      << format_claims(by_difference, VerdictRule::kDifference);
  for (const Comparison& c : find(by_difference, "j15-ordering").comparisons) {
    const ProportionDifference d = newcombe_difference(c.a, c.b);
    EXPECT_DOUBLE_EQ(c.difference.value, d.value);
    EXPECT_DOUBLE_EQ(c.difference.low, d.low);
    EXPECT_DOUBLE_EQ(c.difference.high, d.high);
    EXPECT_LT(c.difference.high, 0) << shape_name(c.less) << " < " << shape_name(c.more);
  }
  // Only the difference rule prints the differences: hexagons' J_15 less squares'.
  const std::string shown = format_claims(by_difference, VerdictRule::kDifference);
  const Comparison& hs = find(by_difference, "j15-ordering").comparisons.front();
  ASSERT_EQ(hs.less, Shape::kHexagon);
  char expected[64];
  std::snprintf(expected, sizeof expected, "%+.3f [%+.3f,%+.3f]  holds", hs.difference.value,
                hs.difference.low, hs.difference.high);
  EXPECT_NE(shown.find(expected), std::string::npos) << shown;
  EXPECT_EQ(format_claims(by_intervals).find(expected), std::string::npos);
  EXPECT_NE(verdict_rule_heading(VerdictRule::kDifference).find("Newcombe"), std::string::npos);
  EXPECT_NE(verdict_rule_heading(VerdictRule::kIntervals).find("Wilson"), std::string::npos);
}

TEST(Claims, ThePapersOrderingHoldsOnThePapersNumbers) {
  // Squares 0.95, hexagons and pentagons 0.80 (a tie), triangles 0.55, disks 0.30,
  // heptagons 0.10: every claim holds.
  const auto claims = claims_for({{Shape::kSquare, 190},
                                  {Shape::kHexagon, 160},
                                  {Shape::kPentagon, 160},
                                  {Shape::kTriangle, 110},
                                  {Shape::kDisk, 60},
                                  {Shape::kHeptagon, 20}});
  for (const auto& c : claims) EXPECT_EQ(c.verdict, Verdict::kHolds) << format_claims(claims);
}

TEST(Claims, HeptagonsJammingLikePolygonsFailTheirClaims) {
  // What clogbox measures: heptagons as prone as squares, far above disks.
  const auto claims = claims_for({{Shape::kSquare, 190},
                                  {Shape::kHexagon, 160},
                                  {Shape::kPentagon, 160},
                                  {Shape::kTriangle, 110},
                                  {Shape::kDisk, 60},
                                  {Shape::kHeptagon, 190}});
  EXPECT_EQ(find(claims, "heptagons-vs-disks").verdict, Verdict::kFails);
  EXPECT_EQ(find(claims, "j15-ordering").verdict, Verdict::kFails);
  EXPECT_EQ(find(claims, "disks-vs-polygons").verdict, Verdict::kHolds);
  EXPECT_EQ(find(claims, "triangles-vs-polygons").verdict, Verdict::kHolds);
}

TEST(Claims, TrianglesMustJamLessThanSquaresPentagonsAndHexagons) {
  // Triangles well below squares and hexagons but above pentagons: the triangle claim fails on
  // the pentagons alone, and it compares with each of the three at both N.
  const auto claims = claims_for({{Shape::kSquare, 190},
                                  {Shape::kHexagon, 160},
                                  {Shape::kPentagon, 60},
                                  {Shape::kTriangle, 110},
                                  {Shape::kDisk, 20},
                                  {Shape::kHeptagon, 10}});
  const Claim& t = find(claims, "triangles-vs-polygons");
  EXPECT_EQ(t.verdict, Verdict::kFails) << format_claims(claims);
  ASSERT_EQ(t.comparisons.size(), 3u * 2u);  // one D, N = 15 and 50, three polygons
  for (const Comparison& c : t.comparisons) {
    EXPECT_EQ(c.less, Shape::kTriangle);
    // Every avalanche is 3 or 100 grains, so J_50 is J_15 here.
    const Verdict expected = c.more == Shape::kPentagon ? Verdict::kFails : Verdict::kHolds;
    EXPECT_EQ(c.verdict, expected) << shape_name(c.more) << " N = " << c.n;
  }
}

TEST(Claims, SmallSamplesAreNotResolved) {
  std::vector<JournalRecord> records;
  for (Shape s : {Shape::kDisk, Shape::kTriangle, Shape::kSquare, Shape::kPentagon, Shape::kHexagon,
                  Shape::kHeptagon})
    add(records, s, 3.5, 4, s == Shape::kDisk ? 1 : 3);
  const auto claims = evaluate_paper_claims(journal_statistics(records, {15, 50}));
  for (const auto& c : claims) EXPECT_EQ(c.verdict, Verdict::kNotResolved) << c.id;
  const std::string text = format_claims(claims);
  EXPECT_NE(text.find("not resolved at this sample size"), std::string::npos);
  EXPECT_NE(text.find("disks-vs-polygons"), std::string::npos);
}

TEST(Claims, MissingShapesAreNotResolvedNeverHeld) {
  std::vector<JournalRecord> records;
  add(records, Shape::kDisk, 3.5, 200, 10);
  const auto claims = evaluate_paper_claims(journal_statistics(records, {15, 50}));
  for (const auto& c : claims) EXPECT_EQ(c.verdict, Verdict::kNotResolved) << c.id;
}

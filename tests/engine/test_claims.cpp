// `validate`'s verdicts on made-up journals: the numbers decide holds / fails / not resolved.
#include <gtest/gtest.h>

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
std::vector<Claim> claims_for(const std::vector<std::pair<Shape, int>>& small_of_200) {
  std::vector<JournalRecord> records;
  for (const auto& [shape, k] : small_of_200) add(records, shape, 3.5, 200, k);
  return evaluate_paper_claims(journal_statistics(records, {15, 50}));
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

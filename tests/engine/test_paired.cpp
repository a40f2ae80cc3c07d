// Two arms read pair by pair: McNemar's exact test and the paired shift of J_N on made-up runs
// whose numbers are worked out by hand.
#include <gtest/gtest.h>

#include <cmath>

#include "clogbox/paired.h"

using namespace clogbox;

namespace {

JournalRecord run(int64_t k, Outcome outcome, int s, int avalanche = 0, bool first = true) {
  JournalRecord r;
  r.shape = Shape::kHeptagon;
  r.aperture = 4.5;
  r.run = k;
  r.avalanche = avalanche;
  r.first_of_fill = first;
  r.outcome = outcome;
  r.s = s;
  return r;
}

}  // namespace

TEST(Paired, McNemarExactPValues) {
  EXPECT_DOUBLE_EQ(mcnemar_exact_p(0, 0), 1.0);
  EXPECT_NEAR(mcnemar_exact_p(9, 0), 2.0 / 512, 1e-12);         // 2 x 2^-9
  EXPECT_NEAR(mcnemar_exact_p(0, 9), 2.0 / 512, 1e-12);         // symmetric
  EXPECT_NEAR(mcnemar_exact_p(2, 0), 0.5, 1e-12);               // 2 x 2^-2
  EXPECT_NEAR(mcnemar_exact_p(11, 2), 2.0 * 92 / 8192, 1e-12);  // (1 + 13 + 78) / 2^13
  EXPECT_DOUBLE_EQ(mcnemar_exact_p(5, 5), 1.0);                 // capped at 1
  EXPECT_NEAR(mcnemar_exact_p(300, 250), 0.0366, 0.002);        // large n: no overflow
}

TEST(Paired, ShiftOfJNOverTheSharedRuns) {
  const Outcome C = Outcome::kClogged;
  // N = 50: a clogs below it in runs 0, 1, 3; b in run 1 only. Run 4 is in a only (no pair),
  // run 5 never settled in b (not an avalanche: no pair), run 6 discharged in a (not a clog).
  const std::vector<JournalRecord> a = {run(0, C, 10),
                                        run(1, C, 10),
                                        run(2, C, 60),
                                        run(3, C, 10),
                                        run(4, C, 5),
                                        run(5, C, 3),
                                        run(6, Outcome::kDischarged, 150)};
  const std::vector<JournalRecord> b = {
      run(0, C, 60), run(1, C, 10), run(2, C, 60), run(3, C, 60), run(5, Outcome::kUnsettled, 0),
      run(6, C, 20)};
  const auto shifts = paired_shifts(a, b, {50});
  ASSERT_EQ(shifts.size(), 1u);
  const PairedShift& p = shifts[0];
  EXPECT_EQ(p.shape, Shape::kHeptagon);
  EXPECT_EQ(p.n, 50);
  EXPECT_EQ(p.pairs, 5);   // runs 0, 1, 2, 3, 6
  EXPECT_EQ(p.only_a, 2);  // runs 0 and 3
  EXPECT_EQ(p.only_b, 1);  // run 6
  EXPECT_EQ(p.both, 1);    // run 1
  EXPECT_NEAR(p.shift, 0.2, 1e-12);
  // The table (both 1, a only 2, b only 1, neither 1): marginals 3/5 and 2/5, their correlation
  // (1 x 1 - 2 x 1) / sqrt(3 x 2 x 2 x 3) = -1/6; the ends worked out from the two Wilson
  // intervals (the same as Fagerland et al.'s Newcombe_square_and_add_CI_paired_2x2 gives).
  EXPECT_NEAR(p.low, -0.364078, 1e-6);
  EXPECT_NEAR(p.high, 0.631341, 1e-6);
  EXPECT_NEAR(p.p_value, 1.0, 1e-12);  // 2 against 1: 2 x (1 + 3) / 8 capped
}

TEST(Paired, ScoreIntervalMatchesThePublishedExample) {
  // Fagerland, Lydersen and Laake, Statistical Analysis of Contingency Tables (2017), chapter 8:
  // the Newcombe square-and-add interval of p1+ - p+1 of complete response before and after
  // consolidation therapy (Cavo et al. 2012: 59, 6, 16, 80), -0.0621 (-0.1186 to -0.0046).
  const PairedInterval cavo = paired_score_interval(59, 6, 16, 80);
  EXPECT_NEAR(cavo.low, -0.1186, 5e-5);
  EXPECT_NEAR(cavo.high, -0.0046, 5e-5);
  // The chapter's other table (Bentur et al. 2009: 1, 1, 7, 12), small, whose correlation
  // counts as 0 (ad - bc = 5 is below n/2); its ends worked out by hand from the two Wilson
  // intervals.
  const PairedInterval bentur = paired_score_interval(1, 1, 7, 12);
  EXPECT_NEAR(bentur.low, -0.5069, 5e-5);
  EXPECT_NEAR(bentur.high, -0.0256, 5e-5);
  // The arms swapped: the interval mirrors.
  const PairedInterval swapped = paired_score_interval(59, 16, 6, 80);
  EXPECT_NEAR(swapped.low, -cavo.high, 1e-12);
  EXPECT_NEAR(swapped.high, -cavo.low, 1e-12);
}

TEST(Paired, ScoreIntervalHasAWidthWithoutDiscordantPairsAndStaysInRange) {
  // No pair discordant: the shift is 0 but not known to be 0. Four pairs that never clog leave it
  // within [-0.49, 0.49] (the Wilson interval of 0 of 4 is [0, 0.49]).
  const PairedInterval none = paired_score_interval(0, 0, 0, 4);
  EXPECT_NEAR(none.low, -0.489891, 1e-6);
  EXPECT_NEAR(none.high, 0.489891, 1e-6);
  // Every pair discordant one way: the shift is 1 and the interval ends there; below, the Wilson
  // intervals of 7 of 7 and 0 of 7 ([0.646, 1] and [0, 0.354]) square and add: 1 - 0.354 sqrt 2.
  const PairedInterval all = paired_score_interval(0, 7, 0, 0);
  EXPECT_DOUBLE_EQ(all.high, 1.0);
  EXPECT_NEAR(all.low, 0.498901, 1e-6);
  // Over many tables the interval holds its estimate and stays within [-1, 1].
  for (int64_t both = 0; both <= 6; ++both)
    for (int64_t a = 0; a <= 6; ++a)
      for (int64_t b = 0; b <= 6; ++b)
        for (int64_t neither = 0; neither <= 6; ++neither) {
          const int64_t n = both + a + b + neither;
          if (n == 0) continue;
          const double shift = double(a - b) / double(n);
          const PairedInterval i = paired_score_interval(both, a, b, neither);
          EXPECT_LE(i.low, shift + 1e-12) << both << " " << a << " " << b << " " << neither;
          EXPECT_GE(i.high, shift - 1e-12) << both << " " << a << " " << b << " " << neither;
          EXPECT_GE(i.low, -1 - 1e-12);
          EXPECT_LE(i.high, 1 + 1e-12);
          EXPECT_LT(i.low, i.high);
        }
  // No pairs: nothing is known.
  EXPECT_DOUBLE_EQ(paired_score_interval(0, 0, 0, 0).low, -1.0);
  EXPECT_DOUBLE_EQ(paired_score_interval(0, 0, 0, 0).high, 1.0);
}

TEST(Paired, UnclogPairsTheCountedAvalanchesOfEachFill) {
  const Outcome C = Outcome::kClogged;
  // Each fill's first avalanche is left out under unclog, as in summary.csv; the rest pair by
  // (run, avalanche).
  const std::vector<JournalRecord> a = {run(0, C, 2, 0, true), run(0, C, 5, 1, false),
                                        run(0, C, 5, 2, false)};
  const std::vector<JournalRecord> b = {run(0, C, 90, 0, true), run(0, C, 90, 1, false),
                                        run(0, C, 5, 2, false)};
  const auto shifts = paired_shifts(a, b, {15}, Protocol::kUnclog);
  ASSERT_EQ(shifts.size(), 1u);
  EXPECT_EQ(shifts[0].pairs, 2);
  EXPECT_EQ(shifts[0].only_a, 1);
  EXPECT_EQ(shifts[0].only_b, 0);
  // Without the protocol the group is recognised as unclog by its later avalanches.
  EXPECT_EQ(paired_shifts(a, b, {15})[0].pairs, 2);
}

TEST(Paired, PointsOfOneArmOnlyAreLeftOutAndTheTableNamesTheArms) {
  JournalRecord other = run(0, Outcome::kClogged, 3);
  other.shape = Shape::kDisk;
  const auto shifts = paired_shifts({run(0, Outcome::kClogged, 3)}, {other}, {15});
  EXPECT_TRUE(shifts.empty());
  const std::string table = paired_table(
      "restitution-0", "default",
      paired_shifts({run(0, Outcome::kClogged, 3)}, {run(0, Outcome::kClogged, 30)}, {15}));
  EXPECT_NE(table.find("J_N(restitution-0) - J_N(default)"), std::string::npos);
  EXPECT_NE(table.find("heptagon"), std::string::npos);
  EXPECT_NE(table.find("+1.000"), std::string::npos);
}

TEST(Paired, DifferenceOfTwoShiftsSquaresAndAddsTheirIntervals) {
  const Outcome C = Outcome::kClogged;
  // Heptagons: 2 of 4 pairs move (shift 0.5); squares: none of 4 (shift 0, yet an interval).
  std::vector<JournalRecord> a, b;
  for (int k = 0; k < 4; ++k) {
    a.push_back(run(k, C, k < 2 ? 10 : 60));
    b.push_back(run(k, C, 60));
    JournalRecord sa = run(k, C, 60), sb = run(k, C, 60);
    sa.shape = sb.shape = Shape::kSquare;
    a.push_back(sa);
    b.push_back(sb);
  }
  const auto shifts = paired_shifts(a, b, {50});
  ASSERT_EQ(shifts.size(), 2u);
  const auto differences = shift_differences(shifts);
  ASSERT_EQ(differences.size(), 1u);
  const ShiftDifference& d = differences[0];
  EXPECT_EQ(d.first.shape, Shape::kSquare);  // the points in key order: square (4) first
  EXPECT_NEAR(d.difference, -0.5, 1e-12);
  // Squares (0, 0, 0, 4): [-0.4899, 0.4899]; heptagons (0, 2, 0, 2): [-0.1021, 0.8500]. The
  // difference's ends: -0.5 - hypot(0.4899, 0.35) and -0.5 + hypot(0.4899, 0.6021).
  EXPECT_NEAR(shifts[0].low, -0.489891, 1e-6);
  EXPECT_NEAR(shifts[1].low, -0.102051, 1e-6);
  EXPECT_NEAR(shifts[1].high, 0.849961, 1e-6);
  EXPECT_NEAR(d.low, -1.102051, 1e-6);
  EXPECT_NEAR(d.high, 0.276182, 1e-6);
  // Two shifts at different N, or of one point, are not compared.
  EXPECT_TRUE(shift_differences({shifts[0], paired_shifts(a, b, {15})[1]}).empty());
  EXPECT_TRUE(shift_differences({shifts[1], shifts[1]}).empty());
  EXPECT_NE(shift_difference_table("x", "y", differences).find("square D=4.5"), std::string::npos);
}

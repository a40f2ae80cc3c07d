// Statistics on hand-made avalanche lists with known answers, and the tail fit on synthetic
// geometric data from a fixed seed.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <stdexcept>

#include "clogbox/statistics.h"

namespace clogbox {
namespace {

std::vector<AvalancheSample> uncensored(const std::vector<int>& sizes) {
  std::vector<AvalancheSample> out;
  for (int s : sizes) out.push_back({s, false});
  return out;
}

// s_min + Geometric(q): P(s) = (1 - q) q^(s - s_min), i.e. n_s ~ exp(-s / scale).
std::vector<AvalancheSample> geometric_sample(double scale, int s_min, int count, uint64_t seed,
                                              int censor_at = -1) {
  std::mt19937_64 rng(seed);
  const double q = std::exp(-1 / scale);
  std::geometric_distribution<int> geo(1 - q);  // failures before the first success
  std::vector<AvalancheSample> out;
  for (int i = 0; i < count; ++i) {
    const int s = s_min + geo(rng);
    if (censor_at >= 0 && s >= censor_at)
      out.push_back({censor_at, true});  // the silo emptied: only s >= censor_at is known
    else
      out.push_back({s, false});
  }
  return out;
}

TEST(Statistics, SizeCountsCountOnlyUncensoredByExactSize) {
  auto a = uncensored({3, 1, 3, 0, 7, 3});
  a.push_back({2000, true});
  a.push_back({3, true});
  const auto c = size_counts(a);
  const std::map<int, int64_t> expected{{0, 1}, {1, 1}, {3, 3}, {7, 1}};
  EXPECT_EQ(c, expected);
}

TEST(Statistics, SizeCountsOfEmptyListIsEmpty) { EXPECT_TRUE(size_counts({}).empty()); }

// Reference values: the Wilson score interval computed independently in python3,
//   z = statistics.NormalDist().inv_cdf(0.975); p = k/n; d = 1 + z*z/n
//   centre = (p + z*z/(2n)) / d; half = z/d * sqrt(p(1-p)/n + z*z/(4n*n))
// and, for 0/10 and 81/263, the published intervals of Newcombe, Stat. Med. 17, 857 (1998),
// Table II, method 3: 0/10 -> [0, 0.2775]; 81/263 -> [0.2553, 0.3662].
TEST(Statistics, WilsonIntervalMatchesReferenceValues) {
  const auto a = wilson_interval(0, 10);
  EXPECT_DOUBLE_EQ(a.value, 0.0);
  EXPECT_DOUBLE_EQ(a.low, 0.0);
  EXPECT_NEAR(a.high, 0.27753279986288915, 1e-12);

  const auto b = wilson_interval(5, 10);
  EXPECT_DOUBLE_EQ(b.value, 0.5);
  EXPECT_NEAR(b.low, 0.23659309051256405, 1e-12);
  EXPECT_NEAR(b.high, 0.763406909487436, 1e-12);

  const auto c = wilson_interval(81, 263);
  EXPECT_NEAR(c.value, 81.0 / 263.0, 1e-15);
  EXPECT_NEAR(c.low, 0.2552885198782743, 1e-12);
  EXPECT_NEAR(c.high, 0.3662095769828001, 1e-12);
  EXPECT_NEAR(c.low, 0.2553, 5e-5);  // Newcombe's rounding
  EXPECT_NEAR(c.high, 0.3662, 5e-5);

  const auto d = wilson_interval(10, 10);
  EXPECT_NEAR(d.low, 0.7224672001371109, 1e-12);
  EXPECT_DOUBLE_EQ(d.high, 1.0);

  const auto e = wilson_interval(1, 1500);
  EXPECT_NEAR(e.low, 0.0001176927316743643, 1e-14);
  EXPECT_NEAR(e.high, 0.0037666654142135478, 1e-14);
}

TEST(Statistics, WilsonIntervalEdgeCases) {
  const auto none = wilson_interval(0, 0);
  EXPECT_EQ(none.trials, 0);
  EXPECT_DOUBLE_EQ(none.value, 0.0);
  EXPECT_DOUBLE_EQ(none.low, 0.0);
  EXPECT_DOUBLE_EQ(none.high, 1.0);
  EXPECT_THROW(wilson_interval(3, 2), std::invalid_argument);
  EXPECT_THROW(wilson_interval(-1, 2), std::invalid_argument);
  // A wider z gives a wider interval around the same centre.
  const auto z1 = wilson_interval(5, 10, 1.0), z2 = wilson_interval(5, 10, 2.0);
  EXPECT_LT(z2.low, z1.low);
  EXPECT_GT(z2.high, z1.high);
}

TEST(Statistics, JammingProbabilityCountsCensoredInTheDenominatorOnly) {
  // Uncensored: 2, 10, 14, 15, 40, 60. Censored: 5 (emptied early), 1990.
  auto a = uncensored({2, 10, 14, 15, 40, 60});
  a.push_back({5, true});
  a.push_back({1990, true});
  const auto j15 = jamming_probability(a, 15);
  EXPECT_EQ(j15.successes, 3);  // 2, 10, 14 (s < 15, strictly)
  EXPECT_EQ(j15.trials, 8);
  EXPECT_DOUBLE_EQ(j15.value, 3.0 / 8.0);
  EXPECT_DOUBLE_EQ(j15.low, wilson_interval(3, 8).low);
  EXPECT_DOUBLE_EQ(j15.high, wilson_interval(3, 8).high);

  const auto j50 = jamming_probability(a, 50);
  EXPECT_EQ(j50.successes, 5);
  EXPECT_EQ(j50.trials, 8);

  EXPECT_EQ(jamming_probability(a, 0).successes, 0);
  EXPECT_EQ(jamming_probability(a, 100000).successes, 6);  // never the censored ones
}

TEST(Statistics, JammingProbabilityEdgeCases) {
  const auto empty = jamming_probability({}, 15);
  EXPECT_EQ(empty.trials, 0);
  EXPECT_DOUBLE_EQ(empty.value, 0.0);
  const auto all_censored = jamming_probability({{3, true}, {1999, true}}, 15);
  EXPECT_EQ(all_censored.successes, 0);
  EXPECT_EQ(all_censored.trials, 2);
  EXPECT_DOUBLE_EQ(all_censored.value, 0.0);
}

TEST(Statistics, LinearBinsOfWidthOneAreTheNormalisedCounts) {
  auto a = uncensored({0, 1, 1, 3});
  a.push_back({50, true});
  const auto bins = size_distribution(a, Binning::kLinear, 1);
  ASSERT_EQ(bins.size(), 4u);  // 0, 1, 2, 3: up to the largest uncensored size
  const double expected[] = {0.2, 0.4, 0.0, 0.2};
  for (size_t i = 0; i < bins.size(); ++i) {
    EXPECT_DOUBLE_EQ(bins[i].low, static_cast<double>(i));
    EXPECT_DOUBLE_EQ(bins[i].high, static_cast<double>(i + 1));
    EXPECT_DOUBLE_EQ(bins[i].centre, static_cast<double>(i));
    EXPECT_DOUBLE_EQ(bins[i].fraction, expected[i]);
    EXPECT_DOUBLE_EQ(bins[i].density, expected[i]);
  }
}

TEST(Statistics, LinearBinsDivideByTheIntegersTheyHold) {
  // Width 2.5: edges 0, 3 (ceil 2.5), 5, 8 (ceil 7.5), 10 -> bins of 3, 2, 3, 2 sizes.
  const auto a = uncensored({0, 2, 3, 4, 4, 9});
  const auto bins = size_distribution(a, Binning::kLinear, 2.5);
  ASSERT_EQ(bins.size(), 4u);
  EXPECT_EQ(bins[0].sizes(), 3);
  EXPECT_EQ(bins[0].count, 2);
  EXPECT_DOUBLE_EQ(bins[0].density, 2.0 / 6.0 / 3.0);
  EXPECT_DOUBLE_EQ(bins[0].centre, 1.0);
  EXPECT_EQ(bins[1].count, 3);
  EXPECT_DOUBLE_EQ(bins[1].density, 3.0 / 6.0 / 2.0);
  EXPECT_EQ(bins[2].count, 0);
  EXPECT_EQ(bins[3].count, 1);
  EXPECT_DOUBLE_EQ(bins[3].low, 8.0);
  EXPECT_DOUBLE_EQ(bins[3].high, 10.0);
}

TEST(Statistics, LogBinsHaveIntegerEdgesAndNoEmptyWidths) {
  // 10 per decade: 10^(k/10) rounded up gives 1, 2, 2 (dropped), 2, 3, 4, 4, 6, 7, 8, 10, ...
  const auto a = uncensored({1, 1, 2, 5, 9, 10, 99, 100});
  const auto bins = size_distribution(a, Binning::kLog, 10);
  ASSERT_FALSE(bins.empty());
  EXPECT_DOUBLE_EQ(bins.front().low, 1.0);
  EXPECT_DOUBLE_EQ(bins.front().high, 2.0);
  EXPECT_EQ(bins.front().count, 2);
  double total_fraction = 0, prev_high = 1;
  for (const auto& b : bins) {
    EXPECT_GE(b.sizes(), 1);
    EXPECT_DOUBLE_EQ(b.low, prev_high);  // contiguous
    EXPECT_DOUBLE_EQ(b.low, std::floor(b.low));
    EXPECT_GE(b.centre, b.low);
    EXPECT_LT(b.centre, b.high);
    EXPECT_DOUBLE_EQ(b.density * b.sizes(), b.fraction);
    prev_high = b.high;
    total_fraction += b.fraction;
  }
  EXPECT_DOUBLE_EQ(bins.back().low, 100.0);  // 10^2 stays an edge
  EXPECT_DOUBLE_EQ(total_fraction, 1.0);
}

TEST(Statistics, BinFractionsSumToTheUncensoredFraction) {
  auto a = geometric_sample(40, 0, 3000, 7, 150);
  int64_t censored = 0;
  for (const auto& s : a) censored += s.censored;
  ASSERT_GT(censored, 0);
  const double uncensored_fraction = 1.0 - static_cast<double>(censored) / a.size();
  double lin = 0;
  for (const auto& b : size_distribution(a, Binning::kLinear, 7)) lin += b.fraction;
  EXPECT_NEAR(lin, uncensored_fraction, 1e-12);
  // Log bins start at s = 1: the s = 0 avalanches are the only ones missing.
  const double zero_fraction = static_cast<double>(size_counts(a)[0]) / a.size();
  ASSERT_GT(zero_fraction, 0);
  double log = 0;
  for (const auto& b : size_distribution(a, Binning::kLog, 5)) log += b.fraction;
  EXPECT_NEAR(log, uncensored_fraction - zero_fraction, 1e-12);
}

TEST(Statistics, DistributionEdgeCases) {
  EXPECT_TRUE(size_distribution({}, Binning::kLinear, 1).empty());
  EXPECT_TRUE(size_distribution({{5, true}, {9, true}}, Binning::kLog, 10).empty());
  const auto only_zero = size_distribution(uncensored({0, 0}), Binning::kLog, 10);
  for (const auto& b : only_zero) EXPECT_EQ(b.count, 0);
  EXPECT_THROW(size_distribution(uncensored({1}), Binning::kLinear, 0.5), std::invalid_argument);
  EXPECT_THROW(size_distribution(uncensored({1}), Binning::kLog, 0), std::invalid_argument);
  EXPECT_THROW(size_distribution(uncensored({1}), Binning::kLog, NAN), std::invalid_argument);
}

TEST(Statistics, TailFitOnHandMadeListHasTheClosedForm) {
  // s_min = 10: tail 10, 12, 16 uncensored and 20 censored -> T = 0 + 2 + 6 + 10 = 18, U = 3.
  auto a = uncensored({3, 5, 10, 12, 16});
  a.push_back({20, true});
  a.push_back({4, true});  // censored below s_min: left out
  const auto fit = fit_exponential_tail(a, 10);
  ASSERT_TRUE(fit.ok);
  EXPECT_EQ(fit.samples, 4);
  EXPECT_EQ(fit.uncensored, 3);
  EXPECT_DOUBLE_EQ(fit.q, 18.0 / 21.0);
  EXPECT_NEAR(fit.scale, -1 / std::log(18.0 / 21.0), 1e-12);
  EXPECT_NEAR(fit.rate * fit.scale, 1.0, 1e-12);
  EXPECT_DOUBLE_EQ(fit.tail_fraction, 4.0 / 7.0);
  EXPECT_NEAR(fit.density(10), 4.0 / 7.0 * 3.0 / 21.0, 1e-12);
  EXPECT_NEAR(fit.density(11) / fit.density(10), fit.q, 1e-12);
  EXPECT_DOUBLE_EQ(fit.density(9), 0.0);
}

TEST(Statistics, TailFitRecoversTheScaleOfGeometricData) {
  for (double scale : {8.0, 60.0}) {
    const auto a = geometric_sample(scale, 20, 4000, 12345);
    const auto fit = fit_exponential_tail(a, 20);
    ASSERT_TRUE(fit.ok);
    EXPECT_EQ(fit.uncensored, 4000);
    EXPECT_NEAR(fit.scale, scale, 3 * fit.scale_error) << "scale " << scale;
    EXPECT_NEAR(fit.scale_error, scale / std::sqrt(4000.0), 0.1 * scale / std::sqrt(4000.0));
  }
}

TEST(Statistics, TailFitWithCensoringStaysUnbiased) {
  // Censor at 80 with scale 60: about a quarter of the tail is censored.
  const double scale = 60;
  const auto a = geometric_sample(scale, 20, 4000, 99, 80);
  const auto fit = fit_exponential_tail(a, 20);
  ASSERT_TRUE(fit.ok);
  EXPECT_LT(fit.uncensored, fit.samples * 0.8);
  EXPECT_NEAR(fit.scale, scale, 3 * fit.scale_error);
  // Ignoring the censoring (treating the lower bounds as sizes) would bias the scale far down.
  std::vector<AvalancheSample> naive = a;
  for (auto& s : naive) s.censored = false;
  const auto biased = fit_exponential_tail(naive, 20);
  EXPECT_LT(biased.scale, scale - 5 * fit.scale_error);
}

TEST(Statistics, TailFitErrorMatchesTheSpreadOverReplicates) {
  const double scale = 25;
  const int replicates = 300;
  std::vector<double> scales, errors;
  for (int r = 0; r < replicates; ++r) {
    const auto fit = fit_exponential_tail(geometric_sample(scale, 0, 400, 1000 + r, 60), 0);
    ASSERT_TRUE(fit.ok);
    scales.push_back(fit.scale);
    errors.push_back(fit.scale_error);
  }
  const double m = mean(scales);
  double var = 0;
  for (double s : scales) var += (s - m) * (s - m);
  const double spread = std::sqrt(var / (replicates - 1));
  EXPECT_NEAR(m, scale, 3 * spread / std::sqrt(replicates) + 0.02 * scale);  // MLE bias is small
  EXPECT_NEAR(mean(errors), spread, 0.15 * spread);
}

TEST(Statistics, TailFitEdgeCases) {
  EXPECT_FALSE(fit_exponential_tail({}, 0).ok);
  const auto all_censored = fit_exponential_tail({{100, true}, {200, true}}, 10);
  EXPECT_FALSE(all_censored.ok);
  EXPECT_EQ(all_censored.samples, 2);
  EXPECT_DOUBLE_EQ(all_censored.scale, 0.0);
  EXPECT_DOUBLE_EQ(all_censored.density(50), 0.0);
  const auto no_decay = fit_exponential_tail(uncensored({5, 5, 5}), 5);  // T = 0
  EXPECT_FALSE(no_decay.ok);
  EXPECT_FALSE(fit_exponential_tail(uncensored({1, 2}), 10).ok);  // nothing in the tail
}

TEST(Statistics, DefaultTailStartIsTheRoundedUpMedianOfClogs) {
  auto a = uncensored({1, 2, 9, 100});
  a.push_back({5000, true});            // not a clog: does not move the median
  EXPECT_EQ(default_tail_start(a), 6);  // median of 1, 2, 9, 100 is 5.5
  EXPECT_EQ(default_tail_start(uncensored({4, 1, 7})), 4);
  EXPECT_EQ(default_tail_start({{3, true}}), 0);
  EXPECT_EQ(default_tail_start({}), 0);
}

TEST(Statistics, MeanAndMedian) {
  EXPECT_DOUBLE_EQ(mean({}), 0.0);
  EXPECT_DOUBLE_EQ(median({}), 0.0);
  EXPECT_DOUBLE_EQ(mean({1, 2, 6}), 3.0);
  EXPECT_DOUBLE_EQ(median({6, 1, 2}), 2.0);
  EXPECT_DOUBLE_EQ(median({6, 1, 2, 10}), 4.0);
  EXPECT_DOUBLE_EQ(median({3}), 3.0);
}

// Student's t quantiles against the tables (R's qt(0.975, df)), and the interval of a mean on a
// sample worked by hand: {1, 2, 3, 4, 5} has mean 3 and sd sqrt(2.5), so the 95% interval is
// 3 +- 2.776445 * sqrt(2.5) / sqrt(5) = 3 +- 1.963243.
TEST(Statistics, MeanIntervalIsStudentsOnAHandWorkedSample) {
  const std::pair<int, double> quantiles[] = {{1, 12.706205}, {2, 4.302653},   {5, 2.570582},
                                              {9, 2.262157},  {10, 2.228139},  {11, 2.200985},
                                              {30, 2.042272}, {100, 1.983972}, {100000, 1.959988}};
  for (const auto& [df, t] : quantiles) EXPECT_NEAR(student_t_975(df), t, 1e-5) << "df " << df;
  const MeanInterval m = mean_interval({1, 2, 3, 4, 5});
  EXPECT_EQ(m.n, 5);
  EXPECT_DOUBLE_EQ(m.value, 3.0);
  EXPECT_NEAR(m.low, 3 - 1.963243, 1e-6);
  EXPECT_NEAR(m.high, 3 + 1.963243, 1e-6);
  // A constant sample has no spread; one value or none says nothing of it (NaN bounds).
  const MeanInterval flat = mean_interval({0.4, 0.4, 0.4});
  EXPECT_DOUBLE_EQ(flat.low, 0.4);
  EXPECT_DOUBLE_EQ(flat.high, 0.4);
  const MeanInterval one = mean_interval({7}), none = mean_interval({});
  EXPECT_DOUBLE_EQ(one.value, 7.0);
  EXPECT_TRUE(std::isnan(one.low) && std::isnan(one.high));
  EXPECT_EQ(none.n, 0);
  EXPECT_DOUBLE_EQ(none.value, 0.0);
  EXPECT_TRUE(std::isnan(none.low));
  // The mean is mean() to the bit (the summary's means keep their digits).
  const std::vector<double> v = {0.1, 0.7761, 1e-17, 0.3};
  EXPECT_EQ(mean_interval(v).value, mean(v));
}

TEST(Statistics, SummarizeCountsAndAverages) {
  SummaryInput in;
  in.runs = 9;
  in.unsettled = 1;
  in.avalanches = uncensored({2, 10, 30, 14, 60, 8});
  in.avalanches.push_back({1996, true});
  in.avalanches.push_back({1990, true});
  in.arch_sizes = {4, 5, 6, 5, 7, 3};
  in.flow_rates = {100, 120, 110};
  const auto s = summarize(in, {15, 50});
  EXPECT_EQ(s.runs, 9);
  EXPECT_EQ(s.unsettled, 1);
  EXPECT_EQ(s.clogs, 6);
  EXPECT_EQ(s.censored, 2);
  EXPECT_DOUBLE_EQ(s.mean_s, (2 + 10 + 30 + 14 + 60 + 8 + 1996 + 1990) / 8.0);
  EXPECT_DOUBLE_EQ(s.median_s, (14 + 30) / 2.0);
  EXPECT_DOUBLE_EQ(s.mean_arch, 5.0);
  EXPECT_DOUBLE_EQ(s.mean_flow_rate, 110.0);
  ASSERT_EQ(s.jamming.size(), 2u);
  EXPECT_EQ(s.jamming.at(15).successes, 4);
  EXPECT_EQ(s.jamming.at(15).trials, 8);
  EXPECT_EQ(s.jamming.at(50).successes, 5);
  EXPECT_EQ(s.tail.s_min, 12);  // median of the clogs 2, 8, 10, 14, 30, 60
  EXPECT_TRUE(s.tail.ok);
}

TEST(Statistics, SummarizeEmptyAndRunCountFallback) {
  const auto empty = summarize({}, {15});
  EXPECT_EQ(empty.runs, 0);
  EXPECT_EQ(empty.clogs, 0);
  EXPECT_DOUBLE_EQ(empty.mean_s, 0.0);
  EXPECT_EQ(empty.jamming.at(15).trials, 0);
  EXPECT_FALSE(empty.tail.ok);

  SummaryInput in;
  in.unsettled = 2;
  in.avalanches = {{1999, true}, {2000, true}};
  const auto s = summarize(in, {15});
  EXPECT_EQ(s.runs, 4);  // runs left at 0: counted from the parts
  EXPECT_EQ(s.censored, 2);
  EXPECT_EQ(s.clogs, 0);
  EXPECT_DOUBLE_EQ(s.jamming.at(15).value, 0.0);
  EXPECT_FALSE(s.tail.ok);
}

}  // namespace
}  // namespace clogbox

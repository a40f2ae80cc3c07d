// Avalanche statistics (README, physics: "Statistics"): n_s, J_N with Wilson intervals, the
// exponential tail, and the per-(shape, D) summary. Pure functions of avalanche lists; no
// simulation here.
#pragma once

#include <cstdint>
#include <limits>
#include <map>
#include <vector>

namespace clogbox {

// One avalanche as the statistics see it.
struct AvalancheSample {
  int s = 0;              // grains that passed (a lower bound when censored)
  bool censored = false;  // the silo discharged (or timed out): the true s is at least s
};

// A proportion with its 95% Wilson score interval.
struct Proportion {
  int64_t successes = 0;
  int64_t trials = 0;
  double value = 0;          // successes / trials (0 when trials == 0)
  double low = 0, high = 0;  // [0, 1] when trials == 0: nothing is known
};

// Wilson score interval for k successes in n trials at normal quantile z (1.96 -> 95%).
// Throws std::invalid_argument unless 0 <= successes <= trials.
Proportion wilson_interval(int64_t successes, int64_t trials, double z = 1.959963984540054);

// The difference a - b of two independent proportions and its 95% interval by Newcombe's
// hybrid score method (method 10 of R. G. Newcombe, Stat. Med. 17 (1998) 873-890), built from the
// two Wilson intervals: [d - sqrt((a - a.low)^2 + (b.high - b)^2),
// d + sqrt((a.high - a)^2 + (b - b.low)^2)]. It is a test at the 5% level, where two disjoint
// Wilson intervals are a far stricter one. With no trials on either side it is [-1, 1].
struct ProportionDifference {
  double value = 0, low = -1, high = 1;
};
ProportionDifference newcombe_difference(const Proportion& a, const Proportion& b);

// The square-and-add (MOVER) interval of a - b from an interval of each, independent of each
// other: [a - b - hypot(a - a_low, b_high - b), a - b + hypot(a_high - a, b - b_low)]. Newcombe's
// interval above is it on two Wilson intervals; the difference of two paired shifts (paired.h)
// is it on their score intervals.
ProportionDifference square_and_add(double a, double a_low, double a_high, double b, double b_low,
                                    double b_high);

// J_N = #(uncensored avalanches with s < N) / #(all avalanches, censored included).
// A censored avalanche with size >= N certainly did not clog before N; a censored one with size < N
// is counted as not clogged too (the silo emptied: it never clogged at all).
Proportion jamming_probability(const std::vector<AvalancheSample>& avalanches, int n);

// n_s: raw counts of uncensored avalanches by exact size s.
std::map<int, int64_t> size_counts(const std::vector<AvalancheSample>& avalanches);

enum class Binning { kLinear, kLog };

struct DistributionBin {
  double low = 0, high = 0;  // [low, high) in s; the edges are integers
  double centre = 0;         // mean (linear) or geometric mean (log) of the first and last size
  int64_t count = 0;         // uncensored avalanches in the bin
  double fraction = 0;       // count / all avalanches (censored included): sum over bins <= 1
  double density = 0;        // fraction / (number of integer sizes in the bin)
  int sizes() const { return static_cast<int>(high - low); }  // integer sizes in the bin
};

// Normalised n_s over bins, from the first bin up to the one holding the largest uncensored size
// (empty bins included, with density 0; an empty list or an all-censored list gives no bins).
// Linear bins have width `width` (in [1, 1e9]) starting at s = 0, their edges rounded up to
// integers. Log bins have `per_decade` (in (0, 1000]) bins per decade starting at s = 1: the edges
// 10^(k/per_decade) are rounded up to integers and repeated edges dropped, so every bin holds at
// least one size and the small-s bins have width 1. s = 0 is not in any log bin. Because sizes are
// integers, a bin's density divides its fraction by the number of integers it holds, so with width
// 1 the density is n_s / #(all avalanches). Throws std::invalid_argument on a bad width or
// per_decade.
std::vector<DistributionBin> size_distribution(const std::vector<AvalancheSample>& avalanches,
                                               Binning binning, double width_or_per_decade);

// Exponential tail n_s ~ exp(-s / scale) for s >= s_min. The sizes are integers, so the model is
// the geometric law P(s) = (1 - q) q^(s - s_min) for s >= s_min, with q = exp(-1 / scale), fitted
// by maximum likelihood with right censoring: an uncensored avalanche contributes P(s), a censored
// one (known only to be >= c) contributes P(S >= c) = q^(c - s_min). Maximising gives
//   q = T / (T + U),  T = sum over tail avalanches of (s - s_min),  U = #(uncensored in the tail),
// so scale = -1 / ln q = 1 / ln(1 + U / T), which tends to T / U (the continuous exponential's
// estimate with censoring) for long tails. The standard error comes from the observed Fisher
// information at the maximum, Var(q) = q (1 - q)^2 / U, carried to scale by the delta method:
//   scale_error = scale^2 (1 - q) / sqrt(q U)  (~ scale / sqrt(U) for long tails).
// Censored avalanches with a lower bound below s_min are left out (they may or may not be in the
// tail). The fit is not ok without an uncensored tail avalanche or with T = 0 (no decay seen).
struct TailFit {
  int s_min = 0;
  int64_t samples = 0;  // avalanches with s >= s_min (censored included)
  int64_t uncensored = 0;
  double scale = 0;  // decay length in grains (0 when it cannot be fitted)
  double scale_error = 0;
  double rate = 0;           // 1 / scale
  double q = 0;              // exp(-1 / scale), the geometric ratio n_{s+1} / n_s
  double tail_fraction = 0;  // samples / #(all avalanches): the weight of the tail
  bool ok = false;
  // The fitted normalised n_s at size s >= s_min, on the scale of DistributionBin::density:
  // tail_fraction (1 - q) q^(s - s_min). 0 when !ok or s < s_min.
  double density(double s) const;
};
TailFit fit_exponential_tail(const std::vector<AvalancheSample>& avalanches, int s_min);

// The default tail start: the median size of the uncensored avalanches, rounded up (the
// distributions' heads are shaped by the grains released when the aperture opens, not by the
// exponential). 0 when there is no uncensored avalanche.
int default_tail_start(const std::vector<AvalancheSample>& avalanches);

// Per-(shape, D) numbers the summary reports.
struct SummaryInput {
  int64_t runs = 0;       // every run, unsettled included
  int64_t unsettled = 0;  // never discharged; excluded from everything below
  std::vector<AvalancheSample> avalanches;
  std::vector<int> arch_sizes;     // of the clogs
  std::vector<double> flow_rates;  // grains per second, of avalanches with s > 0
};

struct Summary {
  int64_t runs = 0, clogs = 0, censored = 0, unsettled = 0;
  double mean_s = 0, median_s = 0;  // over all avalanches (censored at their lower bound)
  double mean_arch = 0;             // over clogs
  double mean_flow_rate = 0;
  std::map<int, Proportion> jamming;  // N -> J_N
  TailFit tail;                       // from default_tail_start()
};
// `runs` is max(input.runs, unsettled + avalanches): a caller that leaves it 0 still gets a count.
Summary summarize(const SummaryInput& input, const std::vector<int>& ns);

// 0 for an empty list (the summary's "no data" value).
double mean(const std::vector<double>& v);

// A sample's mean with its 95% interval, mean +- t * sd / sqrt(n), Student's t with n - 1 degrees
// of freedom: the interval of the diagnostics' means (arch side share, packing, awake grains).
// The values are summed in the order given, so the mean is mean(v) to the bit. With fewer than two
// values nothing is known of the spread: low and high are NaN (and value 0 for none, as mean()).
struct MeanInterval {
  int64_t n = 0;
  double value = 0;
  double low = std::numeric_limits<double>::quiet_NaN();
  double high = std::numeric_limits<double>::quiet_NaN();
};
MeanInterval mean_interval(const std::vector<double>& v);
// The 0.975 quantile of Student's t with `df` >= 1 degrees of freedom (12.706 at 1, 1.960 as df
// grows): from a table up to 9, a Cornish-Fisher expansion beyond (within 1e-5).
double student_t_975(int64_t df);
// Middle value, or the mean of the two middle values; 0 for an empty list.
double median(std::vector<double> v);

}  // namespace clogbox

// Avalanche statistics (SPEC.md, "Statistics"): n_s, J_N with Wilson intervals, the exponential
// tail, and the per-(shape, D) summary. Pure functions of avalanche lists; no simulation here.
#pragma once

#include <cstdint>
#include <map>
#include <vector>

namespace clogbox {

// One avalanche as the statistics see it.
struct AvalancheSample {
  int size = 0;           // s (a lower bound when censored)
  bool censored = false;  // the silo discharged (or timed out): s >= size
};

// A proportion with its 95% Wilson score interval.
struct Proportion {
  int64_t successes = 0;
  int64_t trials = 0;
  double value = 0;  // successes / trials (0 when trials == 0)
  double low = 0, high = 0;
};

// Wilson score interval for k successes in n trials at normal quantile z (1.96 -> 95%).
Proportion wilson_interval(int64_t successes, int64_t trials, double z = 1.959963984540054);

// J_N = #(uncensored avalanches with s < N) / #(all avalanches, censored included).
// A censored avalanche with size >= N certainly did not clog before N; a censored one with size < N
// is counted as not clogged too (the silo emptied: it never clogged at all).
Proportion jamming_probability(const std::vector<AvalancheSample>& avalanches, int n);

// n_s: raw counts of uncensored avalanches by exact size s.
std::map<int, int64_t> size_counts(const std::vector<AvalancheSample>& avalanches);

enum class Binning { kLinear, kLog };

struct DistributionBin {
  double low = 0, high = 0;  // [low, high) in s
  double centre = 0;         // arithmetic centre (linear) or geometric centre (log)
  int64_t count = 0;         // uncensored avalanches in the bin
  double fraction = 0;       // count / all avalanches (censored included): sum over bins <= 1
  double density = 0;        // fraction / (number of integer sizes in the bin)
};

// Normalised n_s over bins. Linear bins have width `width` starting at s = 0; log bins have
// `per_decade` bins per decade starting at s = 1. Sizes are integers, so each bin's density
// divides by the number of integers it holds.
std::vector<DistributionBin> size_distribution(const std::vector<AvalancheSample>& avalanches,
                                               Binning binning, double width_or_per_decade);

// Exponential tail n_s ~ exp(-s / scale) for s >= s_min, fitted by maximum likelihood with right
// censoring: scale = sum over tail avalanches of (s - s_min) / #(uncensored tail avalanches).
// `scale_error` is the asymptotic standard error scale / sqrt(#uncensored).
struct TailFit {
  int s_min = 0;
  int64_t samples = 0;      // avalanches with s >= s_min (censored included)
  int64_t uncensored = 0;
  double scale = 0;         // decay length in grains (0 when it cannot be fitted)
  double scale_error = 0;
  double rate = 0;          // 1 / scale
  bool ok = false;
};
TailFit fit_exponential_tail(const std::vector<AvalancheSample>& avalanches, int s_min);

// The default tail start: the median size of the uncensored avalanches (the distributions' heads
// are shaped by the grains released when the aperture opens, not by the exponential).
int default_tail_start(const std::vector<AvalancheSample>& avalanches);

// Per-(shape, D) numbers the summary reports.
struct SummaryInput {
  int64_t runs = 0;       // every run, unsettled included
  int64_t unsettled = 0;  // never discharged; excluded from everything below
  std::vector<AvalancheSample> avalanches;
  std::vector<int> arch_sizes;      // of the clogs
  std::vector<double> flow_rates;   // grains per second, of avalanches with s > 0
};

struct Summary {
  int64_t runs = 0, clogs = 0, censored = 0, unsettled = 0;
  double mean_s = 0, median_s = 0;  // over all avalanches (censored at their lower bound)
  double mean_arch = 0;             // over clogs
  double mean_flow_rate = 0;
  std::map<int, Proportion> jamming;  // N -> J_N
  TailFit tail;
};
Summary summarize(const SummaryInput& input, const std::vector<int>& ns);

double mean(const std::vector<double>& v);
double median(std::vector<double> v);

}  // namespace clogbox

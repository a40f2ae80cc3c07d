// Avalanche statistics: counting, binning, J_N with Wilson intervals, the censored tail fit and the
// per-(shape, D) summary. The formulas are derived in statistics.h.
#include "clogbox/statistics.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace clogbox {

Proportion wilson_interval(int64_t successes, int64_t trials, double z) {
  if (trials < 0 || successes < 0 || successes > trials)
    throw std::invalid_argument("wilson_interval: need 0 <= successes <= trials");
  Proportion p;
  p.successes = successes;
  p.trials = trials;
  if (trials == 0) {  // no information: the whole unit interval
    p.low = 0;
    p.high = 1;
    return p;
  }
  const double n = static_cast<double>(trials);
  const double f = static_cast<double>(successes) / n;
  const double z2 = z * z;
  const double denom = 1 + z2 / n;
  const double centre = (f + z2 / (2 * n)) / denom;
  const double half = z / denom * std::sqrt(f * (1 - f) / n + z2 / (4 * n * n));
  p.value = f;
  // The exact ends at k = 0 and k = n are 0 and 1; rounding would leave 1e-17 off them.
  p.low = successes == 0 ? 0.0 : std::max(0.0, centre - half);
  p.high = successes == trials ? 1.0 : std::min(1.0, centre + half);
  return p;
}

ProportionDifference square_and_add(double a, double a_low, double a_high, double b, double b_low,
                                    double b_high) {
  ProportionDifference d;
  d.value = a - b;
  d.low = d.value - std::hypot(a - a_low, b_high - b);
  d.high = d.value + std::hypot(a_high - a, b - b_low);
  return d;
}

ProportionDifference newcombe_difference(const Proportion& a, const Proportion& b) {
  if (a.trials == 0 || b.trials == 0) return ProportionDifference{};
  return square_and_add(a.value, a.low, a.high, b.value, b.low, b.high);
}

Proportion jamming_probability(const std::vector<AvalancheSample>& avalanches, int n) {
  int64_t jammed = 0;
  for (const auto& a : avalanches)
    if (!a.censored && a.s < n) ++jammed;
  return wilson_interval(jammed, static_cast<int64_t>(avalanches.size()));
}

std::map<int, int64_t> size_counts(const std::vector<AvalancheSample>& avalanches) {
  std::map<int, int64_t> counts;
  for (const auto& a : avalanches)
    if (!a.censored) ++counts[a.s];
  return counts;
}

namespace {

// Integer bin edges from `first` up to beyond `max_size`: every bin [e_i, e_{i+1}) holds >= 1 size.
std::vector<int64_t> bin_edges(Binning binning, double param, int max_size) {
  std::vector<int64_t> edges;
  if (binning == Binning::kLinear) {
    for (int64_t k = 0;; ++k) {
      const auto e = static_cast<int64_t>(std::ceil(static_cast<double>(k) * param));
      if (edges.empty() || e > edges.back()) edges.push_back(e);
      if (e > max_size) break;
    }
  } else {
    for (int64_t k = 0;; ++k) {
      // Round before ceil so that 10^(k/m) which is an integer in exact arithmetic stays one.
      const double raw = std::pow(10.0, static_cast<double>(k) / param);
      const auto e = static_cast<int64_t>(std::ceil(raw - 1e-9 * raw));
      if (edges.empty() || e > edges.back()) edges.push_back(e);
      if (e > max_size) break;
    }
  }
  return edges;
}

}  // namespace

std::vector<DistributionBin> size_distribution(const std::vector<AvalancheSample>& avalanches,
                                               Binning binning, double width_or_per_decade) {
  // The upper limits keep the edge loop short and the integer edges from overflowing.
  if (binning == Binning::kLinear && !(width_or_per_decade >= 1 && width_or_per_decade <= 1e9))
    throw std::invalid_argument("size_distribution: linear bin width must be in [1, 1e9]");
  if (binning == Binning::kLog && !(width_or_per_decade > 0 && width_or_per_decade <= 1000))
    throw std::invalid_argument("size_distribution: log bins per decade must be in (0, 1000]");

  const auto counts = size_counts(avalanches);
  if (counts.empty()) return {};
  const auto edges = bin_edges(binning, width_or_per_decade, counts.rbegin()->first);
  const double total = static_cast<double>(avalanches.size());

  std::vector<DistributionBin> bins;
  auto it = counts.begin();
  while (it != counts.end() && it->first < edges.front()) ++it;  // s = 0 has no log bin
  for (size_t i = 0; i + 1 < edges.size(); ++i) {
    DistributionBin b;
    b.low = static_cast<double>(edges[i]);
    b.high = static_cast<double>(edges[i + 1]);
    const double first = b.low, last = b.high - 1;
    b.centre = binning == Binning::kLinear ? 0.5 * (first + last) : std::sqrt(first * last);
    for (; it != counts.end() && it->first < edges[i + 1]; ++it) b.count += it->second;
    b.fraction = static_cast<double>(b.count) / total;
    b.density = b.fraction / b.sizes();
    bins.push_back(b);
  }
  return bins;
}

double TailFit::density(double s) const {
  if (!ok || s < s_min) return 0;
  return tail_fraction * (1 - q) * std::pow(q, s - s_min);
}

TailFit fit_exponential_tail(const std::vector<AvalancheSample>& avalanches, int s_min) {
  TailFit fit;
  fit.s_min = s_min;
  double excess = 0;  // T: sum of (s - s_min), censored ones at their lower bound
  for (const auto& a : avalanches) {
    if (a.s < s_min) continue;
    ++fit.samples;
    if (!a.censored) ++fit.uncensored;
    excess += a.s - s_min;
  }
  if (!avalanches.empty())
    fit.tail_fraction = static_cast<double>(fit.samples) / static_cast<double>(avalanches.size());
  if (fit.uncensored == 0 || excess <= 0) return fit;

  const double u = static_cast<double>(fit.uncensored);
  fit.q = excess / (excess + u);
  fit.rate = std::log1p(u / excess);  // -ln q, without the cancellation of log(q) near q = 1
  fit.scale = 1 / fit.rate;
  fit.scale_error = fit.scale * fit.scale * (1 - fit.q) / std::sqrt(fit.q * u);
  fit.ok = true;
  return fit;
}

int default_tail_start(const std::vector<AvalancheSample>& avalanches) {
  std::vector<double> sizes;
  for (const auto& a : avalanches)
    if (!a.censored) sizes.push_back(a.s);
  if (sizes.empty()) return 0;
  return static_cast<int>(std::ceil(median(std::move(sizes))));
}

double mean(const std::vector<double>& v) {
  if (v.empty()) return 0;
  double sum = 0;
  for (double x : v) sum += x;
  return sum / static_cast<double>(v.size());
}

double student_t_975(int64_t df) {
  static constexpr double kSmall[] = {12.706204736, 4.302652730, 3.182446305,
                                      2.776445105,  2.570581836, 2.446911851,
                                      2.364624252,  2.306004135, 2.262157163};
  if (df <= 9) return kSmall[std::max<int64_t>(df, 1) - 1];
  // Cornish-Fisher expansion of t's quantile in powers of 1/df about the normal's z (Abramowitz
  // and Stegun 26.7.5): within 1e-5 of the exact value from df = 10 on.
  const double z = 1.959963984540054, v = static_cast<double>(df);
  const double z2 = z * z, z3 = z2 * z, z5 = z3 * z2, z7 = z5 * z2, z9 = z7 * z2;
  return z + (z3 + z) / (4 * v) + (5 * z5 + 16 * z3 + 3 * z) / (96 * v * v) +
         (3 * z7 + 19 * z5 + 17 * z3 - 15 * z) / (384 * v * v * v) +
         (79 * z9 + 776 * z7 + 1482 * z5 - 1920 * z3 - 945 * z) / (92160 * v * v * v * v);
}

MeanInterval mean_interval(const std::vector<double>& v) {
  MeanInterval m;
  m.n = static_cast<int64_t>(v.size());
  m.value = mean(v);
  if (m.n < 2) return m;
  double squares = 0;
  for (double x : v) squares += (x - m.value) * (x - m.value);
  const double sd = std::sqrt(squares / static_cast<double>(m.n - 1));
  const double half = student_t_975(m.n - 1) * sd / std::sqrt(static_cast<double>(m.n));
  m.low = m.value - half;
  m.high = m.value + half;
  return m;
}

double median(std::vector<double> v) {
  if (v.empty()) return 0;
  const size_t mid = v.size() / 2;
  std::nth_element(v.begin(), v.begin() + mid, v.end());
  const double upper = v[mid];
  if (v.size() % 2 == 1) return upper;
  const double lower = *std::max_element(v.begin(), v.begin() + mid);
  return 0.5 * (lower + upper);
}

Summary summarize(const SummaryInput& input, const std::vector<int>& ns) {
  Summary out;
  out.unsettled = input.unsettled;
  out.runs = std::max<int64_t>(input.runs,
                               input.unsettled + static_cast<int64_t>(input.avalanches.size()));
  std::vector<double> sizes;
  for (const auto& a : input.avalanches) {
    (a.censored ? out.censored : out.clogs) += 1;
    sizes.push_back(a.s);
  }
  out.mean_s = mean(sizes);
  out.median_s = median(std::move(sizes));
  out.mean_arch = mean(std::vector<double>(input.arch_sizes.begin(), input.arch_sizes.end()));
  out.mean_flow_rate = mean(input.flow_rates);
  for (int n : ns) out.jamming[n] = jamming_probability(input.avalanches, n);
  out.tail = fit_exponential_tail(input.avalanches, default_tail_start(input.avalanches));
  return out;
}

}  // namespace clogbox

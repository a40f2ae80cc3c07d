// Paired comparison of two arms (clogbox/paired.h).
#include "clogbox/paired.h"

#include <cmath>
#include <cstdio>
#include <map>
#include <tuple>

#include "clogbox/protocol.h"
#include "clogbox/statistics.h"

namespace clogbox {

namespace {

using PointKey = std::pair<Shape, double>;
using AvalancheKey = std::pair<int64_t, int>;  // (run, avalanche)

// The avalanches the statistics count, per point: journal_statistics' rules.
std::map<PointKey, std::map<AvalancheKey, const JournalRecord*>> counted(
    const std::vector<JournalRecord>& records, std::optional<Protocol> protocol) {
  std::map<PointKey, std::vector<const JournalRecord*>> by_point;
  for (const JournalRecord& r : records) by_point[{r.shape, r.aperture}].push_back(&r);
  std::map<PointKey, std::map<AvalancheKey, const JournalRecord*>> out;
  for (const auto& [point, rs] : by_point) {
    bool unclog = protocol && protocol_info(*protocol).avalanche_sequence;
    if (!protocol)
      for (const JournalRecord* r : rs) unclog = unclog || !r->first_of_fill;
    auto& kept = out[point];
    for (const JournalRecord* r : rs) {
      if (r->outcome == Outcome::kUnsettled) continue;
      if (unclog && r->first_of_fill) continue;
      kept[{r->run, r->avalanche}] = r;
    }
  }
  return out;
}

bool clogged_below(const JournalRecord& r, int n) {
  return r.outcome == Outcome::kClogged && r.s < n;
}

}  // namespace

double mcnemar_exact_p(int64_t b, int64_t c) {
  const int64_t n = b + c;
  if (n == 0) return 1.0;
  const int64_t k = std::min(b, c);
  // The binomial(n, 1/2) probabilities through lgamma: exact enough at any n a study reaches.
  double tail = 0;
  for (int64_t i = 0; i <= k; ++i)
    tail += std::exp(std::lgamma(n + 1.0) - std::lgamma(i + 1.0) - std::lgamma(n - i + 1.0) -
                     n * std::log(2.0));
  return std::min(1.0, 2 * tail);
}

PairedInterval paired_score_interval(int64_t both, int64_t only_a, int64_t only_b,
                                     int64_t neither) {
  PairedInterval out;
  const int64_t n = both + only_a + only_b + neither;
  if (n == 0) return out;
  // The marginals: p_a = (both + only_a) / n, p_b = (both + only_b) / n, each with its Wilson
  // interval.
  const Proportion a = wilson_interval(both + only_a, n), b = wilson_interval(both + only_b, n);
  // Their correlation (the phi coefficient of the table), shrunk towards 0 by n/2 when positive
  // as Newcombe advises; 0 when a margin is empty.
  const double margins = double(both + only_a) * double(only_b + neither) * double(both + only_b) *
                         double(only_a + neither);
  double phi = 0;
  if (margins > 0) {
    const double cross = double(both) * double(neither) - double(only_a) * double(only_b);
    if (cross > n / 2.0)
      phi = (cross - n / 2.0) / std::sqrt(margins);
    else if (cross < 0)
      phi = cross / std::sqrt(margins);
  }
  const double d = a.value - b.value;
  const double a_down = a.value - a.low, a_up = a.high - a.value;
  const double b_down = b.value - b.low, b_up = b.high - b.value;
  out.low = d - std::sqrt(std::max(0.0, a_down * a_down + b_up * b_up - 2 * phi * a_down * b_up));
  out.high = d + std::sqrt(std::max(0.0, a_up * a_up + b_down * b_down - 2 * phi * a_up * b_down));
  return out;
}

std::vector<PairedShift> paired_shifts(const std::vector<JournalRecord>& a,
                                       const std::vector<JournalRecord>& b,
                                       const std::vector<int>& ns,
                                       std::optional<Protocol> protocol) {
  const auto in_a = counted(a, protocol), in_b = counted(b, protocol);
  std::vector<PairedShift> out;
  for (const auto& [point, runs_a] : in_a) {
    const auto it = in_b.find(point);
    if (it == in_b.end()) continue;
    for (int n : ns) {
      PairedShift p;
      p.shape = point.first;
      p.aperture = point.second;
      p.n = n;
      for (const auto& [key, ra] : runs_a) {
        const auto rb = it->second.find(key);
        if (rb == it->second.end()) continue;
        ++p.pairs;
        const bool ja = clogged_below(*ra, n), jb = clogged_below(*rb->second, n);
        p.only_a += ja && !jb;
        p.only_b += jb && !ja;
        p.both += ja && jb;
      }
      if (p.pairs == 0) continue;
      p.shift = double(p.only_a - p.only_b) / double(p.pairs);
      const int64_t neither = p.pairs - p.both - p.only_a - p.only_b;
      const PairedInterval interval = paired_score_interval(p.both, p.only_a, p.only_b, neither);
      p.low = interval.low;
      p.high = interval.high;
      p.p_value = mcnemar_exact_p(p.only_a, p.only_b);
      out.push_back(p);
    }
  }
  return out;
}

ShiftDifference shift_difference(const PairedShift& first, const PairedShift& second) {
  const ProportionDifference d =
      square_and_add(first.shift, first.low, first.high, second.shift, second.low, second.high);
  return {first, second, d.value, d.low, d.high};
}

std::vector<ShiftDifference> shift_differences(const std::vector<PairedShift>& shifts) {
  std::vector<ShiftDifference> out;
  for (size_t i = 0; i < shifts.size(); ++i)
    for (size_t j = i + 1; j < shifts.size(); ++j) {
      const PairedShift &a = shifts[i], &b = shifts[j];
      if (a.n != b.n || (a.shape == b.shape && a.aperture == b.aperture)) continue;
      out.push_back(shift_difference(a, b));
    }
  return out;
}

std::string shift_difference_table(const std::string& arm_a, const std::string& arm_b,
                                   const std::vector<ShiftDifference>& differences) {
  // One shift is J_N(arm_a) - J_N(arm_b) at a point; the difference compares two points.
  std::string out = "difference of the shifts of J_N(" + arm_a + ") - J_N(" + arm_b +
                    ") between two points (independent fills: the intervals square and add)\n";
  char line[256];
  std::snprintf(line, sizeof line, "%4s  %-16s %-16s %10s  %s\n", "N", "first", "second",
                "difference", "95%");
  out += line;
  for (const ShiftDifference& d : differences) {
    auto point = [](const PairedShift& p) {
      char s[64];
      std::snprintf(s, sizeof s, "%s D=%g", shape_name(p.shape).c_str(), p.aperture);
      return std::string(s);
    };
    char interval[40];
    std::snprintf(interval, sizeof interval, "[%+.2f,%+.2f]", d.low, d.high);
    std::snprintf(line, sizeof line, "%4d  %-16s %-16s %+10.3f  %s\n", d.first.n,
                  point(d.first).c_str(), point(d.second).c_str(), d.difference, interval);
    out += line;
  }
  return out;
}

std::string paired_table(const std::string& arm_a, const std::string& arm_b,
                         const std::vector<PairedShift>& shifts) {
  std::string out = "paired: J_N(" + arm_a + ") - J_N(" + arm_b +
                    ") over the runs both arms share (the same fills)\n";
  char line[256];
  std::snprintf(line, sizeof line, "%-9s %5s %4s %6s %8s  %-17s %7s %7s %10s\n", "shape", "D", "N",
                "pairs", "shift", "95%", "a only", "b only", "McNemar p");
  out += line;
  for (const PairedShift& p : shifts) {
    char interval[40];
    std::snprintf(interval, sizeof interval, "[%+.2f,%+.2f]", p.low, p.high);
    std::snprintf(line, sizeof line, "%-9s %5g %4d %6lld %+8.3f  %-17s %7lld %7lld %10.3g\n",
                  shape_name(p.shape).c_str(), p.aperture, p.n, static_cast<long long>(p.pairs),
                  p.shift, interval, static_cast<long long>(p.only_a),
                  static_cast<long long>(p.only_b), p.p_value);
    out += line;
  }
  return out;
}

}  // namespace clogbox

// Paired comparison of two arms (clogbox/paired.h).
#include "clogbox/paired.h"

#include <cmath>
#include <cstdio>
#include <map>
#include <tuple>

#include "clogbox/protocol.h"

namespace clogbox {

namespace {

constexpr double kZ95 = 1.959963984540054;  // the normal quantile of a 95% interval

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
      }
      if (p.pairs == 0) continue;
      const double m = double(p.pairs);
      p.shift = (p.only_a - p.only_b) / m;
      // The differences d_k are +1, -1 or 0: their sample variance, over m for the mean's.
      const double mean_sq = (p.only_a + p.only_b) / m;
      const double var = p.pairs > 1 ? (mean_sq - p.shift * p.shift) * m / (m - 1) : 0;
      p.standard_error = std::sqrt(std::max(0.0, var) / m);
      const double half = kZ95 * p.standard_error;
      p.low = p.shift - half;
      p.high = p.shift + half;
      p.p_value = mcnemar_exact_p(p.only_a, p.only_b);
      out.push_back(p);
    }
  }
  return out;
}

ShiftDifference shift_difference(const PairedShift& first, const PairedShift& second) {
  ShiftDifference d{first, second, first.shift - second.shift, 0, 0};
  const double se = std::hypot(first.standard_error, second.standard_error);
  d.low = d.difference - kZ95 * se;
  d.high = d.difference + kZ95 * se;
  return d;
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
                    ") between two points (independent fills: variances add)\n";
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

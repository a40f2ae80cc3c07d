// Statistics of journal records, per (shape, D): the numbers of summary.csv, distribution.csv and
// the table `clogbox batch` and `clogbox stats` print.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <sstream>

#include "clogbox/journal.h"
#include "clogbox/number_format.h"
#include "clogbox/protocol.h"

namespace clogbox {

std::vector<GroupStatistics> journal_statistics(const std::vector<JournalRecord>& records,
                                                const std::vector<int>& ns,
                                                std::optional<Protocol> protocol) {
  std::map<std::pair<Shape, double>, std::vector<const JournalRecord*>> groups;
  for (const auto& r : records) groups[{r.shape, r.aperture}].push_back(&r);
  std::vector<GroupStatistics> out;
  for (auto& [key, rs] : groups) {
    // A journal's lines are in the order the workers finished; floating-point sums are not
    // associative, so every mean is taken in the canonical order (run, then avalanche): the
    // same runs give the same summary.csv, bit for bit, whatever the threads or a resume did.
    std::stable_sort(rs.begin(), rs.end(), [](const JournalRecord* a, const JournalRecord* b) {
      return std::pair(a->run, a->avalanche) < std::pair(b->run, b->avalanche);
    });
    GroupStatistics g;
    g.shape = key.first;
    g.aperture = key.second;
    SummaryInput in;
    bool unclog = protocol && protocol_info(*protocol).avalanche_sequence;
    if (!protocol)
      for (const JournalRecord* r : rs) unclog = unclog || !r->first_of_fill;
    std::vector<double> fractions, orders, side_shares, awake;
    std::vector<double> awake_shares, awake_heights, awake_distances;  // full-length clog windows
    double before_sum = 0;
    int64_t transient_sum = 0, clogs_asleep = 0;
    for (const JournalRecord* r : rs) {
      if (r->first_of_fill && r->outcome != Outcome::kUnsettled) {  // one per packing
        fractions.push_back(r->packing_fraction);
        before_sum += r->packing_fraction_before_tap;
        orders.push_back(r->packing_order);
      }
      if (unclog && r->first_of_fill && r->outcome != Outcome::kUnsettled) {
        ++g.dropped_first_of_fill;
        continue;
      }
      ++in.runs;
      if (r->outcome == Outcome::kUnsettled) {
        ++in.unsettled;  // never discharged: not an avalanche at all
        continue;
      }
      if (r->outcome == Outcome::kTimedOut) ++g.timeouts;
      // Only a clog ends an avalanche at a known size; a silo that emptied (or a discharge given
      // up at max-discharge-time) gives a lower bound.
      const bool censored = r->outcome != Outcome::kClogged;
      in.avalanches.push_back({r->s, censored});
      if (r->outcome == Outcome::kClogged) {
        in.arch_sizes.push_back(r->arch_size);
        side_shares.push_back(r->arch_side_share);
        clogs_asleep += r->window_ended_asleep;
        if (r->awake_grains > 0 && r->remaining > 0) {
          awake_shares.push_back(double(r->awake_grains) / double(r->remaining));
          awake_heights.push_back(r->awake_height);
          awake_distances.push_back(r->awake_distance);
        }
      }
      awake.push_back(r->awake_grains);
      if (r->transient_arches) {  // unknown (a journal of an earlier version): left out
        transient_sum += *r->transient_arches;
        ++g.transient_arches_known;
      }
      if (r->s > 0) in.flow_rates.push_back(r->flow_rate);
    }
    g.avalanches = static_cast<int64_t>(in.avalanches.size());
    g.packing_fraction = mean_interval(fractions);
    g.packing_order = mean_interval(orders);
    if (!fractions.empty())
      g.mean_packing_fraction_before_tap = before_sum / double(fractions.size());
    g.arch_side_share = mean_interval(side_shares);
    g.awake_grains = mean_interval(awake);
    g.window_asleep = wilson_interval(clogs_asleep, static_cast<int64_t>(side_shares.size()));
    g.awake_windows = static_cast<int64_t>(awake_shares.size());
    g.awake_share = mean_interval(awake_shares);
    g.awake_height = mean_interval(awake_heights);
    g.awake_distance = mean_interval(awake_distances);
    if (g.transient_arches_known > 0)
      g.mean_transient_arches = double(transient_sum) / double(g.transient_arches_known);
    g.size_counts = size_counts(in.avalanches);
    g.samples = in.avalanches;
    g.summary = summarize(in, ns);
    out.push_back(std::move(g));
  }
  return out;
}

namespace {

std::string num(double v) { return format_double(v); }

// Fixed-precision text for the table (the CSVs keep full precision).
std::string fixed(double v, int digits) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

// Half the Wilson interval's width: the +-H of --precision.
double half_width(const Proportion& p) { return (p.high - p.low) / 2; }

}  // namespace

std::string diagnostics_interval_header() {
  return "arch_side_share_low,arch_side_share_high,windows_asleep,windows_asleep_low,"
         "windows_asleep_high,packings,packing_fraction_low,packing_fraction_high,"
         "packing_order_low,packing_order_high,awake_grains_low,awake_grains_high,awake_windows,"
         "awake_share,awake_share_low,awake_share_high,awake_height,awake_height_low,"
         "awake_height_high,awake_distance,awake_distance_low,awake_distance_high";
}

std::string diagnostics_interval_values(const GroupStatistics& g) {
  const auto bound = [](double x) { return std::isnan(x) ? std::string() : num(x); };
  const auto interval = [&](const MeanInterval& m) { return bound(m.low) + ',' + bound(m.high); };
  // A mean over no value is not 0 here: no window ran its full length, nothing was awake.
  const auto where = [&](const MeanInterval& m) {
    return (m.n > 0 ? num(m.value) : std::string()) + ',' + interval(m);
  };
  return interval(g.arch_side_share) + ',' + num(g.window_asleep.value) + ',' +
         num(g.window_asleep.low) + ',' + num(g.window_asleep.high) + ',' +
         std::to_string(g.packing_fraction.n) + ',' + interval(g.packing_fraction) + ',' +
         interval(g.packing_order) + ',' + interval(g.awake_grains) + ',' +
         std::to_string(g.awake_windows) + ',' + where(g.awake_share) + ',' +
         where(g.awake_height) + ',' + where(g.awake_distance);
}

std::string summary_csv(const std::vector<GroupStatistics>& groups, const std::vector<int>& ns,
                        Protocol protocol) {
  std::ostringstream os;
  os << "shape,aperture,runs,clogs,censored,unsettled,timeouts,mean_s,median_s";
  for (int n : ns) os << ",J_" << n << ",J_" << n << "_low,J_" << n << "_high";
  os << ",mean_arch,mean_flow_rate,tail_s_min,tail_scale,tail_scale_error,packing_fraction,"
        "packing_fraction_before_tap,dropped_first_of_fill,protocol,packing_order,"
        "arch_side_share,awake_grains,runs_target";
  for (int n : ns) os << ",halfwidth_J_" << n;
  os << ",transient_arches,transient_arches_known," << diagnostics_interval_header() << '\n';
  for (const auto& g : groups) {
    const Summary& s = g.summary;
    os << shape_name(g.shape) << ',' << num(g.aperture) << ',' << s.runs << ',' << s.clogs << ','
       << s.censored << ',' << s.unsettled << ',' << g.timeouts << ',' << num(s.mean_s) << ','
       << num(s.median_s);
    for (int n : ns) {
      const Proportion& j = s.jamming.at(n);
      os << ',' << num(j.value) << ',' << num(j.low) << ',' << num(j.high);
    }
    os << ',' << num(s.mean_arch) << ',' << num(s.mean_flow_rate) << ',' << s.tail.s_min << ','
       << (s.tail.ok ? num(s.tail.scale) : "") << ',' << (s.tail.ok ? num(s.tail.scale_error) : "")
       << ',' << num(g.packing_fraction.value) << ',' << num(g.mean_packing_fraction_before_tap)
       << ',' << g.dropped_first_of_fill << ',' << protocol_name(protocol) << ','
       << num(g.packing_order.value) << ',' << num(g.arch_side_share.value) << ','
       << num(g.awake_grains.value) << ','
       << (g.runs_target > 0 ? std::to_string(g.runs_target) : "");
    for (int n : ns) os << ',' << num(half_width(s.jamming.at(n)));
    os << ',' << (g.transient_arches_known > 0 ? num(g.mean_transient_arches) : "") << ','
       << g.transient_arches_known << ',' << diagnostics_interval_values(g) << '\n';
  }
  return os.str();
}

std::string distribution_csv(const std::vector<GroupStatistics>& groups) {
  std::ostringstream os;
  os << "shape,aperture,s,count,fraction\n";
  for (const auto& g : groups)
    for (const auto& [s, count] : g.size_counts)
      os << shape_name(g.shape) << ',' << num(g.aperture) << ',' << s << ',' << count << ','
         << num(g.avalanches ? static_cast<double>(count) / static_cast<double>(g.avalanches) : 0)
         << '\n';
  return os.str();
}

std::string summary_table(const std::vector<GroupStatistics>& groups, const std::vector<int>& ns,
                          bool targets) {
  std::vector<std::vector<std::string>> rows;
  std::vector<std::string> head = {"shape", "D",     "runs",   "clogs",
                                   "cens",  "unset", "mean_s", "median_s"};
  for (int n : ns) head.push_back("J_" + std::to_string(n) + " [95%]");
  head.push_back("arch");
  if (targets) {
    head.push_back("target");
    for (int n : ns) head.push_back("+-J_" + std::to_string(n));
  }
  rows.push_back(head);
  for (const auto& g : groups) {
    const Summary& s = g.summary;
    std::vector<std::string> row = {shape_name(g.shape),        num(g.aperture),
                                    std::to_string(s.runs),     std::to_string(s.clogs),
                                    std::to_string(s.censored), std::to_string(s.unsettled),
                                    fixed(s.mean_s, 1),         fixed(s.median_s, 1)};
    for (int n : ns) {
      const Proportion& j = s.jamming.at(n);
      row.push_back(fixed(j.value, 3) + " [" + fixed(j.low, 3) + "," + fixed(j.high, 3) + "]");
    }
    row.push_back(fixed(s.mean_arch, 2));
    if (targets) {
      row.push_back(g.runs_target > 0 ? std::to_string(g.runs_target) : "?");
      for (int n : ns) row.push_back(fixed(half_width(s.jamming.at(n)), 3));
    }
    rows.push_back(row);
  }
  std::vector<size_t> width(head.size(), 0);
  for (const auto& row : rows)
    for (size_t i = 0; i < row.size(); ++i) width[i] = std::max(width[i], row[i].size());
  std::string out;
  for (const auto& row : rows) {
    for (size_t i = 0; i < row.size(); ++i) {
      // Names left-aligned, numbers right-aligned.
      const std::string pad(width[i] - row[i].size(), ' ');
      out += i == 0 ? row[i] + pad : pad + row[i];
      out += i + 1 < row.size() ? "  " : "\n";
    }
  }
  return out;
}

}  // namespace clogbox

// The `--plan` table (plan_table.h).
#include "plan_table.h"

#include <algorithm>
#include <cstdio>

#include "clogbox/batch.h"
#include "clogbox/number_format.h"

namespace clogbox::cli {

void print_plan(const PlanHeading& h, const std::vector<PlanLine>& lines) {
  const int threads = resolved_threads(h.threads);
  std::vector<int> widths;
  for (size_t i = 0; i < h.labels.size(); ++i) {
    int w = static_cast<int>(h.labels[i].size());
    for (const PlanLine& l : lines) w = std::max(w, static_cast<int>(l.labels[i].size()));
    widths.push_back(w);
  }
  std::printf(
      "plan for %s: %s%lld runs per point; seconds per run measured from the journals "
      "(one core each; clock: cpu_s, or wall_s where a journal of an earlier version has no "
      "cpu_s)\n",
      h.out.c_str(), h.at_most ? "at most " : "", static_cast<long long>(h.runs));
  for (size_t i = 0; i < h.labels.size(); ++i) std::printf("%-*s ", widths[i], h.labels[i].c_str());
  std::printf("%-9s %5s %6s %6s %8s %-6s %8s\n", "shape", "D", "done", "left", "s/run", "clock",
              "core-h");
  int64_t left = 0, unmeasured_left = 0;
  int unmeasured_points = 0;
  double left_s = 0;
  for (const PlanLine& l : lines) {
    const PointCost& c = l.cost;
    for (size_t i = 0; i < l.labels.size(); ++i)
      std::printf("%-*s ", widths[i], l.labels[i].c_str());
    std::printf("%-9s %5s %6lld %6lld", shape_name(c.shape).c_str(),
                format_double(c.aperture).c_str(), static_cast<long long>(c.done),
                static_cast<long long>(c.left()));
    if (c.measured > 0)
      std::printf(" %8.1f %-6s %8.2f\n", c.mean_run_s, c.measured_cpu ? "cpu_s" : "wall_s",
                  c.left_s() / 3600);
    else
      std::printf(" %8s %-6s %8s\n", "-", "-", "-");
    left += c.left();
    left_s += c.left_s();
    if (c.measured == 0 && c.left() > 0) {
      ++unmeasured_points;
      unmeasured_left += c.left();
    }
  }
  std::printf(
      "left: %lld runs; %.2f core-hours for the %lld of them at measured points, about "
      "%.2f hours on %d threads\n",
      static_cast<long long>(left), left_s / 3600, static_cast<long long>(left - unmeasured_left),
      left_s / 3600 / threads, threads);
  if (unmeasured_points > 0)
    std::printf(
        "not measured: %d points (%lld runs) have no finished run yet; run a pilot of a few "
        "runs there, then plan again\n",
        unmeasured_points, static_cast<long long>(unmeasured_left));
}

}  // namespace clogbox::cli

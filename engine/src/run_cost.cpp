// Runs left and their measured cost per point (run_cost.h).
#include "clogbox/run_cost.h"

#include <map>

namespace clogbox {

std::vector<PointCost> point_costs(const std::vector<JournalRecord>& records, const Sweep& sweep) {
  using Point = std::pair<Shape, double>;
  // Per (point, run): its avalanches' seconds so far, and whether its last one is in.
  struct RunTally {
    double wall_s = 0;
    double cpu_s = 0;
    bool cpu_known = true;  // every avalanche of the run has its CPU seconds
    bool finished = false;
  };
  std::map<Point, std::map<int64_t, RunTally>> runs;
  for (const JournalRecord& r : records) {
    RunTally& t = runs[{r.shape, r.aperture}][r.run];
    t.wall_s += r.wall_s;
    t.cpu_s += r.cpu_s.value_or(0);
    t.cpu_known = t.cpu_known && r.cpu_s.has_value();
    t.finished = t.finished || r.sequence_end;
  }
  std::vector<PointCost> out;
  for (Shape shape : sweep.shapes)
    for (double aperture : sweep.apertures) {
      PointCost c;
      c.shape = shape;
      c.aperture = aperture;
      c.target = sweep.runs;
      // One pass: both clocks' totals, then the mean on the clock the point has: CPU seconds
      // where any finished run has them (a journal of an earlier version lacks them), over those
      // runs only; else real seconds over every finished run.
      double cpu_total = 0, wall_total = 0;
      int64_t cpu_runs = 0, wall_runs = 0;
      if (const auto it = runs.find({shape, aperture}); it != runs.end())
        for (const auto& [run, tally] : it->second) {
          if (!tally.finished) continue;
          if (run < sweep.runs) ++c.done;
          ++wall_runs;
          wall_total += tally.wall_s;
          if (tally.cpu_known) {
            ++cpu_runs;
            cpu_total += tally.cpu_s;
          }
        }
      c.measured_cpu = cpu_runs > 0;
      c.measured = c.measured_cpu ? cpu_runs : wall_runs;
      const double total = c.measured_cpu ? cpu_total : wall_total;
      c.mean_run_s = c.measured > 0 ? total / static_cast<double>(c.measured) : 0;
      out.push_back(c);
    }
  return out;
}

}  // namespace clogbox

// Runs left and their measured cost per point (run_cost.h).
#include "clogbox/run_cost.h"

#include <map>

namespace clogbox {

std::vector<PointCost> point_costs(const std::vector<JournalRecord>& records, const Sweep& sweep) {
  using Point = std::pair<Shape, double>;
  // Per (point, run): its avalanches' seconds so far, and whether its last one is in.
  struct RunTally {
    double seconds = 0;
    bool finished = false;
  };
  std::map<Point, std::map<int64_t, RunTally>> runs;
  for (const JournalRecord& r : records) {
    RunTally& t = runs[{r.shape, r.aperture}][r.run];
    t.seconds += r.wall_s;
    t.finished = t.finished || r.sequence_end;
  }
  std::vector<PointCost> out;
  for (Shape shape : sweep.shapes)
    for (double aperture : sweep.apertures) {
      PointCost c;
      c.shape = shape;
      c.aperture = aperture;
      c.target = sweep.runs;
      double total = 0;
      if (const auto it = runs.find({shape, aperture}); it != runs.end())
        for (const auto& [run, tally] : it->second) {
          if (!tally.finished) continue;
          ++c.measured;
          total += tally.seconds;
          if (run < sweep.runs) ++c.done;
        }
      c.mean_run_s = c.measured > 0 ? total / static_cast<double>(c.measured) : 0;
      out.push_back(c);
    }
  return out;
}

}  // namespace clogbox

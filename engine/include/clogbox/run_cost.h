// What a batch still has to run, and what that costs, read from its journal before running it:
// the figures a user needs to book a cluster allocation or to decide whether a study fits the
// night. The cost of a point's run is measured, not modelled: the CPU seconds its journal lines
// took (cpu_s, summed over the run's avalanches; a packing's settling is in its first discharge,
// so a sweep's points add up to what its runs really cost). CPU seconds, because real seconds
// (wall_s) grow with whatever else shares the cores (a run at the lowest priority beside a build
// takes several times its CPU seconds; its CPU seconds grow too, far less, with the caches and
// cores it shares). A journal of an earlier version has real seconds
// only, and its points are costed at those.
#pragma once

#include <cstdint>
#include <vector>

#include "clogbox/batch.h"
#include "clogbox/batch_directory.h"
#include "clogbox/journal.h"

namespace clogbox {

struct PointCost {
  Shape shape = Shape::kDisk;
  double aperture = 0;
  int64_t done = 0;       // finished runs with an index below the target (a sequence counts once)
  int64_t target = 0;     // runs per point asked for
  int64_t measured = 0;   // finished runs of the journal the mean is taken over (any index)
  double mean_run_s = 0;  // mean seconds of one of them on one core; 0 when none is measured
  // The clock of mean_run_s: CPU seconds (cpu_s) when any finished run of the point has them, and
  // then the mean is over those runs only; otherwise real seconds (wall_s).
  bool measured_cpu = false;
  int64_t left() const { return target > done ? target - done : 0; }
  // Seconds the runs left would take on one core; 0 when nothing is measured.
  double left_s() const { return mean_run_s * static_cast<double>(left()); }
};

// One PointCost per point of `sweep` (its shapes, then its apertures, in order; sweep.runs is the
// target) from the records of its journal (any order; records of other points are ignored). An
// unfinished sequence (an unclog run cut short) is neither done nor measured.
std::vector<PointCost> point_costs(const std::vector<JournalRecord>& records, const Sweep& sweep);

// What `request` would still run in its directory, point by point, and what it would cost, without
// running, writing or locking anything (a batch may be running there: its journal is read as it
// stands). Checked as a resume is: BatchError when the directory holds a batch of another
// configuration or shard (stored vs now; the number of runs may differ), a journal without its
// batch.json, or one that does not read. Under a precision rule a point whose pilot is done has
// its final size as target, the others the rule's most runs. A directory that does not exist yet
// has everything left.
std::vector<PointCost> plan_batch(const BatchRequest& request);

}  // namespace clogbox

// How the clog windows of a sweep ended, per (shape, D): the exact early end (every body asleep),
// the optional quiescence shortcut, or the full clog timeout. batch's summary.csv does not carry
// these, so reproduce and plot write them to DIR/clog_window.csv.
#pragma once

#include <string>
#include <vector>

#include "clogbox/journal.h"

namespace clogbox::cli {

struct WindowCounts {
  Shape shape = Shape::kDisk;
  double aperture = 0;
  int64_t runs = 0;       // runs that discharged (unsettled ones have no window)
  int64_t asleep = 0;     // window_ended_asleep
  int64_t quiescent = 0;  // window_ended_quiescent
  int64_t full = 0;       // neither: the whole clog timeout was simulated
  double mean_steps = 0;  // discharge steps per run
};

// In key order (shape, then D), plus nothing else: totals are the sum of the rows.
std::vector<WindowCounts> window_counts(const std::vector<JournalRecord>& records);
// shape,aperture,runs,ended_asleep,ended_quiescent,ended_full_window,mean_discharge_steps
std::string window_csv(const std::vector<WindowCounts>& rows);
// "clog window: ended asleep in 12 of 40 runs (30%), by the quiescence shortcut in 0, ..."
std::string window_summary_line(const std::vector<WindowCounts>& rows);

}  // namespace clogbox::cli

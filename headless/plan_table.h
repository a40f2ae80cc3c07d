// The table `--plan` prints (`clogbox batch --plan`, `clogbox study --plan`): per point the runs
// done and left, the measured seconds per run and the core-hours left, then the totals and the
// hours on the given threads. The costs are PointCost's (clogbox/run_cost.h): measured from the
// journals' own runs, and a point with none is listed as not measured, never guessed.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "clogbox/run_cost.h"

namespace clogbox::cli {

struct PlanLine {
  std::vector<std::string> labels;  // the columns before shape and D (a study's arm and sweep)
  PointCost cost;
};

struct PlanHeading {
  std::string out;                  // the directory the journals are read from
  std::vector<std::string> labels;  // the names of PlanLine::labels' columns
  int64_t runs = 0;                 // runs per point asked for
  bool at_most = false;             // a precision rule: `runs` is each point's most
  int threads = 0;                  // the threads the runs would have; 0: every core
};

void print_plan(const PlanHeading& heading, const std::vector<PlanLine>& lines);

}  // namespace clogbox::cli

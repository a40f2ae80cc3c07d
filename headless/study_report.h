// What `clogbox study` makes of the journals in a study directory (after its batches, or alone
// with --report): OUT/study.csv and its table, the paired comparison of every arm with the
// study's first (OUT/study_paired.csv and a table per sweep), OUT/study.png.
#pragma once

#include <string>
#include <vector>

#include "clogbox/study.h"

namespace clogbox::cli {

// Reads every arm x sweep journal in `out` (OUT/<arm>/<sweep>/runs.csv, those present), writes
// and prints the study's table, and with more than one arm in the plan the paired tables and
// study_paired.csv; with `figure`, study.png. UsageError when no journal is there yet (nothing
// written) or one cannot be read.
void report_study(const StudyPlan& plan, const std::string& out, const std::vector<int>& ns,
                  bool figure);

}  // namespace clogbox::cli

// The shapes of one study sweep against each other: at each aperture the sweep has, J_N of one
// shape minus J_N of another, with the interval of a difference of two independent proportions
// (their fills are different packings). This is how the decisive points answer "do heptagons
// jam less than disks here": by the difference and its interval, not only by whether the two
// shapes' own intervals overlap, which is a far stricter test (statistics.h).
#pragma once

#include <string>
#include <vector>

#include "clogbox/journal.h"
#include "clogbox/statistics.h"

namespace clogbox {

struct StudyShapeDifference {
  std::string arm, sweep;
  double aperture = 0;
  int n = 15;
  Shape first = Shape::kDisk, second = Shape::kDisk;
  Proportion first_j, second_j;     // J_N of each, with its Wilson interval
  ProportionDifference difference;  // J_N(first) - J_N(second), Newcombe's 95% interval
};

// Every two shapes of `groups` (one arm's batch over one sweep, in journal_statistics' order:
// shape, then D) at every aperture both have, for each N: first is the shape that comes first
// in that order. Groups without avalanches are left out.
std::vector<StudyShapeDifference> study_shape_differences(
    const std::string& arm, const std::string& sweep, const std::vector<GroupStatistics>& groups,
    const std::vector<int>& ns);

// OUT/study_shapes.csv: arm,sweep,aperture,N,first_shape,first_runs,first_J,second_shape,
// second_runs,second_J,difference,low,high; one line per difference, in the order given.
std::string study_shapes_csv(const std::vector<StudyShapeDifference>& differences);
// The same as an aligned table for a terminal, with "apart" where the interval excludes 0.
std::string study_shapes_table(const std::vector<StudyShapeDifference>& differences);

}  // namespace clogbox

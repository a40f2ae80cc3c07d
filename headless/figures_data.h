// The numbers behind the reproduced figures, from journal records alone: Figure 2's binned n_s and
// tail fits at one aperture, Figure 3's J_N(D) per shape, and the CSVs written beside the PNGs.
// Everything goes through the same statistics as summary.csv (journal_statistics), so the figures
// and the summary cannot disagree.
#pragma once

#include <string>
#include <vector>

#include "clogbox/journal.h"
#include "clogbox/render/figures.h"

namespace clogbox::cli {

// The aperture among the records' closest to `target` (the smaller one on a tie); `target`
// itself when there are no records.
double nearest_aperture(const std::vector<JournalRecord>& records, double target);

// The avalanches of (shape, D) as the statistics count them: unsettled runs are no avalanche,
// only a clog has a known size (a silo that emptied or timed out is censored).
std::vector<AvalancheSample> avalanches_of(const std::vector<JournalRecord>& records, Shape shape,
                                           double aperture);

struct Figure2Data {
  double aperture = 0;
  std::vector<render::ShapeDistribution> shapes;  // shape order, only shapes with avalanches
};
Figure2Data figure2_data(const std::vector<JournalRecord>& records, double target_aperture);
// shape,aperture,bin_low,bin_high,s,count,density,fit_density,tail_s_min,tail_scale,
// tail_scale_error,avalanches: one line per plotted bin (empty bins are not plotted on the log
// axis and are left out); fit_density is empty below the tail's start or without a fit.
std::string figure2_csv(const Figure2Data& data);

// J_N(D) of every shape, from journal_statistics (the numbers of summary.csv).
std::vector<render::ShapeSweep> figure3_data(const std::vector<GroupStatistics>& groups);
// D,shape,N,J,low,high,n: one line per plotted point (n avalanches, censored included).
std::string figure3_csv(const std::vector<render::ShapeSweep>& sweeps, const std::vector<int>& ns);

}  // namespace clogbox::cli

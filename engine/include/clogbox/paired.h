// Two arms of a study compared run by run. The arms share seeds, so run k of a point starts from
// the same fill in both: the effect of a knob is read from the pairs, which resolves far smaller
// shifts than two independent intervals (docs/fidelity.md, "Reading a knob pair by pair").
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "clogbox/config.h"
#include "clogbox/journal.h"

namespace clogbox {

struct PairedShift {
  Shape shape = Shape::kDisk;
  double aperture = 0;
  int n = 0;                 // the N of J_N
  int64_t pairs = 0;         // avalanches present in both arms (same run and avalanche index)
  int64_t only_a = 0;        // pairs that clogged below N in arm a only
  int64_t only_b = 0;        // ... in arm b only
  double shift = 0;          // J_N(a) - J_N(b) over the pairs: (only_a - only_b) / pairs
  double low = 0, high = 0;  // its 95% interval (normal approximation of the paired differences)
  double standard_error =
      0;               // of the shift: the paired differences' sample deviation / sqrt(pairs)
  double p_value = 1;  // McNemar's exact two-sided test of only_a against only_b
};

// Exact two-sided McNemar p-value for b and c discordant pairs: twice the binomial(b + c, 1/2)
// tail at min(b, c), at most 1.
double mcnemar_exact_p(int64_t b, int64_t c);

// Per (shape, D) point present in both, in key order, and per N of `ns`: the paired shift of J_N
// from arm b to arm a. The avalanches paired are those the statistics count (journal_statistics'
// rules: unsettled runs and, under unclog, the first avalanche of each fill are left out), keyed
// by (run, avalanche). Points with no pair are left out.
std::vector<PairedShift> paired_shifts(const std::vector<JournalRecord>& a,
                                       const std::vector<JournalRecord>& b,
                                       const std::vector<int>& ns,
                                       std::optional<Protocol> protocol = std::nullopt);

// Does a knob move one point more than another? The difference of two shifts at the same N
// measured on different points (other shapes or apertures: independent fills), first minus
// second, with the standard errors added in quadrature for its 95% interval.
struct ShiftDifference {
  PairedShift first, second;
  double difference = 0, low = 0, high = 0;
};
ShiftDifference shift_difference(const PairedShift& first, const PairedShift& second);

// Every pair of distinct points at each N among `shifts`, in their order.
std::vector<ShiftDifference> shift_differences(const std::vector<PairedShift>& shifts);

// The table of a study's report: one line per point and N.
std::string paired_table(const std::string& arm_a, const std::string& arm_b,
                         const std::vector<PairedShift>& shifts);

// One line per difference, under a title naming the arms.
std::string shift_difference_table(const std::string& arm_a, const std::string& arm_b,
                                   const std::vector<ShiftDifference>& differences);

}  // namespace clogbox

// Two arms of a study compared run by run. The arms share seeds, so run k of a point starts from
// the same fill in both: the effect of a knob is read from the pairs, which resolves far smaller
// shifts than two independent intervals (docs/cli.md, `clogbox study`: study_paired.csv).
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
  int64_t both = 0;          // ... in both arms
  double shift = 0;          // J_N(a) - J_N(b) over the pairs: (only_a - only_b) / pairs
  double low = 0, high = 0;  // its 95% interval: paired_score_interval
  double p_value = 1;        // McNemar's exact two-sided test of only_a against only_b
};

// The 95% interval of the difference p_a - p_b of two paired proportions, from the 2 x 2 table
// of pairs (both, a only, b only, neither): Newcombe's square-and-add of the two marginal Wilson
// intervals, with the correlation of the marginals estimated as Newcombe advises (method 10 of
// R. G. Newcombe, Stat. Med. 17 (1998) 2635-2650; "Newcombe square-and-add" in Fagerland,
// Lydersen and Laake, Statistical Analysis of Contingency Tables, 2017). Unlike the normal
// interval of the paired differences it has a width when no pair is discordant, and stays in
// [-1, 1]. With no pairs it is [-1, 1].
struct PairedInterval {
  double low = -1, high = 1;
};
PairedInterval paired_score_interval(int64_t both, int64_t only_a, int64_t only_b, int64_t neither);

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
// second. Its 95% interval combines the two shifts' intervals by the same square-and-add
// (Zou and Donner's MOVER, Stat. Med. 27 (2008) 1693-1702): [d - sqrt((s1 - l1)^2 + (u2 - s2)^2),
// d + sqrt((u1 - s1)^2 + (s2 - l2)^2)].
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

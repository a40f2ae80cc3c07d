// The paper's shape claims as statistical checks on journal statistics (`clogbox validate`).
// A claim "A jams less than B" at one aperture compares J_N(A) with J_N(B) by their 95% Wilson
// intervals: it holds when A's interval lies wholly below B's, fails when it lies wholly above,
// and is not resolved at this sample size otherwise. Disjoint 95% intervals are a conservative
// test (a difference that clears them is significant well beyond the 5% level), so "holds" and
// "fails" are both strong statements and "not resolved" is the honest answer for small samples.
#pragma once

#include <string>
#include <vector>

#include "clogbox/journal.h"
#include "clogbox/statistics.h"

namespace clogbox {

enum class Verdict { kHolds, kFails, kNotResolved };
const char* verdict_name(Verdict v);  // "holds", "fails", "not resolved at this sample size"

// How one comparison is judged:
//  - kIntervals: holds when the two 95% Wilson intervals are disjoint in the claimed direction,
//    fails when they are disjoint the other way (conservative: well beyond the 5% level);
//  - kDifference: holds when the 95% Newcombe interval of J_N(less) - J_N(more) lies below 0,
//    fails when it lies above (a two-sided test at the 5% level for each comparison; a claim of k
//    comparisons can then fail by chance with a probability up to about k x 2.5%).
enum class VerdictRule { kIntervals, kDifference };
// The line that says what the verdicts mean, printed above the claims.
std::string verdict_rule_heading(VerdictRule r);

// J_N(less) < J_N(more) at `aperture`, judged by the intervals.
struct Comparison {
  Shape less = Shape::kDisk, more = Shape::kDisk;
  double aperture = 0;
  int n = 15;
  Proportion a, b;                  // J_N of `less` and of `more` (trials 0: no data)
  ProportionDifference difference;  // J_N(less) - J_N(more), its 95% Newcombe interval
  Verdict verdict = Verdict::kNotResolved;
};

struct Claim {
  std::string id;    // short name: disks-vs-polygons, triangles-vs-polygons, ...
  std::string text;  // what the paper says, in a line
  std::vector<Comparison> comparisons;
  Verdict verdict = Verdict::kNotResolved;  // fails if any fails; holds if every one holds
};

// J_N(a) < J_N(b) by the rule; no data on either side is not resolved.
Verdict compare_less(const Proportion& a, const Proportion& b,
                     VerdictRule rule = VerdictRule::kIntervals);

// The paper's claims, on the groups of one sweep (all six shapes). "Small D" is the smallest
// aperture of the groups; triangles against squares are compared at every aperture.
//  - disks-vs-polygons: at small D, J_15 of disks is below that of triangles, squares,
//    pentagons and hexagons (heptagons are the paper's exception, and have their own claim);
//  - triangles-vs-polygons: J_15 and J_50 of triangles below those of squares, pentagons and
//    hexagons;
//  - heptagons-vs-disks: at small D, J_15 of heptagons is below that of disks;
//  - j15-ordering: at small D, J_15 falls from squares to hexagons/pentagons (a tie allowed: the
//    paper finds them very close) to triangles, disks and heptagons.
std::vector<Claim> evaluate_paper_claims(const std::vector<GroupStatistics>& groups,
                                         VerdictRule rule = VerdictRule::kIntervals);

// One line per claim and one indented line per comparison; under kDifference each comparison
// also shows the difference and its interval.
std::string format_claims(const std::vector<Claim>& claims,
                          VerdictRule rule = VerdictRule::kIntervals);

}  // namespace clogbox

#include "clogbox/claims.h"

#include <algorithm>
#include <cstdio>

#include "clogbox/number_format.h"
#include "clogbox/statistics.h"

namespace clogbox {

const char* verdict_name(Verdict v) {
  switch (v) {
    case Verdict::kHolds:
      return "holds";
    case Verdict::kFails:
      return "fails";
    case Verdict::kNotResolved:
      break;
  }
  return "not resolved at this sample size";
}

std::string verdict_rule_heading(VerdictRule r) {
  if (r == VerdictRule::kDifference)
    return "claims of the paper (95% Newcombe interval of each difference; a comparison holds "
           "when it excludes 0 in the paper's direction):";
  return "claims of the paper (95% Wilson intervals; a claim holds when they separate):";
}

namespace {

// Both rules ask whether an interval of J_N(less) - J_N(more) lies on one side of 0: Newcombe's,
// or for disjoint Wilson intervals [a.low - b.high, a.high - b.low] (a.high < b.low exactly when
// a.high - b.low < 0, in floating point too).
Verdict by_sign(double low, double high) {
  if (high < 0) return Verdict::kHolds;
  if (low > 0) return Verdict::kFails;
  return Verdict::kNotResolved;
}

ProportionDifference difference_of(const Proportion& a, const Proportion& b) {
  return a.trials > 0 && b.trials > 0 ? newcombe_difference(a, b) : ProportionDifference{};
}

Verdict judge(const Proportion& a, const Proportion& b, const ProportionDifference& d,
              VerdictRule rule) {
  if (a.trials == 0 || b.trials == 0) return Verdict::kNotResolved;
  return rule == VerdictRule::kDifference ? by_sign(d.low, d.high)
                                          : by_sign(a.low - b.high, a.high - b.low);
}

}  // namespace

Verdict compare_less(const Proportion& a, const Proportion& b, VerdictRule rule) {
  return judge(a, b, difference_of(a, b), rule);
}

namespace {

const GroupStatistics* find_group(const std::vector<GroupStatistics>& groups, Shape shape,
                                  double aperture) {
  for (const auto& g : groups)
    if (g.shape == shape && g.aperture == aperture) return &g;
  return nullptr;
}

Comparison compare(const std::vector<GroupStatistics>& groups, Shape less, Shape more, double d,
                   int n, VerdictRule rule) {
  Comparison c;
  c.less = less;
  c.more = more;
  c.aperture = d;
  c.n = n;
  auto jam = [&](Shape s) {
    const GroupStatistics* g = find_group(groups, s, d);
    if (!g) return Proportion{};
    auto it = g->summary.jamming.find(n);
    return it == g->summary.jamming.end() ? Proportion{} : it->second;
  };
  c.a = jam(less);
  c.b = jam(more);
  c.difference = difference_of(c.a, c.b);  // computed once: judged and printed
  c.verdict = judge(c.a, c.b, c.difference, rule);
  return c;
}

Verdict combine(const std::vector<Comparison>& cs) {
  bool all_hold = !cs.empty();
  for (const auto& c : cs) {
    if (c.verdict == Verdict::kFails) return Verdict::kFails;
    all_hold = all_hold && c.verdict == Verdict::kHolds;
  }
  return all_hold ? Verdict::kHolds : Verdict::kNotResolved;
}

}  // namespace

std::vector<Claim> evaluate_paper_claims(const std::vector<GroupStatistics>& groups,
                                         VerdictRule rule) {
  std::vector<double> apertures;
  for (const auto& g : groups) apertures.push_back(g.aperture);
  std::sort(apertures.begin(), apertures.end());
  apertures.erase(std::unique(apertures.begin(), apertures.end()), apertures.end());
  const double small = apertures.empty() ? 0 : apertures.front();
  const std::string at_small = " at D = " + format_double(small);

  std::vector<Claim> out;
  Claim dp{
      "disks-vs-polygons", "disks jam less than triangles to hexagons (J_15" + at_small + ")", {}};
  // Heptagons are the paper's own exception ("similar to disks"): they have their claim below.
  for (Shape p : {Shape::kTriangle, Shape::kSquare, Shape::kPentagon, Shape::kHexagon})
    dp.comparisons.push_back(compare(groups, Shape::kDisk, p, small, 15, rule));
  out.push_back(dp);

  // The paper's words: "a marked reduction in clogging if compared to squares, pentagons and
  // hexagons" (not heptagons, nor disks).
  Claim tp{"triangles-vs-polygons",
           "triangles jam less than squares, pentagons and hexagons (J_15 and J_50, every D)",
           {}};
  for (double d : apertures)
    for (int n : {15, 50})
      for (Shape p : {Shape::kSquare, Shape::kPentagon, Shape::kHexagon})
        tp.comparisons.push_back(compare(groups, Shape::kTriangle, p, d, n, rule));
  out.push_back(tp);

  Claim hd{"heptagons-vs-disks", "heptagons jam less than disks (J_15" + at_small + ")", {}};
  hd.comparisons.push_back(compare(groups, Shape::kHeptagon, Shape::kDisk, small, 15, rule));
  out.push_back(hd);

  // Squares > hexagons ~ pentagons > triangles > disks > heptagons (from most to least prone).
  Claim order{
      "j15-ordering",
      "J_15" + at_small + ": squares > hexagons ~ pentagons > triangles > disks > heptagons",
      {}};
  const std::pair<Shape, Shape> pairs[] = {
      {Shape::kHexagon, Shape::kSquare},   {Shape::kPentagon, Shape::kSquare},
      {Shape::kTriangle, Shape::kHexagon}, {Shape::kTriangle, Shape::kPentagon},
      {Shape::kDisk, Shape::kTriangle},    {Shape::kHeptagon, Shape::kDisk}};
  for (const auto& [less, more] : pairs)
    order.comparisons.push_back(compare(groups, less, more, small, 15, rule));
  out.push_back(order);

  for (Claim& c : out) c.verdict = combine(c.comparisons);
  return out;
}

std::string format_claims(const std::vector<Claim>& claims, VerdictRule rule) {
  std::string out;
  char buf[320];
  auto interval = [](const Proportion& p) {
    char b[64];
    if (p.trials == 0) return std::string("no data");
    std::snprintf(b, sizeof b, "%.3f [%.3f,%.3f] n=%lld", p.value, p.low, p.high,
                  static_cast<long long>(p.trials));
    return std::string(b);
  };
  for (const Claim& c : claims) {
    std::snprintf(buf, sizeof buf, "%-22s %s: %s\n", c.id.c_str(), verdict_name(c.verdict),
                  c.text.c_str());
    out += buf;
    for (const Comparison& k : c.comparisons) {
      std::string difference;
      if (rule == VerdictRule::kDifference) {
        char b[64];
        if (k.a.trials == 0 || k.b.trials == 0)
          std::snprintf(b, sizeof b, "%-24s  ", "no data");
        else
          std::snprintf(b, sizeof b, "%+.3f [%+.3f,%+.3f]  ", k.difference.value, k.difference.low,
                        k.difference.high);
        difference = b;
      }
      std::snprintf(buf, sizeof buf, "    J_%d D=%s  %-9s %-30s < %-9s %-30s %s%s\n", k.n,
                    format_double(k.aperture).c_str(), shape_name(k.less).c_str(),
                    interval(k.a).c_str(), shape_name(k.more).c_str(), interval(k.b).c_str(),
                    difference.c_str(), verdict_name(k.verdict));
      out += buf;
    }
  }
  return out;
}

}  // namespace clogbox

// The shapes of a study sweep against each other (study_shapes.h).
#include "clogbox/study_shapes.h"

#include <algorithm>
#include <cstdio>
#include <sstream>

#include "clogbox/number_format.h"

namespace clogbox {

std::vector<StudyShapeDifference> study_shape_differences(
    const std::string& arm, const std::string& sweep, const std::vector<GroupStatistics>& groups,
    const std::vector<int>& ns) {
  std::vector<StudyShapeDifference> out;
  for (size_t i = 0; i < groups.size(); ++i)
    for (size_t k = i + 1; k < groups.size(); ++k)
      for (int n : ns) {
        const GroupStatistics& a = groups[i];
        const GroupStatistics& b = groups[k];
        if (a.aperture != b.aperture || a.shape == b.shape) continue;
        const auto ja = a.summary.jamming.find(n), jb = b.summary.jamming.find(n);
        if (ja == a.summary.jamming.end() || jb == b.summary.jamming.end()) continue;
        if (ja->second.trials == 0 || jb->second.trials == 0) continue;
        StudyShapeDifference d;
        d.arm = arm;
        d.sweep = sweep;
        d.aperture = a.aperture;
        d.n = n;
        d.first = a.shape;
        d.second = b.shape;
        d.first_j = ja->second;
        d.second_j = jb->second;
        d.difference = newcombe_difference(d.first_j, d.second_j);
        out.push_back(d);
      }
  // By D, then the pairs in shape order, each with its N together.
  std::stable_sort(out.begin(), out.end(),
                   [](const StudyShapeDifference& x, const StudyShapeDifference& y) {
                     return x.aperture < y.aperture;
                   });
  return out;
}

std::string study_shapes_csv(const std::vector<StudyShapeDifference>& differences) {
  std::ostringstream os;
  os << "arm,sweep,aperture,N,first_shape,first_runs,first_J,second_shape,second_runs,second_J,"
        "difference,low,high\n";
  const auto d = format_double;
  for (const StudyShapeDifference& x : differences)
    os << x.arm << ',' << x.sweep << ',' << d(x.aperture) << ',' << x.n << ','
       << shape_name(x.first) << ',' << x.first_j.trials << ',' << d(x.first_j.value) << ','
       << shape_name(x.second) << ',' << x.second_j.trials << ',' << d(x.second_j.value) << ','
       << d(x.difference.value) << ',' << d(x.difference.low) << ',' << d(x.difference.high)
       << '\n';
  return os.str();
}

std::string study_shapes_table(const std::vector<StudyShapeDifference>& differences) {
  // The arm and sweep columns are as wide as their longest names (at most the buffer's bound).
  int arm_width = 3, sweep_width = 5;
  for (const StudyShapeDifference& x : differences) {
    arm_width = std::min(64, std::max(arm_width, static_cast<int>(x.arm.size())));
    sweep_width = std::min(64, std::max(sweep_width, static_cast<int>(x.sweep.size())));
  }
  std::string out =
      "shapes against each other: J_N(first) - J_N(second) over independent fills (95% Newcombe "
      "interval; apart: it excludes 0)\n";
  char buf[512];
  std::snprintf(buf, sizeof buf, "%-*s %-*s %5s %3s  %-9s %5s %4s  %-9s %5s %4s  %s\n", arm_width,
                "arm", sweep_width, "sweep", "D", "N", "first", "J_N", "n", "second", "J_N", "n",
                "difference [95%]");
  out += buf;
  for (const StudyShapeDifference& x : differences) {
    const bool apart = x.difference.low > 0 || x.difference.high < 0;
    std::snprintf(
        buf, sizeof buf,
        "%-*s %-*s %5s %3d  %-9s %5.3f %4lld  %-9s %5.3f %4lld  %+6.3f [%+6.3f,%+6.3f]%s\n",
        arm_width, x.arm.c_str(), sweep_width, x.sweep.c_str(), format_double(x.aperture).c_str(),
        x.n, shape_name(x.first).c_str(), x.first_j.value, static_cast<long long>(x.first_j.trials),
        shape_name(x.second).c_str(), x.second_j.value, static_cast<long long>(x.second_j.trials),
        x.difference.value, x.difference.low, x.difference.high, apart ? "  apart" : "");
    out += buf;
  }
  return out;
}

}  // namespace clogbox

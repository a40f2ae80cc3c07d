#include "reproduce_window.h"

#include <cstdio>
#include <map>

#include "clogbox/number_format.h"

namespace clogbox::cli {

std::vector<WindowCounts> window_counts(const std::vector<JournalRecord>& records) {
  std::map<std::pair<Shape, double>, WindowCounts> rows;
  for (const auto& r : records) {
    if (r.outcome == Outcome::kUnsettled) continue;
    WindowCounts& w = rows[{r.shape, r.aperture}];
    w.shape = r.shape;
    w.aperture = r.aperture;
    ++w.runs;
    if (r.window_ended_asleep)
      ++w.asleep;
    else if (r.window_ended_quiescent)
      ++w.quiescent;
    else
      ++w.full;
    w.mean_steps += static_cast<double>(r.discharge_steps);
  }
  std::vector<WindowCounts> out;
  for (auto& [key, w] : rows) {
    w.mean_steps /= static_cast<double>(w.runs);
    out.push_back(w);
  }
  return out;
}

std::string window_csv(const std::vector<WindowCounts>& rows) {
  std::string out =
      "shape,aperture,runs,ended_asleep,ended_quiescent,ended_full_window,mean_discharge_steps\n";
  for (const auto& w : rows)
    out += shape_name(w.shape) + "," + format_double(w.aperture) + "," + std::to_string(w.runs) +
           "," + std::to_string(w.asleep) + "," + std::to_string(w.quiescent) + "," +
           std::to_string(w.full) + "," + format_double(w.mean_steps) + "\n";
  return out;
}

std::string window_summary_line(const std::vector<WindowCounts>& rows) {
  int64_t runs = 0, asleep = 0, quiescent = 0, full = 0;
  for (const auto& w : rows) {
    runs += w.runs;
    asleep += w.asleep;
    quiescent += w.quiescent;
    full += w.full;
  }
  char buf[256];
  std::snprintf(buf, sizeof buf,
                "clog window: ended asleep in %lld of %lld runs (%.0f%%), by the quiescence "
                "shortcut in %lld, after the full clog timeout in %lld\n",
                static_cast<long long>(asleep), static_cast<long long>(runs),
                runs > 0 ? 100.0 * static_cast<double>(asleep) / static_cast<double>(runs) : 0.0,
                static_cast<long long>(quiescent), static_cast<long long>(full));
  return buf;
}

}  // namespace clogbox::cli

// Axis ranges and the data -> pixel mapping.
#include <algorithm>
#include <cmath>

#include "plot_internal.h"

namespace clogbox::render {

bool PixelRect::contains(Point p, float tolerance) const {
  return p.x >= x0 - tolerance && p.x <= x1 + tolerance && p.y >= y0 - tolerance &&
         p.y <= y1 + tolerance;
}

bool AxisMap::valid(double v) const {
  return std::isfinite(v) && (scale == AxisScale::kLinear || v > 0);
}

float AxisMap::map(double v) const {
  double t;
  if (scale == AxisScale::kLog)
    t = (std::log10(v) - std::log10(lo)) / (std::log10(hi) - std::log10(lo));
  else
    t = (v - lo) / (hi - lo);
  return static_cast<float>(px_lo + t * (static_cast<double>(px_hi) - px_lo));
}

namespace plot_detail {
namespace {

constexpr double kPad = 0.04;  // auto ends: 4% of the data span beyond the data

// The 1, 2, 5 x 10^k at or below v (down) or at or above it (up), for v > 0.
double snap_125(double v, bool down) {
  const double decade = std::pow(10.0, std::floor(std::log10(v)));
  const double steps[] = {1, 2, 5, 10};
  if (down) {
    double out = decade;
    for (double m : steps)
      if (m * decade <= v * (1 + 1e-12)) out = m * decade;
    return out;
  }
  for (double m : steps)
    if (m * decade >= v * (1 - 1e-12)) return m * decade;
  return 10 * decade;
}

}  // namespace

Range resolve_range(const Axis& axis, const std::vector<double>& values,
                    std::vector<std::string>& warnings, const char* axis_name) {
  const bool log = axis.scale == AxisScale::kLog;
  std::optional<double> fmin = axis.min, fmax = axis.max;
  auto usable = [&](std::optional<double>& end, const char* which) {
    if (!end) return;
    if (!std::isfinite(*end) || (log && !(*end > 0))) {
      warnings.push_back(std::string(axis_name) + " axis: fixed " + which + " must be finite" +
                         (log ? " and > 0 on a log axis" : "") + "; chosen from the data instead");
      end.reset();
    }
  };
  usable(fmin, "minimum");
  usable(fmax, "maximum");

  // Work in log10 space on a log axis so the padding is a fraction of the decades shown.
  auto fwd = [&](double v) { return log ? std::log10(v) : v; };
  auto inv = [&](double v) { return log ? std::pow(10.0, v) : v; };
  double lo, hi;
  if (values.empty()) {
    lo = 0;  // 0 .. 1 on a linear axis, 1 .. 10 on a log one
    hi = 1;
  } else {
    const auto [mn, mx] = std::minmax_element(values.begin(), values.end());
    lo = fwd(*mn);
    hi = fwd(*mx);
    if (hi == lo) {  // one value: a unit (or one decade) window around it
      lo -= 0.5;
      hi += 0.5;
    } else {
      const double pad = kPad * (hi - lo);
      lo -= pad;
      hi += pad;
    }
  }
  Range r{fmin ? *fmin : inv(lo), fmax ? *fmax : inv(hi)};
  // A log axis shorter than a decade would show one or two labels: its automatic ends go out to
  // the nearest 1, 2, 5 x 10^k, so at least two of those (usually three) are labelled.
  if (log && !values.empty() && r.hi < 10 * r.lo) {
    if (!fmin) r.lo = snap_125(r.lo, true);
    if (!fmax) r.hi = snap_125(r.hi, false);
  }
  if (!(r.hi > r.lo)) {
    warnings.push_back(std::string(axis_name) + " axis: empty range; widened");
    if (fmin && !fmax)
      r.hi = log ? r.lo * 10 : r.lo + 1;
    else
      r.lo = log ? r.hi / 10 : r.hi - 1;
  }
  return r;
}

std::vector<Tick> ticks_for(const Axis& axis, Range range) {
  if (!axis.categories.empty()) {
    std::vector<Tick> ticks;
    for (const auto& [value, label] : axis.categories)
      if (value >= range.lo && value <= range.hi) ticks.push_back({value, label, true});
    return ticks;
  }
  return axis.scale == AxisScale::kLog ? log_ticks(range.lo, range.hi)
                                       : linear_ticks(range.lo, range.hi, 5);
}

}  // namespace plot_detail
}  // namespace clogbox::render

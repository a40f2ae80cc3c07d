// Figure 2: the normalised avalanche size distribution at one aperture, with the fitted tails.
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "clogbox/render/figures.h"

namespace clogbox::render {
namespace {

constexpr int kTargetBins = 40;

std::string tail_label(const ShapeDistribution& d) {
  std::string name = shape_name(d.shape);
  if (!d.tail.ok) return name + ", no tail fit";
  char buf[96];
  // As many decimals as the error supports.
  const int decimals = d.tail.scale_error >= 2 ? 0 : 1;
  std::snprintf(buf, sizeof buf, ", s₀ = %.*f ± %.*f", decimals, d.tail.scale, decimals,
                d.tail.scale_error);
  return name + buf;
}

}  // namespace

ShapeDistribution make_shape_distribution(Shape shape,
                                          const std::vector<AvalancheSample>& avalanches,
                                          double bin_width) {
  ShapeDistribution d;
  d.shape = shape;
  d.avalanches = static_cast<int64_t>(avalanches.size());
  if (!(bin_width >= 1)) {
    int largest = 0;
    for (const auto& a : avalanches)
      if (!a.censored) largest = std::max(largest, a.s);
    bin_width = std::max(1.0, nice_number(static_cast<double>(largest) / kTargetBins, true));
  }
  d.bins = size_distribution(avalanches, Binning::kLinear, bin_width);
  d.tail = fit_exponential_tail(avalanches, default_tail_start(avalanches));
  return d;
}

Plot figure2_plot(const std::vector<ShapeDistribution>& shapes, double aperture) {
  Plot p;
  p.title = "Avalanche size distribution";
  p.x.title = "avalanche size s (grains)";
  p.y.title = "normalised nₛ";
  p.y.scale = AxisScale::kLog;
  std::vector<int64_t> counts;
  double lowest_data = INFINITY, lowest_fit_start = INFINITY;
  double highest_data = 0, highest_fit_start = 0;
  for (const auto& d : shapes) {
    counts.push_back(d.avalanches);
    Series s;
    s.label = tail_label(d);
    s.color = shape_color(d.shape);
    s.marker = shape_marker(d.shape);
    for (const auto& b : d.bins) {
      if (b.count == 0) continue;  // no point on a log axis
      s.x.push_back(b.centre);
      s.y.push_back(b.density);
      lowest_data = std::min(lowest_data, b.density);
      highest_data = std::max(highest_data, b.density);
    }
    const double last = d.bins.empty() ? 0 : d.bins.back().high - 1;
    p.series.push_back(std::move(s));
    if (d.tail.ok && last > d.tail.s_min) {
      // exp(-s/s0) is straight on a log-linear plot: its two ends draw it exactly.
      Series fit;
      fit.color = shape_color(d.shape);
      fit.marker.visible = false;
      fit.line = true;
      fit.affects_range = false;  // the axes follow the data; the clip trims the line
      fit.x = {static_cast<double>(d.tail.s_min), last};
      fit.y = {d.tail.density(d.tail.s_min), d.tail.density(last)};
      if (fit.y[0] > 0) {
        lowest_fit_start = std::min(lowest_fit_start, fit.y[0]);
        highest_fit_start = std::max(highest_fit_start, fit.y[0]);
      }
      p.series.push_back(std::move(fit));
    }
  }
  // With few avalanches a fit can start under the lowest bin (a long tail: one avalanche in a
  // wide bin) or over the highest, and would be clipped away whole: the axis reaches every fit's
  // start. Otherwise the range is the data's alone, as before.
  if (lowest_fit_start < lowest_data) p.y.min = lowest_fit_start / 2;
  if (highest_fit_start > highest_data) p.y.max = highest_fit_start * 2;
  char head[96];
  std::snprintf(head, sizeof head, "D = %.4g d, %s per shape", aperture,
                avalanche_count_text(counts).c_str());
  p.legend = LegendPosition::kBest;
  p.annotations = {head, "lines: exponential tails nₛ ~ exp(−s/s₀), maximum likelihood fits"};
  return p;
}

}  // namespace clogbox::render

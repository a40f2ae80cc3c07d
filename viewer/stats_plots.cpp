#include "stats_plots.h"

#include <algorithm>
#include <string>

#include "clogbox/render/figures.h"
#include "clogbox/render/style.h"

namespace clogbox::viewer {

namespace {

render::Color latest_color() { return render::Style{}.arch; }

std::string runs_note(const GroupStats& g) {
  std::string note = render::avalanche_count_text({static_cast<int64_t>(g.samples.size())});
  if (g.censored > 0) note += " (" + std::to_string(g.censored) + " censored)";
  if (g.unsettled > 0) note += ", " + std::to_string(g.unsettled) + " unsettled";
  return note;
}

// A vertical guide at x spanning [y0, y1] that does not stretch the axes. Its ends carry the
// latest-s marker: with a single bin the guide has no length, and the marker is what shows.
render::Series guide(const std::string& label, double x, double y0, double y1) {
  render::Series s;
  s.label = label;
  s.color = latest_color();
  s.marker.visible = true;
  s.marker.radius_px = 4.5f;
  s.line = true;
  s.affects_range = false;
  s.x = {x, x};
  s.y = {y0, y1};
  return s;
}

}  // namespace

render::Plot histogram_plot(const GroupStats& g) {
  render::Plot plot;
  plot.title = "n_s, " + g.label;
  plot.annotations = {runs_note(g)};
  // s = 0 (the arch was there when the aperture opened) has no place on a log axis: say so.
  int64_t zeros = 0;
  for (const auto& a : g.samples) zeros += a.s == 0 && !a.censored;
  if (zeros > 0) plot.annotations.push_back(std::to_string(zeros) + " with s = 0 not shown");
  plot.x = {"avalanche size s", render::AxisScale::kLog, std::nullopt, std::nullopt, {}};
  plot.y = {"n_s (normalised)", render::AxisScale::kLog, std::nullopt, std::nullopt, {}};
  render::Series bins;
  bins.color = kSeriesColor;
  bins.line = true;
  double lo = 0, hi = 0;
  for (const auto& b : g.histogram) {
    if (b.count <= 0) continue;  // an empty bin has no place on a log axis
    bins.x.push_back(b.centre);
    bins.y.push_back(b.density);
    lo = lo == 0 ? b.density : std::min(lo, b.density);
    hi = std::max(hi, b.density);
  }
  plot.series.push_back(bins);
  if (g.last_s > 0 && hi > 0)
    plot.series.push_back(
        guide("latest s = " + std::to_string(g.last_s) + (g.last_censored ? " (censored)" : ""),
              g.last_s, lo, hi));
  plot.legend = render::LegendPosition::kTopRight;
  return plot;
}

render::Plot jamming_plot(const GroupStats& g) {
  render::Plot plot;
  plot.title = "J_N, " + g.label;
  plot.annotations = {runs_note(g) + "; band: 95% Wilson"};
  // Padded past N = 1 and past 0 and 1: the first avalanches give steps at J = 0 and 1 from
  // N = 1 on, which must lie inside the frame, not on it.
  plot.x = {"N", render::AxisScale::kLog, kJammingAxisN[0], std::nullopt, {}};
  plot.y = {"J_N", render::AxisScale::kLinear, kJammingAxisJ[0], kJammingAxisJ[1], {}};
  render::Series j, low, high;
  j.label = "J_N";
  j.color = kSeriesColor;
  j.line = true;
  j.marker.visible = false;
  low = high = j;
  low.label = "";
  high.label = "";
  low.color = high.color = kBandColor;
  low.line_px = high.line_px = 1;
  // J_N is defined at integer N and jumps just above each observed s: drawn as a staircase
  // (flat from N to N + 1), not as ramps between the integers.
  auto stair = [](render::Series& s, double n, double y) {
    s.x.push_back(n);
    s.y.push_back(y);
    s.x.push_back(n + 1);
    s.y.push_back(y);
  };
  for (const auto& p : g.jamming) {
    stair(j, p.n, p.j.value);
    stair(low, p.n, p.j.low);
    stair(high, p.n, p.j.high);
  }
  plot.series = {low, high, j};
  // The current run's value: J_N at N = its s, on the curve.
  if (g.last_s > 0) {
    auto it = std::find_if(g.jamming.begin(), g.jamming.end(),
                           [&](const JPoint& p) { return p.n == g.last_s; });
    if (it != g.jamming.end()) {
      render::Series now;
      now.label = "latest s = " + std::to_string(g.last_s);
      now.color = latest_color();
      now.x = {static_cast<double>(it->n)};
      now.y = {it->j.value};
      plot.series.push_back(now);
    }
  }
  plot.legend = render::LegendPosition::kBottomRight;
  return plot;
}

}  // namespace clogbox::viewer

// The statistics plots with the first avalanches: laid out, every step of J_N and the latest-s
// marks lie inside the axes (not on the frame), and the latest-s legend entries carry a mark.
#include <gtest/gtest.h>

#include "avalanche_log.h"
#include "clogbox/render/plot.h"
#include "stats_plots.h"

using namespace clogbox;
using namespace clogbox::viewer;

namespace {

RunResult clog_of(int s) {
  RunResult r;
  r.outcome = Outcome::kClogged;
  r.s = s;
  r.arch.grains.assign(3, 0);
  return r;
}

// Strictly inside: at least `margin` pixels from every side of the frame.
bool well_inside(const render::PixelRect& axes, render::Point p, float margin) {
  return p.x >= axes.x0 + margin && p.x <= axes.x1 - margin && p.y >= axes.y0 + margin &&
         p.y <= axes.y1 - margin;
}

render::PlotLayout lay_out(const render::Plot& plot) {
  render::DrawList list;
  return render::layout_plot_into(plot, {0, 0, 480, 320}, render::default_plot_style(480, 320),
                                  list);
}

}  // namespace

TEST(StatsPlotsFirstAvalanches, OneToThreeAvalanchesAreInsideTheFrame) {
  for (const std::vector<int>& sizes : {std::vector<int>{5}, {1}, {1, 4}, {2, 2, 9}}) {
    Config cfg;
    AvalancheLog log;
    for (int s : sizes) log.record(cfg, clog_of(s));
    const GroupStats& g = *log.group(cfg);
    const render::Plot j = jamming_plot(g);
    const render::PlotLayout jl = lay_out(j);
    ASSERT_EQ(j.series.size(), 4u) << sizes.size();  // low, high, J_N, latest
    for (size_t k = 2; k < 4; ++k)
      for (const render::Point& p : jl.points[k])
        EXPECT_TRUE(well_inside(jl.axes, p, 2))
            << "J_N series " << k << " point (" << p.x << ", " << p.y << ") with " << sizes.size()
            << " avalanches, axes " << jl.axes.x0 << ".." << jl.axes.x1;
    EXPECT_TRUE(j.series[3].marker.visible);
    EXPECT_EQ(j.series[3].label, "latest s = " + std::to_string(sizes.back()));

    const render::Plot h = histogram_plot(g);
    const render::PlotLayout hl = lay_out(h);
    ASSERT_EQ(h.series.size(), 2u);
    const render::Series& latest = h.series[1];
    // The guide's mark: visible in the legend and on the axes even when it has no length.
    EXPECT_TRUE(latest.marker.visible);
    ASSERT_FALSE(hl.points[1].empty());
    for (const render::Point& p : hl.points[1]) EXPECT_TRUE(well_inside(hl.axes, p, 2));
    ASSERT_EQ(hl.legend.size(), 1u);
    EXPECT_EQ(hl.legend[0].label, latest.label);
  }
}

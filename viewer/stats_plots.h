// The statistics panel's two plots as render::Plot data (the shared plot layout draws them, as it
// draws the headless figures): the normalised n_s histogram on log axes and J_N against N with its
// 95% Wilson band, each marking the most recent avalanche. Pure data; unit-tested.
#pragma once

#include "avalanche_log.h"
#include "clogbox/render/plot.h"

namespace clogbox::viewer {

render::Plot histogram_plot(const GroupStats& stats);
render::Plot jamming_plot(const GroupStats& stats);

// Colours shared by both plots (the arch red marks the latest avalanche, as on the silo).
inline constexpr render::Color kSeriesColor{0.13f, 0.35f, 0.70f, 1};
inline constexpr render::Color kBandColor{0.55f, 0.68f, 0.88f, 1};

}  // namespace clogbox::viewer

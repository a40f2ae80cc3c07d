// The statistics panel's two plots as render::Plot data (the shared plot layout draws them, as it
// draws the headless figures): the normalised n_s histogram on log axes and J_N against N with its
// 95% Wilson band, each marking the most recent avalanche. Pure data; unit-tested.
#pragma once

#include "avalanche_log.h"
#include "clogbox/render/plot.h"

namespace clogbox::viewer {

render::Plot histogram_plot(const GroupStats& stats);
render::Plot jamming_plot(const GroupStats& stats);
// The J_N axes' fixed ends: N from just below 1, J from just below 0 to just above 1.
inline constexpr double kJammingAxisN[1] = {0.8};
inline constexpr double kJammingAxisJ[2] = {-0.05, 1.05};

// Colours shared by both plots (the arch red marks the latest avalanche, as on the silo).
inline constexpr render::Color kSeriesColor{0.13f, 0.35f, 0.70f, 1};
inline constexpr render::Color kBandColor{0.55f, 0.68f, 0.88f, 1};

}  // namespace clogbox::viewer

// Flags of reproduce and plot that change the figures: their apertures, montage shapes, N, and
// picture sizes. Applied over the preset's (or reproduce.json's) settings.
#pragma once

#include <CLI/CLI.hpp>
#include <string>
#include <vector>

#include "figures_write.h"
#include "reproduce_preset.h"

namespace clogbox::cli {

// Flags that change the figure settings, shared by reproduce and plot.
struct FigureFlags {
  double figure2_aperture = -1;  // < 0: not given
  double montage_aperture = -1;
  std::string montage_shapes;
  std::vector<int> ns;
  std::string figure2_size, figure3_size, montage_size;  // "WxH"; empty: the defaults
  int supersample = 0;                                   // 0: the default
  std::string format;                                    // "png", "svg"; empty: png
  void add_to(CLI::App& app);
  void apply(FigureSettings& settings) const;  // throws UsageError for bad values
  void apply(FigureSizes& sizes) const;        // likewise
};

}  // namespace clogbox::cli

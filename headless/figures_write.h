// Writes the reproduced figures of a sweep into a directory, from journal records alone (PNG, or
// with FigureSizes::svg the same drawings as SVG: figure2.svg, figure3.svg, figure1_montage.svg):
//   figure2.png + figure2.csv   normalised n_s at the D nearest figure2_aperture, with the tails
//   figure3.png + figure3.csv   J_N(D) of every shape with 95% Wilson bars, one panel per N
//   figure1_montage.png         one clog per montage shape, rebuilt from its seed (needs the
//                               batch manifest for the configuration)
//   figures_layout.json         the axes and legend rectangles of figures 2 and 3, in pixels
// Shared by `clogbox reproduce` (after the sweep) and `clogbox plot` (journals only).
#pragma once

#include <cstdio>
#include <optional>
#include <string>
#include <vector>

#include "clogbox/batch.h"
#include "clogbox/journal.h"
#include "reproduce_preset.h"

namespace clogbox::cli {

struct FigureSizes {
  int figure2_width = 1200, figure2_height = 900;  // talk-slide size (plot.h's reference size)
  int figure3_width = 2000, figure3_height = 900;  // two panels side by side
  int montage_width = 1800, montage_height = 800;
  int supersample = 3;
  bool svg = false;  // SVG files instead of PNGs
};

struct FigureJob {
  std::string dir;  // where the files go
  std::vector<JournalRecord> records;
  std::optional<BatchManifest> manifest;  // without it there is no montage
  FigureSettings settings;
  std::vector<std::string> notes;  // extra lines on every figure (e.g. "shard 0/3 only")
  FigureSizes sizes;
  // Where to say what takes time (the montage replays whole avalanches: a minute at the paper's
  // size); nullptr for silence.
  std::FILE* log = nullptr;
};

struct FiguresWritten {
  std::vector<std::string> files;     // paths written
  std::vector<std::string> warnings;  // what could not be drawn, and why
};

// Throws std::runtime_error when a file cannot be written or no off-screen context exists.
FiguresWritten write_figures(const FigureJob& job);

}  // namespace clogbox::cli

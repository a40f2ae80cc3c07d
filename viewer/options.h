// The viewer's command line: the shared configuration flags (one per Config field, from the
// engine's field table, plus --config FILE) and the viewer's own switches for automated checks.
// Parsing is separate from the window so a bad value is reported (exit 2) before any GL exists.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "clogbox/config.h"
#include "clogbox/replay.h"

namespace clogbox::viewer {

// When --screenshot is taken.
enum class ShotWhen {
  kSettling,     // the grains are falling (a little after the fill)
  kSettled,      // the packing has come to rest
  kTapping,      // tap protocol: the box is half-way through a tap (displaced the most)
  kDischarging,  // some grains have passed
  kEnd           // the run's verdict (clog, discharge, ...)
};

struct ViewerOptions {
  Config config;
  bool auto_open = false;                     // open the aperture as soon as the silo has settled
  bool auto_mode = false;                     // start in Auto
  std::string screenshot;                     // save the whole window here (PNG) ...
  ShotWhen screenshot_when = ShotWhen::kEnd;  // ... at this moment
  int screenshot_runs = 1;       // with kEnd: once this many runs have a verdict (Auto)
  bool exit_after_clog = false;  // exit once the run has a verdict (and the screenshot is saved)
  bool exit_after_screenshot = false;
  bool advanced_open = false;   // start with the advanced settings (the modelling knobs) open
  std::string save_view;        // also save the view alone (the S key's PNG) at that moment
  bool zoom_aperture = false;   // start with the camera on the aperture
  std::string colour = "arch";  // grain colouring: arch, speed, contacts
  int window_width = 1600, window_height = 1000;
  double timeout = 0;  // wall seconds before giving up (0 = never), for CI
  bool start_paused = false;
  bool profile = false;  // print frame and simulation timings once a second
  // --replay DIR: the directory's runs (read at parse time, so a bad one is exit 2) and the
  // journal line to replay first; --exit-after-replay prints the verdict and exits 0 / 1.
  std::shared_ptr<const ReplayDirectory> replay;
  size_t replay_record = 0;
  bool exit_after_replay = false;
};

struct ParseResult {
  bool exit = false;  // stop now with `code` (help, version or a usage error)
  int code = 0;       // 0 for --help, 2 for a bad command line
  std::string message;
};

// Parses argv into `options`; every configuration value goes through validate().
ParseResult parse_options(int argc, const char* const* argv, ViewerOptions& options);

}  // namespace clogbox::viewer

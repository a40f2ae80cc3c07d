// The viewer's UI state between frames: the parameter editor, the simulation thread, the camera,
// the look, the speed setting and the one-shot requests the keyboard and buttons make.
#pragma once

#include <memory>
#include <string>

#include "clogbox/render/style.h"
#include "options.h"
#include "params.h"
#include "sim_runner.h"
#include "view_control.h"

namespace clogbox::viewer {

enum class SpeedMode { kStepsPerFrame, kRealTime, kMax };

struct App {
  explicit App(const ViewerOptions& opts)
      : options(opts), editor(opts.config), runner(opts.config) {}

  ViewerOptions options;
  ParamEditor editor;
  SimRunner runner;
  ViewControl view;
  render::Style style;

  SpeedMode speed_mode = SpeedMode::kMax;
  int steps_per_frame = 20;
  float real_time_factor = 1.0f;
  double step_debt = 0;  // fractional steps owed in real-time mode
  bool running = true;
  bool open_when_settled = false;
  float auto_hold = 0.75f;  // s a verdict stays on screen in Auto

  bool save_view_requested = false;
  std::string save_view_path;  // where Save PNG writes; empty: a name from shape, D, run, phase
  std::string ui_message;      // what the UI itself refused or did ("saved view.png")

  // Commands, shared by buttons and keys.
  void new_fill();
  void open_aperture();
  void perturb();  // unclog protocol, after a clog
  void toggle_run();
  void step();
  void reset();
  void toggle_auto(bool currently_on);
  void set_open_when_settled(bool on);
};

}  // namespace clogbox::viewer

// The viewer's UI state between frames: the parameter editor, the simulation thread, the camera,
// the look, the speed setting and the one-shot requests the keyboard and buttons make.
#pragma once

#include <memory>
#include <string>

#include "clogbox/render/style.h"
#include "options.h"
#include "params.h"
#include "replay_table.h"
#include "sim_runner.h"
#include "view_control.h"

namespace clogbox::viewer {

enum class SpeedMode { kStepsPerFrame, kRealTime, kMax };

struct App {
  explicit App(const ViewerOptions& opts)
      : options(opts), editor(opts.config), runner(opts.config) {
    if (opts.replay) replay_table = std::make_unique<ReplayTable>(opts.replay);
  }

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

  // --replay: the directory's runs, the journal line on screen, and whether the parameter panel
  // is locked to its configuration (until "copy into a new silo").
  std::unique_ptr<ReplayTable> replay_table;
  std::optional<size_t> replay_record;
  bool params_locked = false;
  bool scroll_to_replay = true;  // bring the replayed row into the table's view once

  // Commands, shared by buttons and keys.
  void new_fill();
  void open_aperture();
  void perturb();  // unclog protocol, after a clog
  void toggle_run();
  void step();
  void reset();
  void toggle_auto(bool currently_on);
  void set_open_when_settled(bool on);
  // Replays journal line `record` of the table's directory; next/previous row of the table.
  void replay(size_t record);
  void replay_next(int delta);
  // The replayed run's configuration becomes an editable draft (New fill starts a silo of it).
  void copy_into_new_silo();
};

}  // namespace clogbox::viewer

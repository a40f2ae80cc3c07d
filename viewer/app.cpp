#include "app.h"

namespace clogbox::viewer {

void App::new_fill() {
  auto config = editor.applicable();
  if (!config) {
    ui_message = "New fill refused: fix the values in red first";
    return;
  }
  ui_message.clear();
  runner.post([c = *config](Session& s) { return s.new_fill(c); }, /*fills=*/true);
  // The point of a new fill is to watch the grains fall.
  running = true;
  runner.set_running(true);
}

void App::open_aperture() {
  // Only a valid draft carries its aperture / clog timeout to the silo; an invalid one is never
  // applied, and the silo opens with the values it has.
  const bool valid = editor.valid();
  ui_message = valid ? "" : "opened with the silo's own D: the draft has values in red";
  runner.post([draft = editor.draft(), valid](Session& s) {
    return s.open_aperture(valid ? draft : s.running_config());
  });
  running = true;
  runner.set_running(true);
}

void App::perturb() {
  ui_message.clear();
  runner.post([](Session& s) { return s.perturb(); });
  running = true;
  runner.set_running(true);
}

void App::toggle_run() {
  running = !running;
  runner.set_running(running);
}

void App::step() {
  running = false;
  runner.set_running(false);
  runner.step_once();
}

void App::reset() {
  ui_message.clear();
  runner.post([](Session& s) {
    s.reset();
    return std::string();
  });
}

void App::toggle_auto(bool currently_on) {
  if (currently_on) {
    runner.post([](Session& s) { return s.set_auto(false, s.running_config()); });
    return;
  }
  auto config = editor.applicable();
  if (!config) {
    ui_message = "Auto refused: fix the values in red first";
    return;
  }
  ui_message.clear();
  runner.post([c = *config](Session& s) { return s.set_auto(true, c); }, /*fills=*/true);
  running = true;
  runner.set_running(true);
}

void App::set_open_when_settled(bool on) {
  open_when_settled = on;
  runner.post([on](Session& s) {
    s.set_open_when_settled(on);
    return std::string();
  });
}

void App::replay(size_t record) {
  if (!replay_table) return;
  const ReplayTarget target =
      replay_target(replay_table->directory(), replay_table->directory().records.at(record));
  replay_record = record;
  scroll_to_replay = true;
  params_locked = true;
  editor = ParamEditor(target.config);
  ui_message.clear();
  // Rebuilding the avalanche settles the fill first: the UI says "filling" meanwhile.
  runner.post([target](Session& s) { return s.start_replay(target); }, /*fills=*/true);
  running = true;
  runner.set_running(true);
}

void App::replay_next(int delta) {
  if (!replay_table) return;
  if (auto next = replay_table->neighbour(replay_record, delta)) replay(*next);
}

void App::copy_into_new_silo() {
  params_locked = false;
  ui_message = "the replayed run's configuration is now an editable draft: New fill starts it";
}

}  // namespace clogbox::viewer

#include <imgui.h>

#include "clogbox/protocol.h"
#include "panels.h"

namespace clogbox::viewer {

namespace {

// Continues the current row when the button fits, else starts a new one: narrow windows and
// large UI scales wrap the row instead of cutting buttons off.
void same_line_if_fits(const char* next_label) {
  const ImGuiStyle& style = ImGui::GetStyle();
  const float w = ImGui::CalcTextSize(next_label).x + 2 * style.FramePadding.x;
  const float right = ImGui::GetWindowPos().x + ImGui::GetWindowContentRegionMax().x;
  if (ImGui::GetItemRectMax().x + style.ItemSpacing.x + w <= right) ImGui::SameLine();
}

bool button(const char* label, const char* key_hint, bool enabled = true) {
  ImGui::BeginDisabled(!enabled);
  const bool pressed = ImGui::Button(label);
  ImGui::EndDisabled();
  if (key_hint && ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled))
    ImGui::SetTooltip("key: %s", key_hint);
  return pressed;
}

}  // namespace

namespace {

// The buttons and the auto mode: what the silo does next.
void draw_actions(App& app, const Snapshot& snap) {
  const Phase phase = snap.status.phase;
  const bool can_open =
      snap.status.has_silo && (phase == Phase::kSettled || phase == Phase::kSettling);

  if (button("New fill", "N")) app.new_fill();
  same_line_if_fits("Open aperture");
  if (button("Open aperture", "O", can_open)) app.open_aperture();
  const char* run_label = app.running ? "Pause" : "Run";
  same_line_if_fits(run_label);
  if (button(run_label, "space")) app.toggle_run();
  same_line_if_fits("Step");
  if (button("Step", nullptr)) app.step();
  const bool sequence = protocol_info(snap.running.protocol).avalanche_sequence;
  if (sequence) {
    same_line_if_fits("Perturb");
    if (button("Perturb", "P", snap.status.can_perturb)) app.perturb();
    if (ImGui::IsItemHovered())
      ImGui::SetTooltip(
          "remove the grains in line of sight of the aperture (highlighted), "
          "reinject them at the top and start the next avalanche");
  }
  same_line_if_fits("Reset");
  if (button("Reset", nullptr)) app.reset();
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("drop the silo and the recorded avalanches");

  bool auto_on = snap.status.auto_mode;
  if (ImGui::Checkbox("Auto (A)", &auto_on)) app.toggle_auto(!auto_on);
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip(sequence
                          ? "avalanche after avalanche: after each clog, hold it (line of sight "
                            "highlighted), perturb and go on; refill once the fill's sequence "
                            "is done"
                          : "avalanche after avalanche: refill, settle, open, clog, record, "
                            "repeat");
  same_line_if_fits("open once settled  ");
  bool open_settled = app.open_when_settled;
  if (ImGui::Checkbox("open once settled", &open_settled)) app.set_open_when_settled(open_settled);
  if (snap.status.auto_mode) {
    ImGui::SetNextItemWidth(ImGui::GetContentRegionAvail().x * 0.4f);
    if (ImGui::SliderFloat("hold each verdict (s)", &app.auto_hold, 0, 3, "%.2f"))
      app.runner.set_auto_hold(app.auto_hold);
  }
}

// How fast the simulation runs against the UI.
void draw_speed(App& app, const Snapshot& snap) {
  ImGui::Separator();
  ImGui::TextUnformatted("speed");
  int mode = static_cast<int>(app.speed_mode);
  ImGui::RadioButton("steps/frame", &mode, static_cast<int>(SpeedMode::kStepsPerFrame));
  ImGui::SameLine();
  ImGui::RadioButton("x real time", &mode, static_cast<int>(SpeedMode::kRealTime));
  ImGui::SameLine();
  ImGui::RadioButton("max", &mode, static_cast<int>(SpeedMode::kMax));
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("as fast as the simulation thread can step");
  app.speed_mode = static_cast<SpeedMode>(mode);
  ImGui::SetNextItemWidth(ImGui::GetContentRegionAvail().x * 0.6f);
  if (app.speed_mode == SpeedMode::kStepsPerFrame)
    ImGui::SliderInt("steps per frame", &app.steps_per_frame, 1, 500, "%d",
                     ImGuiSliderFlags_Logarithmic);
  else if (app.speed_mode == SpeedMode::kRealTime)
    ImGui::SliderFloat("x real time", &app.real_time_factor, 0.01f, 20.0f, "%.2f",
                       ImGuiSliderFlags_Logarithmic);
  ImGui::PushTextWrapPos(0);
  ImGui::TextDisabled("simulation: %.0f steps/s = %.2f x real time; UI %.0f fps",
                      snap.steps_per_second, snap.steps_per_second * snap.running.dt(),
                      ImGui::GetIO().Framerate);
  ImGui::PopTextWrapPos();
}

// What the silo view shows, and its PNG.
void draw_view(App& app, const Snapshot& snap) {
  ImGui::Separator();
  ImGui::TextUnformatted("view");
  int framing = static_cast<int>(app.view.framing());
  if (ImGui::RadioButton("whole silo", framing == static_cast<int>(Framing::kSilo)))
    app.view.show_silo();
  ImGui::SameLine();
  if (ImGui::RadioButton("aperture", framing == static_cast<int>(Framing::kAperture)))
    app.view.show_aperture();
  ImGui::SameLine();
  ImGui::BeginDisabled();
  ImGui::RadioButton("free", framing == static_cast<int>(Framing::kFree));
  ImGui::EndDisabled();
  if (ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled))
    ImGui::SetTooltip("wheel zooms, drag pans; R resets to the whole silo");
  int colour = static_cast<int>(app.style.color);
  ImGui::TextUnformatted("colour");
  ImGui::SameLine();
  ImGui::RadioButton("plain", &colour, static_cast<int>(render::ColorMode::kPlain));
  ImGui::SameLine();
  ImGui::RadioButton("speed", &colour, static_cast<int>(render::ColorMode::kSpeed));
  ImGui::SameLine();
  ImGui::RadioButton("contacts", &colour, static_cast<int>(render::ColorMode::kContacts));
  app.style.color = static_cast<render::ColorMode>(colour);
  if (button("Save PNG", "S: the view, drawn as the headless snapshots", snap.has_frame))
    app.save_view_requested = true;
}

}  // namespace

void draw_controls_panel(App& app, const Snapshot& snap) {
  draw_actions(app, snap);
  draw_speed(app, snap);
  draw_view(app, snap);
}

}  // namespace clogbox::viewer

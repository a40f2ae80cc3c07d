#include <imgui.h>

#include <algorithm>
#include <set>
#include <string>

#include "clogbox/config.h"
#include "clogbox/config_io.h"
#include "clogbox/number_format.h"
#include "clogbox/protocol.h"
#include "panels.h"

namespace clogbox::viewer {

ImVec4 error_colour() { return ImVec4(1.0f, 0.35f, 0.30f, 1.0f); }

namespace {

// One edited field: the widget, then its state. Invalid: red frame and the reason under it.
// Changed but not yet in the running silo: a marker saying when it takes effect.
template <class Widget>
void field(App& app, const char* name, const std::set<std::string>& changed, Widget&& widget) {
  const auto error = app.editor.error_for(name);
  if (error) {
    ImGui::PushStyleColor(ImGuiCol_FrameBg, ImVec4(0.55f, 0.10f, 0.10f, 1));
    ImGui::PushStyleColor(ImGuiCol_Text, error_colour());
  }
  widget();
  if (error) ImGui::PopStyleColor(2);
  if (changed.count(name)) {
    ImGui::SameLine();
    const bool on_open = field_takes(name) == Takes::kNextOpen;
    ImGui::TextColored(ImVec4(1.0f, 0.8f, 0.3f, 1), on_open ? "(next Open)" : "(New fill)");
    if (ImGui::IsItemHovered())
      ImGui::SetTooltip(on_open ? "The settled packing does not depend on this: it applies when "
                                  "the aperture is next opened."
                                : "This changes the packing: it applies on New fill.");
  }
  if (error) {
    ImGui::PushTextWrapPos(0);
    ImGui::TextColored(error_colour(), "%s", error->c_str());
    ImGui::PopTextWrapPos();
  }
}

bool combo_shape(Shape& shape) {
  bool changed = false;
  if (ImGui::BeginCombo("shape", shape_name(shape).c_str())) {
    for (Shape s : all_shapes()) {
      if (ImGui::Selectable(shape_name(s).c_str(), s == shape)) {
        shape = s;
        changed = true;
      }
    }
    ImGui::EndCombo();
  }
  return changed;
}

bool combo_criterion(SizeCriterion& c) {
  bool changed = false;
  if (ImGui::BeginCombo("size criterion", criterion_name(c).c_str())) {
    for (auto v :
         {SizeCriterion::kArea, SizeCriterion::kCircumdiameter, SizeCriterion::kPerimeter}) {
      if (ImGui::Selectable(criterion_name(v).c_str(), v == c)) {
        c = v;
        changed = true;
      }
    }
    ImGui::EndCombo();
  }
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip(
        "area: every shape has the disk's area; circumdiameter: 2 R = d; "
        "perimeter: the disk's perimeter");
  return changed;
}

bool combo_protocol(Protocol& p) {
  bool changed = false;
  if (ImGui::BeginCombo("protocol", protocol_name(p).c_str())) {
    for (const ProtocolInfo& v : protocols()) {
      if (ImGui::Selectable(v.name, v.id == p)) {
        p = v.id;
        changed = true;
      }
      if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", v.summary);
    }
    ImGui::EndCombo();
  }
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", protocol_info(p).summary);
  return changed;
}

// A number field of the engine's field table, edited through its text form (so the viewer needs
// no per-field code); the tooltip is the table's help line.
void number_field_input(Config& c, const std::string& name) {
  const ConfigFieldInfo* info = find_config_field(name);
  if (!info) return;
  const std::string text = get_config_field(c, name);
  if (info->type == FieldType::kInteger) {
    int v = static_cast<int>(parse_int(text).value_or(0));
    if (ImGui::InputInt(name.c_str(), &v, 1, 10)) set_config_field(c, name, std::to_string(v));
  } else {
    double v = parse_double(text).value_or(0);
    if (ImGui::InputDouble(name.c_str(), &v, 0, 0, "%.4g"))
      set_config_field(c, name, format_double(v));
  }
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", info->help.c_str());
}

// The protocol and, under it, only the parameters that protocol reads (from the protocol list).
void protocol_fields(App& app, Config& c, const std::set<std::string>& changed) {
  field(app, "protocol", changed, [&] { combo_protocol(c.protocol); });
  ImGui::Indent();
  for (const std::string& name : protocol_info(c.protocol).fields)
    field(app, name.c_str(), changed, [&] { number_field_input(c, name); });
  ImGui::Unindent();
}

// The knobs the paper leaves open, each drawn from the engine's field table: a combo of its names.
void choice_fields(App& app, Config& c, const std::set<std::string>& changed) {
  for (const char* name :
       {"walls", "sleep", "settle-rule", "fill", "warm-starting", "continuous", "reference-face"}) {
    const ConfigFieldInfo* info = find_config_field(name);
    if (!info) continue;
    field(app, name, changed, [&] {
      const std::string current = get_config_field(c, name);
      if (ImGui::BeginCombo(name, current.c_str())) {
        for (const std::string& choice : info->choices)
          if (ImGui::Selectable(choice.c_str(), choice == current))
            set_config_field(c, name, choice);
        ImGui::EndCombo();
      }
      if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", info->help.c_str());
    });
  }
  field(app, "restitution-threshold", changed, [&] {
    ImGui::InputDouble("restitution threshold", &c.restitution_threshold, 0.01, 0.1, "%.3g");
    if (ImGui::IsItemHovered())
      ImGui::SetTooltip(
          "no bounce below this closing speed, in sqrt(g d); negative: Box2D's 1 d/s");
  });
  field(app, "polygon-skin", changed, [&] {
    ImGui::InputDouble("polygon skin (d)", &c.polygon_skin, 0.005, 0.05, "%.3g");
    if (ImGui::IsItemHovered())
      ImGui::SetTooltip("Box2D's rounding of polygons and walls; stock 0.01 of its length unit");
  });
  field(app, "block-solver-limit", changed, [&] {
    ImGui::InputDouble("block solver limit", &c.block_solver_limit, 10, 100, "%.4g");
    const ConfigFieldInfo* info = find_config_field("block-solver-limit");  // its help, once
    if (info && ImGui::IsItemHovered()) ImGui::SetTooltip("%s", info->help.c_str());
  });
  field(app, "position-tolerance", changed, [&] {
    ImGui::InputDouble("position tolerance", &c.position_tolerance, 0.5, 0.5, "%.3g");
    const ConfigFieldInfo* info = find_config_field("position-tolerance");
    if (info && ImGui::IsItemHovered()) ImGui::SetTooltip("%s", info->help.c_str());
  });
}

}  // namespace

void draw_params_panel(App& app, const Snapshot& snap) {
  Config& c = app.editor.draft();
  const auto changed_list = app.editor.pending(snap.running);
  const std::set<std::string> changed(changed_list.begin(), changed_list.end());
  // --replay: the run's own configuration, read-only until it is copied into a new silo.
  if (app.params_locked) {
    ImGui::TextWrapped("the replayed run's configuration (%s/batch.json), read-only",
                       app.replay_table ? app.replay_table->directory().dir.c_str() : "");
    if (ImGui::Button("copy into a new silo")) app.copy_into_new_silo();
  }
  const bool locked = app.params_locked;
  if (locked) ImGui::BeginDisabled();
  ImGui::PushItemWidth(ImGui::GetContentRegionAvail().x * 0.5f);

  field(app, "shape", changed, [&] { combo_shape(c.shape); });
  field(app, "criterion", changed, [&] { combo_criterion(c.criterion); });
  field(app, "aperture", changed,
        [&] { ImGui::InputDouble("aperture D (d)", &c.aperture, 0.1, 0.5, "%.3g"); });
  field(app, "friction", changed,
        [&] { ImGui::InputDouble("friction mu", &c.friction, 0.05, 0.1, "%.3g"); });
  field(app, "restitution", changed,
        [&] { ImGui::InputDouble("restitution e", &c.restitution, 0.01, 0.1, "%.3g"); });
  field(app, "grains", changed, [&] { ImGui::InputInt("grains N", &c.grains, 50, 500); });
  field(app, "width", changed,
        [&] { ImGui::InputDouble("silo width W (d)", &c.width, 1, 10, "%.4g"); });
  field(app, "height", changed,
        [&] { ImGui::InputDouble("silo height H (d)", &c.height, 5, 50, "%.4g"); });
  field(app, "seed", changed, [&] {
    const uint64_t one = 1;
    ImGui::InputScalar("seed", ImGuiDataType_U64, &c.seed, &one);
  });
  field(app, "clog-timeout", changed,
        [&] { ImGui::InputDouble("clog timeout (s)", &c.clog_timeout, 0.5, 1, "%.3g"); });
  protocol_fields(app, c, changed);

  ImGui::SetNextItemOpen(app.options.advanced_open, ImGuiCond_Once);
  if (ImGui::TreeNode("advanced")) {
    field(app, "grain-size", changed,
          [&] { ImGui::InputDouble("grain size d (m)", &c.grain_size, 0.001, 0.01, "%.4g"); });
    field(app, "dt-factor", changed, [&] {
      ImGui::InputDouble("time step (tau)", &c.dt_factor, 0.005, 0.01, "%.4g");
      if (ImGui::IsItemHovered()) ImGui::SetTooltip("dt = factor x sqrt(d/g)");
    });
    field(app, "velocity-iterations", changed,
          [&] { ImGui::InputInt("velocity iterations", &c.velocity_iterations); });
    field(app, "position-iterations", changed,
          [&] { ImGui::InputInt("position iterations", &c.position_iterations); });
    ImGui::TextDisabled("dt = %.3g s, tau = %.3g s", c.dt(), c.tau());
    ImGui::Separator();
    ImGui::TextDisabled("modelling choices (docs/fidelity.md)");
    choice_fields(app, c, changed);
    ImGui::TreePop();
  }
  ImGui::PopItemWidth();

  // Errors of fields the panel does not show (cross-field rules) still block applying.
  for (const auto& e : app.editor.errors()) {
    const bool shown = std::any_of(panel_fields().begin(), panel_fields().end(),
                                   [&](const FieldInfo& f) { return e.field == f.field; });
    if (!shown) ImGui::TextColored(error_colour(), "%s: %s", e.field.c_str(), e.message.c_str());
  }
  const std::string note = app.editor.pending_note(snap.running);
  if (!note.empty()) {
    ImGui::PushTextWrapPos(0);
    ImGui::TextColored(ImVec4(1.0f, 0.8f, 0.3f, 1), "%s", note.c_str());
    ImGui::PopTextWrapPos();
  }
  if (!app.editor.valid()) ImGui::TextColored(error_colour(), "values in red are not applied");
  if (ImGui::Button("revert to the silo's values")) app.editor.draft() = snap.running;
  if (locked) ImGui::EndDisabled();
}

}  // namespace clogbox::viewer

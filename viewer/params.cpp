#include "params.h"

#include "clogbox/config_io.h"

namespace clogbox::viewer {

const std::vector<FieldInfo>& panel_fields() {
  static const std::vector<FieldInfo> fields = {
      {"shape", Takes::kNewFill},
      {"criterion", Takes::kNewFill},
      {"aperture", Takes::kNextOpen},
      {"friction", Takes::kNewFill},
      {"restitution", Takes::kNewFill},
      {"grains", Takes::kNewFill},
      {"width", Takes::kNewFill},
      {"height", Takes::kNewFill},
      {"seed", Takes::kNewFill},
      {"clog-timeout", Takes::kNextOpen},
      {"grain-size", Takes::kNewFill},
      {"dt-factor", Takes::kNewFill},
      {"velocity-iterations", Takes::kNewFill},
      {"position-iterations", Takes::kNewFill},
      // The protocol and its parameters shape the whole sequence of a fill (taps change the
      // packing; avalanches per fill end the unclog sequence): a new silo.
      {"protocol", Takes::kNewFill},
      {"avalanches", Takes::kNewFill},
      {"taps", Takes::kNewFill},
      {"tap-intensity", Takes::kNewFill},
      {"tap-duration", Takes::kNewFill},
      // Modelling choices (docs/fidelity.md): all of them shape the packing.
      {"walls", Takes::kNewFill},
      {"sleep", Takes::kNewFill},
      {"settle-rule", Takes::kNewFill},
      {"fill", Takes::kNewFill},
      {"warm-starting", Takes::kNewFill},
      {"continuous", Takes::kNewFill},
      {"restitution-threshold", Takes::kNewFill},
      {"polygon-skin", Takes::kNewFill},
      {"block-solver-limit", Takes::kNewFill},
      {"position-tolerance", Takes::kNewFill},
      {"reference-face", Takes::kNewFill},
  };
  return fields;
}

Takes field_takes(std::string_view field) {
  for (const auto& f : panel_fields())
    if (field == f.field) return f.takes;
  return Takes::kNewFill;  // anything not listed is conservative: a new silo
}

// Every field whose text differs, from the engine's own field table: nothing can be missed.
std::vector<std::string> changed_fields(const Config& a, const Config& b) {
  return config_differences(a, b);
}

ParamEditor::ParamEditor(const Config& initial) : draft_(initial) {}

std::optional<std::string> ParamEditor::error_for(std::string_view field) const {
  std::string joined;
  for (const auto& e : errors()) {
    if (e.field != field) continue;
    if (!joined.empty()) joined += "; ";
    joined += e.message;
  }
  if (joined.empty()) return std::nullopt;
  return joined;
}

std::optional<Config> ParamEditor::applicable() const {
  if (!valid()) return std::nullopt;
  return draft_;
}

bool ParamEditor::needs_new_fill(const Config& running) const {
  for (const auto& f : pending(running))
    if (field_takes(f) == Takes::kNewFill) return true;
  return false;
}

std::string ParamEditor::pending_note(const Config& running) const {
  const auto changed = pending(running);
  if (changed.empty()) return "";
  std::string fill, open;
  for (const auto& f : changed) {
    std::string& list = field_takes(f) == Takes::kNewFill ? fill : open;
    if (!list.empty()) list += ", ";
    list += f;
  }
  std::string note;
  if (!fill.empty()) note += "changed " + fill + ": takes effect on New fill";
  if (!open.empty()) {
    if (!note.empty()) note += "; ";
    note += "changed " + open + ": takes effect on the next Open";
  }
  if (!valid()) note += " (once the values in red are fixed)";
  return note;
}

}  // namespace clogbox::viewer

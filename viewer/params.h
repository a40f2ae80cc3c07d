// The parameters panel's model: a draft Config the user edits, checked by the engine's validate()
// on every change, and the rule for when an edit takes effect. No GL, no ImGui: unit-tested.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "clogbox/config.h"

namespace clogbox::viewer {

// When an edited value reaches the simulation.
enum class Takes {
  kNextOpen,  // discharge-only values (aperture, clog timeout): the settled packing does not
              // depend on them, so they apply when the aperture is next opened
  kNewFill    // everything that shapes the packing: applies on "New fill"
};

// The fields the panel edits, by validate()'s field names, and when each takes effect.
struct FieldInfo {
  const char* field;
  Takes takes;
};
const std::vector<FieldInfo>& panel_fields();
Takes field_takes(std::string_view field);

// The fields (validate()'s names) whose values differ between two configurations.
std::vector<std::string> changed_fields(const Config& a, const Config& b);

class ParamEditor {
 public:
  explicit ParamEditor(const Config& initial);

  Config& draft() { return draft_; }
  const Config& draft() const { return draft_; }

  // Every validation error of the draft (recomputed on each call: the draft changes under us).
  std::vector<ConfigError> errors() const { return validate(draft_); }
  bool valid() const { return errors().empty(); }
  // The reasons a field is invalid, joined by "; " (nothing when it is fine).
  std::optional<std::string> error_for(std::string_view field) const;

  // The draft, only when it validates: the one way a value leaves the panel.
  std::optional<Config> applicable() const;

  // What the user has changed relative to the running silo's configuration, and what it needs.
  std::vector<std::string> pending(const Config& running) const {
    return changed_fields(draft_, running);
  }
  bool needs_new_fill(const Config& running) const;
  // One line for the panel: "" when nothing is pending.
  std::string pending_note(const Config& running) const;

 private:
  Config draft_;
};

}  // namespace clogbox::viewer

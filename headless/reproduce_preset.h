// The presets of `clogbox reproduce` (assets/reproduce/NAME.json): a sweep (shapes, apertures,
// runs), config overrides over the paper's defaults, and how the figures are made. Found next to
// the executable or in the source tree, so an installed program and a build directory both work.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "clogbox/config.h"

namespace clogbox::cli {

// What the figures show, beyond the journal: kept in DIR/reproduce.json so `clogbox plot DIR`
// re-makes exactly the figures `reproduce` made.
struct FigureSettings {
  double figure2_aperture = 3.5;  // the D of Figure 2 (the sweep's nearest D is used)
  double montage_aperture = 3.5;  // the D of the Figure 1 montage (nearest D of the sweep)
  std::string montage_shapes = "triangle,square,pentagon";
  std::vector<int> ns = {15, 50};  // the N of Figure 3's panels
  std::string note;                // what the preset reduced, printed on every figure
};

struct Preset {
  std::string name;  // "quick"
  std::string path;  // the file it was read from
  std::string description;
  std::string shapes;     // as --shapes takes them
  std::string apertures;  // as --apertures takes them
  int64_t runs = 0;
  // sweep.precision and sweep.min_runs: the preset's --precision H and --min-runs M (none: off,
  // or the default pilot); flags given to reproduce win. The batch checks the values.
  std::optional<double> precision;
  std::optional<int64_t> min_runs;
  std::string config_json = "{}";  // the overrides of the paper's defaults, a JSON object
  FigureSettings figures;
};

// The directories searched for presets, in order: beside the executable (installed:
// ../share/clogbox/reproduce; build tree: the source's assets/reproduce through
// CLOGBOX_SOURCE_DIR), existing ones only.
std::vector<std::string> preset_directories();

// `name_or_path` is a preset name ("quick") or a path to a preset file. Throws UsageError naming
// `flag`, the presets found and where, when there is no such preset or it is malformed.
Preset load_preset(const std::string& name_or_path, const std::string& flag = "--preset");
Preset parse_preset(const std::string& text, const std::string& source);

// The config of a preset: the paper's defaults with the preset's overrides.
Config preset_config(const Preset& preset);

// DIR/reproduce.json: the preset's name and description, and the figure settings.
std::string reproduce_info_json(const Preset& preset, const FigureSettings& figures);
// The figure settings of a reproduce.json (defaults for absent keys). Throws UsageError.
FigureSettings figure_settings_from_json(const std::string& text, const std::string& source);

}  // namespace clogbox::cli

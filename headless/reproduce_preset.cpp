#include "reproduce_preset.h"

#include <algorithm>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>

#include "clogbox/config_io.h"
#include "clogbox/file_io.h"
#include "usage_error.h"

namespace clogbox::cli {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

std::string executable_dir() {
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  return ec ? std::string() : exe.parent_path().string();
}

std::string read_text(const std::string& path) {
  std::optional<std::string> text = read_file(path);
  if (!text) throw UsageError("--preset: cannot read " + path);
  return std::move(*text);
}

std::vector<std::string> presets_in(const std::string& dir) {
  std::vector<std::string> names;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec))
    if (e.path().extension() == ".json") names.push_back(e.path().stem().string());
  std::sort(names.begin(), names.end());
  return names;
}

// A key's value of the type it must have, or a UsageError naming the file, the key and the type
// (nlohmann's own "type_error.302: type must be string" names neither).
std::string shown(const json& v) {
  std::string text = v.is_array() ? "an array" : v.is_object() ? "an object" : v.dump();
  return text.size() > 40 ? text.substr(0, 37) + "..." : text;
}
[[noreturn]] void wrong_type(const std::string& source, const std::string& key, const char* wanted,
                             const json& v) {
  throw UsageError(source + ": key '" + key + "' must be " + wanted + ", not " + shown(v));
}
std::string string_at(const json& v, const std::string& source, const std::string& key) {
  if (!v.is_string()) wrong_type(source, key, "a string", v);
  return v.get<std::string>();
}
double number_at(const json& v, const std::string& source, const std::string& key) {
  if (!v.is_number()) wrong_type(source, key, "a number", v);
  return v.get<double>();
}
int64_t integer_at(const json& v, const std::string& source, const std::string& key, int64_t lo,
                   int64_t hi) {
  if (!v.is_number_integer()) wrong_type(source, key, "an integer", v);
  // Unsigned first: a value above INT64_MAX must not wrap into range.
  const bool above = v.is_number_unsigned() && v.get<uint64_t>() > uint64_t(hi);
  if (above || v.get<int64_t>() < lo || v.get<int64_t>() > hi)
    throw UsageError(source + ": key '" + key + "': " + v.dump() +
                     "; allowed: " + std::to_string(lo) + " to " + std::to_string(hi));
  return v.get<int64_t>();
}

FigureSettings figures_from(const json& j, const std::string& source) {
  FigureSettings f;
  if (!j.is_object()) throw UsageError(source + ": \"figures\" must be an object");
  for (const auto& [key, v] : j.items()) {
    const std::string name = "figures." + key;
    if (key == "figure2_aperture") {
      f.figure2_aperture = number_at(v, source, name);
    } else if (key == "montage_aperture") {
      f.montage_aperture = number_at(v, source, name);
    } else if (key == "montage_shapes") {
      f.montage_shapes = string_at(v, source, name);
    } else if (key == "ns") {
      if (!v.is_array()) wrong_type(source, name, "an array of integers", v);
      f.ns.clear();
      for (const auto& n : v) f.ns.push_back(int(integer_at(n, source, name, 1, 1000000000)));
    } else if (key == "note") {
      f.note = string_at(v, source, name);
    } else {
      throw UsageError(source + ": unknown key figures." + key +
                       "; allowed: figure2_aperture, montage_aperture, montage_shapes, ns, note");
    }
  }
  for (int n : f.ns)
    if (n < 1) throw UsageError(source + ": figures.ns: " + std::to_string(n) + " is not >= 1");
  return f;
}

json figures_to(const FigureSettings& f) {
  return {{"figure2_aperture", f.figure2_aperture},
          {"montage_aperture", f.montage_aperture},
          {"montage_shapes", f.montage_shapes},
          {"ns", f.ns},
          {"note", f.note}};
}

}  // namespace

std::vector<std::string> preset_directories() {
  std::vector<std::string> candidates;
  const std::string exe = executable_dir();
  if (!exe.empty()) {
    candidates.push_back(exe + "/../share/clogbox/reproduce");
    candidates.push_back(exe + "/assets/reproduce");
  }
  candidates.push_back(std::string(CLOGBOX_SOURCE_DIR) + "/assets/reproduce");
  std::vector<std::string> found;
  for (const auto& c : candidates) {
    std::error_code ec;
    if (!fs::is_directory(c, ec)) continue;
    const std::string canon = fs::weakly_canonical(c, ec).string();
    if (std::find(found.begin(), found.end(), canon) == found.end()) found.push_back(canon);
  }
  return found;
}

Preset parse_preset(const std::string& text, const std::string& source) {
  Preset p;
  p.path = source;
  try {
    const json j = json::parse(text);
    if (!j.is_object()) throw UsageError(source + ": a preset is a JSON object");
    for (const auto& [key, v] : j.items()) {
      if (key == "description") {
        p.description = string_at(v, source, key);
      } else if (key == "sweep") {
        if (!v.is_object()) wrong_type(source, key, "an object", v);
        for (const auto& [k, s] : v.items()) {
          if (k == "shapes")
            p.shapes = string_at(s, source, "sweep." + k);
          else if (k == "apertures")
            p.apertures = string_at(s, source, "sweep." + k);
          else if (k == "runs")
            p.runs = integer_at(s, source, "sweep." + k, 1, 100000000);
          else if (k == "precision")
            p.precision = number_at(s, source, "sweep." + k);
          else if (k == "min_runs")
            p.min_runs = integer_at(s, source, "sweep." + k, 1, 100000000);
          else
            throw UsageError(source + ": unknown key sweep." + k +
                             "; allowed: shapes, apertures, runs, precision, min_runs");
        }
      } else if (key == "config") {
        p.config_json = v.dump();
      } else if (key == "figures") {
        p.figures = figures_from(v, source);
      } else {
        throw UsageError(source + ": unknown key " + key +
                         "; allowed: description, sweep, config, figures");
      }
    }
  } catch (const json::exception& e) {
    throw UsageError(source + ": " + e.what());
  }
  if (p.shapes.empty() || p.apertures.empty() || p.runs < 1)
    throw UsageError(source + ": sweep needs shapes, apertures and runs >= 1");
  // Malformed config overrides are reported now, naming the preset file.
  try {
    (void)config_from_json(p.config_json, source + " (config)");
  } catch (const ConfigFileError& e) {
    throw UsageError(e.what());
  }
  return p;
}

Preset load_preset(const std::string& name_or_path, const std::string& flag) {
  std::error_code ec;
  const bool is_path =
      name_or_path.find('/') != std::string::npos || fs::path(name_or_path).extension() == ".json";
  if (is_path) {
    if (!fs::is_regular_file(name_or_path, ec))
      throw UsageError(flag + ": no preset file " + name_or_path);
    Preset p = parse_preset(read_text(name_or_path), name_or_path);
    p.name = fs::path(name_or_path).stem().string();
    return p;
  }
  const auto dirs = preset_directories();
  std::string listing;
  for (const auto& dir : dirs) {
    const std::string file = dir + "/" + name_or_path + ".json";
    if (fs::is_regular_file(file, ec)) {
      Preset p = parse_preset(read_text(file), file);
      p.name = name_or_path;
      return p;
    }
    std::string names;
    for (const auto& n : presets_in(dir)) names += (names.empty() ? "" : ", ") + n;
    listing += "; in " + dir + ": " + (names.empty() ? "none" : names);
  }
  if (dirs.empty())
    listing = "; no preset directory found (looked beside the executable and in " +
              std::string(CLOGBOX_SOURCE_DIR) + "/assets/reproduce)";
  throw UsageError(flag + ": no preset named '" + name_or_path + "'" + listing +
                   " (or give the path of a preset file)");
}

Config preset_config(const Preset& preset) {
  try {
    return config_from_json(preset.config_json, preset.path + " (config)");
  } catch (const ConfigFileError& e) {
    throw UsageError(e.what());
  }
}

std::string reproduce_info_json(const Preset& preset, const FigureSettings& figures) {
  json j = {{"preset", preset.name},
            {"preset_file", preset.path},
            {"description", preset.description},
            {"figures", figures_to(figures)}};
  return j.dump(2) + "\n";
}

FigureSettings figure_settings_from_json(const std::string& text, const std::string& source) {
  try {
    const json j = json::parse(text);
    if (!j.contains("figures")) return {};
    return figures_from(j.at("figures"), source);
  } catch (const json::exception& e) {
    throw UsageError(source + ": " + e.what());
  }
}

}  // namespace clogbox::cli

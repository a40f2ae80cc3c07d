// The field table behind every config flag and config-file key, and JSON config files.
#include "clogbox/config_io.h"

#include <algorithm>
#include <charconv>
#include <cstdint>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <variant>

#include "clogbox/file_io.h"
#include "clogbox/number_format.h"
#include "clogbox/protocol.h"

namespace clogbox {

namespace {

// A field that is one of a few names (an enum): get and set by the name's index in `choices`.
struct ChoiceMember {
  int (*get)(const Config&);
  void (*set)(Config&, int);
};

using Member =
    std::variant<double Config::*, int Config::*, uint64_t Config::*, bool Config::*,
                 Shape Config::*, SizeCriterion Config::*, Protocol Config::*, ChoiceMember>;

// The ChoiceMember of an enum member whose values are 0, 1, ... in the order of its names.
template <typename E, E Config::*M>
ChoiceMember choice_of() {
  return {[](const Config& c) { return static_cast<int>(c.*M); },
          [](Config& c, int i) { c.*M = static_cast<E>(i); }};
}

struct Field {
  ConfigFieldInfo info;
  Member member;
};

// One row per settable field; names are validate()'s field names.
const std::vector<Field>& fields() {
  using F = FieldType;
  static const std::vector<Field> table = {
      {{"shape", F::kShape, "grain shape: " + shape_names_joined()}, &Config::shape},
      {{"criterion", F::kCriterion, "polygon size criterion: area, circumdiameter, perimeter"},
       &Config::criterion},
      {{"grains", F::kInteger, "number of grains N"}, &Config::grains},
      {{"density", F::kReal, "material density, kg/m^2"}, &Config::density},
      {{"friction", F::kReal, "Coulomb friction coefficient, grain-grain and grain-wall"},
       &Config::friction},
      {{"restitution", F::kReal, "restitution coefficient, 0 to 1"}, &Config::restitution},
      {{"grain-size", F::kReal, "disk diameter d in metres (the length unit)"},
       &Config::grain_size},
      {{"gravity", F::kReal, "gravity, m/s^2 (along -y)"}, &Config::gravity},
      {{"width", F::kReal, "silo width W, in d"}, &Config::width},
      {{"height", F::kReal, "silo height H, in d"}, &Config::height},
      {{"aperture", F::kReal, "aperture width D, in d"}, &Config::aperture},
      {{"dt-factor", F::kReal, "time step in units of sqrt(d/g)"}, &Config::dt_factor},
      {{"velocity-iterations", F::kInteger, "Box2D velocity iterations per step"},
       &Config::velocity_iterations},
      {{"position-iterations", F::kInteger, "Box2D position iterations per step"},
       &Config::position_iterations},
      {{"protocol", F::kProtocol, "avalanche protocol: refill, unclog, tap"}, &Config::protocol},
      {{"clog-timeout", F::kReal, "seconds with no grain passing that end a run"},
       &Config::clog_timeout},
      {{"settle-speed", F::kReal, "settled when every grain is slower, units of sqrt(g d)"},
       &Config::settle_speed},
      {{"settle-min-time", F::kReal, "seconds of settling before the check starts"},
       &Config::settle_min_time},
      {{"settle-max-time", F::kReal, "seconds after which a run is recorded unsettled"},
       &Config::settle_max_time},
      {{"max-discharge-time", F::kReal, "seconds after which a discharge is a timeout"},
       &Config::max_discharge_time},
      {{"quiescence-shortcut", F::kBool, "end the clog window once every grain is quiescent"},
       &Config::quiescence_shortcut},
      {{"quiescence-speed", F::kReal, "quiescence threshold, units of sqrt(g d)"},
       &Config::quiescence_speed},
      {{"quiescence-time", F::kReal, "seconds every grain must stay quiescent"},
       &Config::quiescence_time},
      {{"avalanches", F::kInteger, "unclog protocol: avalanches per fill"}, &Config::avalanches},
      {{"taps", F::kInteger, "tap protocol: number of taps before opening"}, &Config::taps},
      {{"tap-intensity", F::kReal, "tap protocol: peak acceleration, units of g"},
       &Config::tap_intensity},
      {{"tap-duration", F::kReal, "tap protocol: half-sine pulse length, s"},
       &Config::tap_duration},
      {{"walls", F::kChoice, "walls, base and aperture edges as Box2D shapes", {"edge", "box"}},
       choice_of<WallModel, &Config::walls>()},
      {{"sleep", F::kChoice, "let Box2D put resting grains to sleep", {"off", "on"}},
       choice_of<bool, &Config::sleep>()},
      {{"settle-rule",
        F::kChoice,
        "when settling ends: max speed, mean kinetic energy, asleep",
        {"speed", "energy", "asleep"}},
       choice_of<SettleRule, &Config::settle_rule>()},
      {{"fill",
        F::kChoice,
        "initial placement: in the box, a 2H column, or dropped in layers",
        {"box", "column", "layers"}},
       choice_of<FillMode, &Config::fill>()},
      {{"warm-starting", F::kChoice, "Box2D warm starting of contact impulses", {"off", "on"}},
       choice_of<bool, &Config::warm_starting>()},
      {{"continuous", F::kChoice, "Box2D continuous collision against the walls", {"off", "on"}},
       choice_of<bool, &Config::continuous>()},
      {{"restitution-threshold", F::kReal,
        "no bounce below this closing speed, sqrt(g d); negative: Box2D's 1 d/s"},
       &Config::restitution_threshold},
      {{"polygon-skin", F::kReal, "Box2D's rounding skin of polygons and walls, in d"},
       &Config::polygon_skin},
      {{"block-solver-limit", F::kReal,
        "a two-point contact worse conditioned than this is solved at one point; 1000: Box2D "
        "2.4's own, 100: Box2D 2.1's"},
       &Config::block_solver_limit},
      {{"reference-face",
        F::kChoice,
        "how Box2D picks a polygon contact's face: global (2.3 on), hill-climb (2.1, 2.2)",
        {"global", "hill-climb"}},
       choice_of<ReferenceFace, &Config::reference_face>()},
      {{"position-tolerance", F::kReal,
        "Box2D's position solver stops once no contact overlaps by more than this many linear "
        "slops; 3: Box2D 2.4's own, 1.5: Box2D 2.1's"},
       &Config::position_tolerance},
      {{"seed", F::kUnsigned, "seed of a run, or base seed of a batch"}, &Config::seed},
  };
  return table;
}

const Field* find_field(std::string_view name) {
  for (const auto& f : fields())
    if (f.info.name == name) return &f;
  return nullptr;
}

std::string quoted(std::string_view text) {
  // Appending (not "'" + std::string) dodges a GCC 12 -Wrestrict false positive.
  std::string out;
  out.reserve(text.size() + 2);
  out += '\'';
  out.append(escape_control(text));  // a message stays on one line
  out += '\'';
  return out;
}

}  // namespace

namespace {

// The whole of `text` as a T, or nothing: no leading or trailing junk, no empty text.
template <typename T>
std::optional<T> parse_number(std::string_view text) {
  T v{};
  // from_chars rejects a leading '+', which people type; accept it by hand.
  if (!text.empty() && text.front() == '+') text.remove_prefix(1);
  auto res = std::from_chars(text.data(), text.data() + text.size(), v);
  if (text.empty() || res.ec != std::errc() || res.ptr != text.data() + text.size())
    return std::nullopt;
  return v;
}

}  // namespace

std::optional<double> parse_double(std::string_view text) { return parse_number<double>(text); }
std::optional<int64_t> parse_int(std::string_view text) { return parse_number<int64_t>(text); }
std::optional<uint64_t> parse_uint(std::string_view text) { return parse_number<uint64_t>(text); }

const std::vector<ConfigFieldInfo>& config_fields() {
  static const std::vector<ConfigFieldInfo> infos = [] {
    std::vector<ConfigFieldInfo> v;
    for (const auto& f : fields()) v.push_back(f.info);
    return v;
  }();
  return infos;
}

const ConfigFieldInfo* find_config_field(std::string_view name) {
  const Field* f = find_field(name);
  return f ? &f->info : nullptr;
}

std::optional<std::string> set_config_field(Config& config, std::string_view name,
                                            std::string_view text) {
  const Field* f = find_field(name);
  if (!f) return "unknown setting " + quoted(name);
  const std::string v = quoted(text);
  struct Setter {
    Config& c;
    std::string_view text;
    const std::string& v;
    const std::vector<std::string>& choices;
    std::optional<std::string> operator()(ChoiceMember m) const {
      std::string allowed;
      for (size_t i = 0; i < choices.size(); ++i) {
        if (text == choices[i]) {
          m.set(c, int(i));
          return std::nullopt;
        }
        allowed += (i ? ", " : "") + choices[i];
      }
      return v + " is not one of: " + allowed;
    }
    std::optional<std::string> operator()(double Config::*m) const {
      auto x = parse_double(text);
      if (!x) return v + " is not a number";
      c.*m = *x;
      return std::nullopt;
    }
    std::optional<std::string> operator()(int Config::*m) const {
      auto x = parse_int(text);
      if (!x || *x < INT32_MIN || *x > INT32_MAX) return v + " is not an integer";
      c.*m = static_cast<int>(*x);
      return std::nullopt;
    }
    std::optional<std::string> operator()(uint64_t Config::*m) const {
      auto x = parse_uint(text);
      if (!x) return v + " is not an integer from 0 to 18446744073709551615";
      c.*m = *x;
      return std::nullopt;
    }
    std::optional<std::string> operator()(bool Config::*m) const {
      if (text == "true" || text == "1" || text == "on" || text == "yes") {
        c.*m = true;
      } else if (text == "false" || text == "0" || text == "off" || text == "no") {
        c.*m = false;
      } else {
        return v + " is not a boolean; allowed: true, false";
      }
      return std::nullopt;
    }
    std::optional<std::string> operator()(Shape Config::*m) const {
      auto x = parse_shape(text);
      if (!x) return "unknown shape " + v + "; allowed: " + shape_names_joined();
      c.*m = *x;
      return std::nullopt;
    }
    std::optional<std::string> operator()(SizeCriterion Config::*m) const {
      auto x = parse_criterion(text);
      if (!x) return "unknown criterion " + v + "; allowed: area, circumdiameter, perimeter";
      c.*m = *x;
      return std::nullopt;
    }
    std::optional<std::string> operator()(Protocol Config::*m) const {
      auto x = parse_protocol(text);
      if (!x) return "unknown protocol " + v + "; allowed: " + protocol_names_joined();
      c.*m = *x;
      return std::nullopt;
    }
  };
  return std::visit(Setter{config, text, v, f->info.choices}, f->member);
}

std::string get_config_field(const Config& config, std::string_view name) {
  const Field* f = find_field(name);
  if (!f) return "";
  struct Getter {
    const Config& c;
    const std::vector<std::string>& choices;
    std::string operator()(ChoiceMember m) const { return choices.at(size_t(m.get(c))); }
    std::string operator()(double Config::*m) const { return format_double(c.*m); }
    std::string operator()(int Config::*m) const { return std::to_string(c.*m); }
    std::string operator()(uint64_t Config::*m) const { return std::to_string(c.*m); }
    std::string operator()(bool Config::*m) const { return c.*m ? "true" : "false"; }
    std::string operator()(Shape Config::*m) const { return shape_name(c.*m); }
    std::string operator()(SizeCriterion Config::*m) const { return criterion_name(c.*m); }
    std::string operator()(Protocol Config::*m) const { return protocol_name(c.*m); }
  };
  return std::visit(Getter{config, f->info.choices}, f->member);
}

std::string config_to_json(const Config& config, int indent) {
  nlohmann::ordered_json j = nlohmann::ordered_json::object();
  for (const auto& f : fields()) {
    std::visit(
        [&](auto m) {
          if constexpr (std::is_same_v<decltype(m), ChoiceMember>) {
            j[f.info.name] = get_config_field(config, f.info.name);
          } else {
            using T = std::remove_cvref_t<decltype(config.*m)>;
            if constexpr (std::is_same_v<T, Shape> || std::is_same_v<T, SizeCriterion> ||
                          std::is_same_v<T, Protocol>)
              j[f.info.name] = get_config_field(config, f.info.name);
            else
              j[f.info.name] = config.*m;
          }
        },
        f.member);
  }
  return j.dump(indent);
}

Config config_from_json(std::string_view text, const std::string& source, const Config& base) {
  nlohmann::json j;
  // The key being read, so that a value the reader refuses (1e400 overflows a double) is named.
  std::string last_key;
  const auto track_key = [&last_key](int depth, nlohmann::json::parse_event_t event,
                                     nlohmann::json& parsed) {
    if (event == nlohmann::json::parse_event_t::key && depth == 1 && parsed.is_string())
      last_key = parsed.get<std::string>();
    return true;
  };
  // nlohmann's messages start with their own "[json.exception.parse_error.101] "; keep the rest.
  const auto reason = [](const std::exception& e) {
    std::string what = e.what();
    auto pos = what.find("] ");
    return pos == std::string::npos ? what : what.substr(pos + 2);
  };
  try {
    j = nlohmann::json::parse(text.begin(), text.end(), track_key);
  } catch (const nlohmann::json::parse_error& e) {
    throw ConfigFileError(source + ": not valid JSON: " + reason(e));
  } catch (const nlohmann::json::exception& e) {
    throw ConfigFileError(source + (last_key.empty() ? "" : ": key '" + last_key + "'") + ": " +
                          reason(e));
  }
  if (!j.is_object()) throw ConfigFileError(source + ": must be a JSON object of settings");
  Config c = base;
  for (const auto& [key, value] : j.items()) {
    const Field* f = find_field(key);
    if (!f) throw ConfigFileError(source + ": unknown key '" + key + "'; allowed keys: see --help");
    auto wrong = [&](const char* wanted) {
      // An array or object is named, not printed: dump() recurses, and a value nested a million
      // deep would overflow the stack.
      std::string shown = value.is_array()    ? "an array"
                          : value.is_object() ? "an object"
                                              : value.dump();
      if (shown.size() > 40) shown = shown.substr(0, 37) + "...";  // a long string
      return ConfigFileError(source + ": key '" + key + "' must be " + wanted + ", not " + shown);
    };
    std::optional<std::string> err;
    switch (f->info.type) {
      case FieldType::kReal:
        if (!value.is_number()) throw wrong("a number");
        err = set_config_field(c, key, format_double(value.get<double>()));
        break;
      case FieldType::kInteger:
        if (!value.is_number_integer()) throw wrong("an integer");
        err = set_config_field(c, key, value.dump());  // exact, even beyond 64 bits signed
        break;
      case FieldType::kUnsigned:
        if (!value.is_number_unsigned()) throw wrong("a non-negative integer");
        err = set_config_field(c, key, std::to_string(value.get<uint64_t>()));
        break;
      case FieldType::kBool:
        if (!value.is_boolean()) throw wrong("true or false");
        err = set_config_field(c, key, value.get<bool>() ? "true" : "false");
        break;
      default:
        if (!value.is_string()) throw wrong("a string");
        err = set_config_field(c, key, value.get<std::string>());
        break;
    }
    if (err) throw ConfigFileError(source + ": key '" + key + "': " + *err);
  }
  return c;
}

Config load_config_file(const std::string& path, const Config& base) {
  // A directory opens as a stream that reads nothing: said so, not "not valid JSON".
  if (std::error_code ec; std::filesystem::is_directory(path, ec))
    throw ConfigFileError(path + ": is a directory; a config file is a JSON object of settings");
  const std::optional<std::string> text = read_file(path);
  if (!text) throw ConfigFileError(path + ": cannot read the config file");
  return config_from_json(*text, path, base);
}

void name_config_file(std::vector<ConfigError>& errors, const std::string& path,
                      const Config& from_file, const std::vector<std::string>& flag_fields) {
  const auto in_file = config_differences(Config{}, from_file);
  const auto has = [](const std::vector<std::string>& v, const std::string& f) {
    return std::find(v.begin(), v.end(), f) != v.end();
  };
  for (auto& e : errors)
    if (has(in_file, e.field) && !has(flag_fields, e.field))
      e.field = path + ": key '" + e.field + "'";
}

std::vector<std::string> config_differences(const Config& a, const Config& b) {
  std::vector<std::string> out;
  for (const auto& f : fields())
    if (get_config_field(a, f.info.name) != get_config_field(b, f.info.name))
      out.push_back(f.info.name);
  return out;
}

}  // namespace clogbox

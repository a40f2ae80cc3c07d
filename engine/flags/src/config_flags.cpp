// The configuration flags, generated from the field table so a new Config field gets its flag,
// its config-file key and its help line in one place (engine/src/config_io.cpp).
#include "clogbox/flags/config_flags.h"

#include <algorithm>

#include "clogbox/config_io.h"

namespace clogbox::flags {

bool ConfigOptions::was_set(std::string_view field) const {
  return std::any_of(overrides.begin(), overrides.end(),
                     [&](const auto& o) { return o.first == field; });
}

CLI::Validator integer_in(int64_t lo, int64_t hi) {
  return CLI::Validator(
      [lo, hi](std::string& text) { return check_integer_text(text, lo, hi).value_or(""); }, "");
}

CLI::Validator real_in(double lo, double hi) {
  return CLI::Validator(
      [lo, hi](std::string& text) { return check_real_text(text, lo, hi).value_or(""); }, "");
}

CLI::Validator non_empty_list(const std::string& allowed) {
  return CLI::Validator(
      [allowed](std::string& text) {
        return text.find_first_not_of(" \t") == std::string::npos
                   ? "'" + text + "' is an empty list; allowed: " + allowed +
                         " (leave the flag out for its default)"
                   : std::string();
      },
      "");
}

std::string choices_text(const std::vector<std::string>& choices) {
  std::string out;
  for (const auto& c : choices) out += (out.empty() ? "" : "|") + c;
  return out;
}

namespace {

// --flag[=VALUE] and --no-flag[=VALUE], VALUE read as a config file's (true, false, ...), applied
// in the order given. Two flags, not CLI11's "--flag,!--no-flag": that one converts
// --no-flag=VALUE with std::stoll and throws on a bad VALUE.
void add_bool_flags(CLI::App& app, ConfigOptions& options, const ConfigFieldInfo& field,
                    const std::string& help) {
  for (const bool negated : {false, true}) {
    app.add_option((negated ? "--no-" : "--") + field.name,
                   [&options, name = field.name, negated](const CLI::results_t& results) {
                     for (const auto& text : results) {
                       Config scratch;  // the text is valid: the check below ran first
                       set_config_field(scratch, name, text);
                       const bool on = get_config_field(scratch, name) == "true";
                       options.overrides.emplace_back(name, on != negated ? "true" : "false");
                     }
                     return true;
                   },
                   negated ? "the opposite of --" + field.name : help)
        ->expected(0)
        ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll)
        ->trigger_on_parse()
        ->check(CLI::Validator(
            [name = field.name](std::string& text) {
              return check_config_text(name, text).value_or("");
            },
            ""))
        ->group("Configuration");
  }
}

std::string type_name(const ConfigFieldInfo& field) {
  switch (field.type) {
    case FieldType::kReal:
      return "REAL";
    case FieldType::kInteger:
    case FieldType::kUnsigned:
      return "INT";
    case FieldType::kChoice:
      return choices_text(field.choices);
    default:
      return "NAME";
  }
}

}  // namespace

void add_config_flags(CLI::App& app, ConfigOptions& options) {
  app.add_option("--config", options.config_file,
                 "JSON configuration file (keys as the flags below); flags override it")
      ->type_name("FILE")
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeLast)
      ->group("Configuration");
  const Config defaults;
  for (const auto& field : config_fields()) {
    const std::string help =
        field.help + " [default: " + get_config_field(defaults, field.name) + "]";
    if (field.type == FieldType::kBool) {
      add_bool_flags(app, options, field, help);
      continue;
    }
    app.add_option_function<std::string>(
           "--" + field.name,
           [&options, name = field.name](const std::string& text) {
             options.overrides.emplace_back(name, text);
           },
           help)
        ->multi_option_policy(CLI::MultiOptionPolicy::TakeLast)  // the last one given wins
        ->type_name(type_name(field))
        ->group("Configuration");
  }
}

std::string config_errors_text(const Config& config, const ConfigOptions* origin) {
  auto errors = validate(config);
  if (errors.empty()) return "";
  if (origin && !origin->config_file.empty()) {
    std::vector<std::string> flags;
    for (const auto& [field, text] : origin->overrides) flags.push_back(field);
    name_config_file(errors, origin->config_file, load_config_file(origin->config_file), flags);
  }
  return format_errors(errors);
}

ResolvedConfig resolve_config_options(const ConfigOptions& options, bool check) {
  ResolvedConfig out;
  if (!options.config_file.empty()) out.config = load_config_file(options.config_file, out.config);
  for (const auto& [name, text] : options.overrides)
    if (auto err = set_config_field(out.config, name, text)) {
      out.error = "--" + name + ": " + *err;
      return out;
    }
  if (check) out.error = config_errors_text(out.config, &options);
  return out;
}

}  // namespace clogbox::flags

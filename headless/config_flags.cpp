// The shared configuration flags: one per Config field, generated from the field table so a new
// field gets its flag, its config-file key and its help line in one place (config_io.cpp).
#include <algorithm>

#include "clogbox/config_io.h"
#include "commands.h"

namespace clogbox::cli {

bool ConfigOptions::was_set(std::string_view field) const {
  return std::any_of(overrides.begin(), overrides.end(),
                     [&](const auto& o) { return o.first == field; });
}

void add_config_flags(CLI::App& app, ConfigOptions& options) {
  app.add_option("--config", options.config_file,
                 "JSON configuration file (keys as the flags below); flags override it")
      ->type_name("FILE")
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeLast)
      ->group("Configuration");
  const Config defaults;
  for (const auto& field : config_fields()) {
    const std::string flag = "--" + field.name;
    const std::string help =
        field.help + " [default: " + get_config_field(defaults, field.name) + "]";
    // Values are kept as text and parsed by set_config_field() after the config file is read,
    // so flags and file share one parser and one set of error messages.
    if (field.type == FieldType::kBool) {
      app.add_flag_function(
             flag + ",!--no-" + field.name,
             [&options, name = field.name](std::int64_t count) {
               options.overrides.emplace_back(name, count > 0 ? "true" : "false");
             },
             help)
          ->group("Configuration");
    } else {
      app.add_option_function<std::string>(
             flag,
             [&options, name = field.name](const std::string& text) {
               options.overrides.emplace_back(name, text);
             },
             help)
          ->multi_option_policy(CLI::MultiOptionPolicy::TakeLast)  // the last one given wins
          ->type_name(field.type == FieldType::kReal ? "REAL"
                      : field.type == FieldType::kInteger || field.type == FieldType::kUnsigned
                          ? "INT"
                          : "NAME")
          ->group("Configuration");
    }
  }
}

void check_config(const Config& config, const std::string& context) {
  const auto errors = validate(config);
  if (!errors.empty())
    throw UsageError((context.empty() ? "" : context + ": ") + format_errors(errors));
}

Config resolve_config(const ConfigOptions& options, bool check) {
  Config config;
  if (!options.config_file.empty()) config = load_config_file(options.config_file, config);
  for (const auto& [name, text] : options.overrides)
    if (auto err = set_config_field(config, name, text))
      throw UsageError("--" + name + ": " + *err);
  if (check) check_config(config);
  return config;
}

}  // namespace clogbox::cli

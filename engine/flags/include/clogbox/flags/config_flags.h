// The configuration flags of every front end: --config FILE plus one flag per Config field
// (--shape, --aperture, --grain-size, ...), generated from the engine's field table
// (clogbox/config_io.h), named as the config file's keys and validate()'s fields. Flags override
// the file, which overrides the defaults (the paper's). Values stay text until
// set_config_field() parses them, so flags and files share one parser and one error wording.
#pragma once

#include <CLI/CLI.hpp>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "clogbox/config.h"

namespace clogbox::flags {

struct ConfigOptions {
  std::string config_file;
  // (field, text) of the flags given, in the order given, applied over the config file.
  std::vector<std::pair<std::string, std::string>> overrides;
  bool was_set(std::string_view field) const;
};

// Adds --config and the field flags to `app`, in the "Configuration" group. A flag given twice
// keeps its last value; a bool field takes --name[=VALUE] and --no-name[=VALUE].
void add_config_flags(CLI::App& app, ConfigOptions& options);

// The config file, then the flags, then validate(): the configuration, or the one-line message
// of the first problem (a bad value the file set names the file and its key). Throws
// ConfigFileError (clogbox/config_io.h) if the file cannot be read.
struct ResolvedConfig {
  Config config;
  std::string error;  // empty when `config` is valid
};
ResolvedConfig resolve_config_options(const ConfigOptions& options, bool check = true);

// The message of validate()'s errors for `config`, naming `origin`'s config file where it set the
// bad value; empty when there are none.
std::string config_errors_text(const Config& config, const ConfigOptions* origin);

// Validators of flag values through the engine's checks (check_integer_text, check_real_text):
// strict parsing (no clamping, no trailing characters) and a short range in the message.
CLI::Validator integer_in(int64_t lo, int64_t hi);
CLI::Validator real_in(double lo, double hi);
// A list flag given an empty value (`--apertures ""`) is refused, not read as "not given".
CLI::Validator non_empty_list(const std::string& allowed);

// "edge|box": a choice field's names as its type in --help.
std::string choices_text(const std::vector<std::string>& choices);

}  // namespace clogbox::flags

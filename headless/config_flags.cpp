// The configuration flags come from clogbox_flags (engine/flags), shared with the viewer; here
// they become the program's UsageError (one line on stderr, exit code 2).
#include "commands.h"

namespace clogbox::cli {

void check_config(const Config& config, const std::string& context, const ConfigOptions* origin) {
  const std::string errors = flags::config_errors_text(config, origin);
  if (!errors.empty()) throw UsageError((context.empty() ? "" : context + ": ") + errors);
}

Config resolve_config(const ConfigOptions& options, bool check) {
  flags::ResolvedConfig resolved = flags::resolve_config_options(options, check);
  if (!resolved.error.empty()) throw UsageError(resolved.error);
  return resolved.config;
}

}  // namespace clogbox::cli

#include "replay_from.h"

#include <cstdlib>

#include "clogbox/config_io.h"

namespace clogbox::cli {

void add_from_flags(CLI::App& app, FromOptions& from) {
  app.add_option("--from", from.dir,
                 "replay a run of this batch or reproduce directory (its batch.json and "
                 "runs.csv), chosen by --shape, --aperture, --run and --avalanche")
      ->type_name("DIR");
  app.add_option("--run", from.run, "with --from: the run index K of the journal line")
      ->type_name("K")
      ->check(integer_in(0, INT64_MAX));
  app.add_option("--avalanche", from.avalanche,
                 "with --from, under --protocol unclog: the avalanche of the run's fill "
                 "[default: 0]")
      ->type_name("A")
      ->check(integer_in(0, 1000000));
}

namespace {

std::string override_of(const ConfigOptions& flags, const std::string& field) {
  std::string value;
  for (const auto& [f, text] : flags.overrides)
    if (f == field) value = text;
  return value;
}

}  // namespace

ReplayTarget resolve_from(const FromOptions& from, const ConfigOptions& flags) {
  if (!flags.config_file.empty())
    throw UsageError("--config: with --from the configuration is DIR/batch.json's; leave it out");
  for (const auto& [field, text] : flags.overrides)
    if (field != "shape" && field != "aperture")
      throw UsageError("--" + field + ": with --from the configuration is " + from.dir +
                       "/batch.json's; only --shape and --aperture choose the run");
  const std::string shape_text = override_of(flags, "shape");
  const std::string aperture_text = override_of(flags, "aperture");
  if (shape_text.empty() || aperture_text.empty() || from.run < 0)
    throw UsageError("--from " + from.dir +
                     ": give the run with --shape S --aperture D --run K (and --avalanche A)");
  ReplayDirectory d;
  try {
    d = open_replay_directory(from.dir);
  } catch (const ReplayError& e) {
    throw UsageError("--from " + std::string(e.what()));
  }
  const auto shape = parse_shape(shape_text);
  if (!shape)
    throw UsageError("--shape: unknown shape '" + shape_text +
                     "'; allowed: " + shape_names_joined());
  const double aperture = std::strtod(aperture_text.c_str(), nullptr);
  try {
    ReplayTarget t = find_replay_target(d, *shape, aperture, from.run, from.avalanche);
    check_config(t.config, "--from " + from.dir);
    return t;
  } catch (const ReplayError& e) {  // "run K: no journal line for ..."
    throw UsageError("--" + std::string(e.what()));
  }
}

bool report_replay(const ReplayTarget& t, const RunResult& r, std::FILE* out) {
  const ReplayVerdict verdict = compare_replay(t, r);
  std::fprintf(out, "%s\n", verdict.line.c_str());
  return verdict.exact;
}

}  // namespace clogbox::cli

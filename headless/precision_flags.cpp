// The precision rule's flags (precision_flags.h).
#include "precision_flags.h"

#include <stdexcept>

#include "clogbox/precision.h"
#include "commands.h"

namespace clogbox::cli {

void PrecisionFlagSet::add_to(CLI::App& sub, const Help& help) {
  CLI::Option* precision = sub.add_option("--precision", precision_, help.precision);
  CLI::Option* min_runs = sub.add_option(
      "--min-runs", min_runs_,
      "with --precision: the pilot's runs per point [default: the smallest pilot whose "
      "all-clog outcome ends the point, at most --max-runs; docs/cli.md]");
  CLI::Option* max_runs = sub.add_option(
      "--max-runs", max_runs_,
      "with --precision: the most runs per point [default: " + help.max_runs_default + "]");
  precision->type_name("H");
  min_runs->type_name("M");
  max_runs->type_name("M");
  precision_option_ = precision;
  min_runs_option_ = min_runs;
  max_runs_option_ = max_runs;
}

PrecisionFlags PrecisionFlagSet::given() const {
  PrecisionFlags f;
  if (precision_option_ && precision_option_->count() > 0) f.precision = precision_;
  if (min_runs_option_ && min_runs_option_->count() > 0) f.min_runs = min_runs_;
  if (max_runs_option_ && max_runs_option_->count() > 0) f.max_runs = max_runs_;
  return f;
}

PrecisionRule precision_rule(const PrecisionFlags& flags, int64_t runs,
                             const std::vector<int>& ns) {
  PrecisionRule rule;
  if (!flags.precision) {
    if (flags.min_runs || flags.max_runs || flags.targets)
      throw UsageError(std::string(flags.min_runs   ? "--min-runs"
                                   : flags.max_runs ? "--max-runs"
                                                    : "--targets") +
                       ": only with --precision H");
    return rule;
  }
  rule.halfwidth = *flags.precision;
  rule.max_runs = flags.max_runs.value_or(runs);
  if (rule.max_runs < 1)
    throw UsageError("--max-runs: " + std::to_string(rule.max_runs) + "; allowed: integers >= 1");
  rule.ns = ns;
  try {
    // The default pilot depends on H, so H is checked first (with a stand-in pilot of 1).
    rule.min_runs = 1;
    check_precision_rule(rule);
    rule.min_runs = flags.min_runs.value_or(default_pilot_runs(rule.halfwidth, rule.max_runs));
    check_precision_rule(rule);
  } catch (const std::invalid_argument& e) {
    throw UsageError(e.what());
  }
  return rule;
}

}  // namespace clogbox::cli

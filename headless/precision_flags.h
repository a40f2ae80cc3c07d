// `--precision H`, `--min-runs M`, `--max-runs M`: the precision rule's flags (precision_rule.h),
// which `batch`, `reproduce`, `study` and `validate` all take, added and read in one place so
// that they parse, explain and check themselves alike in every command.
#pragma once

#include <CLI/CLI.hpp>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "clogbox/precision_rule.h"

namespace clogbox::cli {

// The flags of a precision rule as given (nothing: not given).
struct PrecisionFlags {
  std::optional<double> precision;  // --precision H; without it a fixed number of runs per point
  std::optional<int64_t> min_runs;  // --min-runs (not given: default_pilot_runs(H, max-runs))
  std::optional<int64_t> max_runs;  // --max-runs (not given: the sweep's runs)
  bool targets = false;             // --targets DIR given (batch and reproduce only)
};

// The three flags on one subcommand. Add them while building the parser; read given() in the
// subcommand's callback, once CLI11 has parsed.
class PrecisionFlagSet {
 public:
  struct Help {
    std::string precision;         // --precision's help: what the rule does in this command
    std::string max_runs_default;  // what --max-runs is without it ("--runs", "the preset's runs")
  };
  void add_to(CLI::App& sub, const Help& help);
  // What the command line gave; targets is left false.
  PrecisionFlags given() const;

 private:
  double precision_ = 0;
  int64_t min_runs_ = 0, max_runs_ = 0;
  const CLI::Option* precision_option_ = nullptr;
  const CLI::Option* min_runs_option_ = nullptr;
  const CLI::Option* max_runs_option_ = nullptr;
};

// The rule of the flags for a sweep of `runs` per point over the J_N of `ns` (off without
// --precision), checked: UsageError with one line naming the bad flag. Under a rule the sweep
// runs rule.max_runs per point at most (BatchRequest::sweep.runs).
PrecisionRule precision_rule(const PrecisionFlags& flags, int64_t runs, const std::vector<int>& ns);

}  // namespace clogbox::cli

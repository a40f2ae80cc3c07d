// Range checks of journal values: a line that parses but cannot have been written by a run
// (s = -5, duration nan, an outcome that contradicts its censored flag) is refused on reading, so
// a damaged journal never changes a summary silently.
#include <cmath>
#include <string>

#include "clogbox/config_io.h"
#include "clogbox/journal.h"

namespace clogbox {

namespace {

[[noreturn]] void bad(const char* column, const std::string& value, const std::string& allowed) {
  throw JournalError(std::string("column ") + column + ": " + value +
                     " is out of range; allowed: " + allowed);
}

void at_least_zero(const char* column, int64_t v) {
  if (v < 0) bad(column, std::to_string(v), "integers >= 0");
}

void finite_at_least_zero(const char* column, double v) {
  if (!std::isfinite(v) || v < 0) bad(column, format_double(v), "finite numbers >= 0");
}

void finite(const char* column, double v) {
  if (!std::isfinite(v)) bad(column, format_double(v), "finite numbers");
}

void fraction(const char* column, double v) {
  if (!(v >= 0 && v <= 1)) bad(column, format_double(v), "0 to 1");
}

}  // namespace

void check_journal_record(const JournalRecord& r, const Config* config) {
  if (!std::isfinite(r.aperture) || r.aperture <= 0)
    bad("aperture", format_double(r.aperture), "finite numbers > 0");
  at_least_zero("run", r.run);
  at_least_zero("avalanche", r.avalanche);
  at_least_zero("perturbation_tries", r.perturbation_tries);
  at_least_zero("s", r.s);
  const bool censored = r.outcome == Outcome::kDischarged || r.outcome == Outcome::kTimedOut;
  if (r.censored != censored)
    throw JournalError(std::string("column censored: ") + (r.censored ? "1" : "0") +
                       " contradicts outcome " + outcome_name(r.outcome) +
                       "; allowed: " + (censored ? "1" : "0"));
  at_least_zero("remaining", r.remaining);
  at_least_zero("arch_size", r.arch_size);
  finite_at_least_zero("arch_span", r.arch_span);
  finite("arch_height", r.arch_height);
  finite_at_least_zero("duration_s", r.duration_s);
  finite_at_least_zero("flow_time_s", r.flow_time_s);
  finite_at_least_zero("flow_rate", r.flow_rate);
  finite_at_least_zero("fill_height", r.fill_height);
  finite_at_least_zero("settle_time_s", r.settle_time_s);
  at_least_zero("settle_steps", r.settle_steps);
  // Centre counting in a small region can exceed 1: no upper bound.
  finite_at_least_zero("packing_fraction", r.packing_fraction);
  finite_at_least_zero("packing_fraction_before_tap", r.packing_fraction_before_tap);
  at_least_zero("discharge_steps", r.discharge_steps);
  fraction("arch_side_share", r.arch_side_share);
  fraction("packing_order", r.packing_order);
  at_least_zero("awake_grains", r.awake_grains);
  finite("awake_height", r.awake_height);
  finite_at_least_zero("awake_distance", r.awake_distance);
  finite_at_least_zero("wall_s", r.wall_s);
  if (!config) return;
  // Against the batch's configuration: N grains are filled; once the silo has opened, under
  // refill and tap every grain is either still in the silo or has passed (s + remaining = N);
  // unclog reinjects the grains that passed, so the silo never holds more than N.
  const int n = config->grains;
  if (r.remaining > n)
    bad("remaining", std::to_string(r.remaining), "0 to N = " + std::to_string(n));
  if (config->protocol != Protocol::kUnclog && r.outcome != Outcome::kUnsettled &&
      int64_t{r.s} + r.remaining != n)
    throw JournalError("column s: " + std::to_string(r.s) + " with remaining " +
                       std::to_string(r.remaining) +
                       " is inconsistent; allowed: s + remaining = " + "N = " + std::to_string(n));
}

}  // namespace clogbox

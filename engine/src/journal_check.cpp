// Range checks of journal values: a line that parses but cannot have been written by a run
// (s = -5, duration nan, an outcome that contradicts its censored flag) is refused on reading, so
// a damaged journal never changes a summary silently.
#include <string>

#include "clogbox/config_io.h"
#include "clogbox/journal.h"
#include "clogbox/protocol.h"
#include "journal_columns.h"

namespace clogbox {

void check_journal_record(const JournalRecord& r, const Config* config) {
  // Each column's own range (the table's `allowed`), then the rules that tie columns together.
  for (const JournalColumn& c : journal_table()) c.check(r);
  const bool censored = r.outcome == Outcome::kDischarged || r.outcome == Outcome::kTimedOut;
  if (r.censored != censored)
    throw JournalError(std::string("column censored: ") + (r.censored ? "1" : "0") +
                       " contradicts outcome " + outcome_name(r.outcome) +
                       "; allowed: " + (censored ? "1" : "0"));
  if (!config) return;
  // Against the batch's configuration: N grains are filled; once the silo has opened, under
  // refill and tap every grain is either still in the silo or has passed (s + remaining = N);
  // unclog reinjects the grains that passed, so the silo never holds more than N.
  const int n = config->grains;
  if (r.remaining > n)
    throw JournalError("column remaining: " + std::to_string(r.remaining) +
                       " is out of range; allowed: 0 to N = " + std::to_string(n));
  if (protocol_info(config->protocol).grains_leave && r.outcome != Outcome::kUnsettled &&
      int64_t{r.s} + r.remaining != n)
    throw JournalError("column s: " + std::to_string(r.s) + " with remaining " +
                       std::to_string(r.remaining) +
                       " is inconsistent; allowed: s + remaining = " + "N = " + std::to_string(n));
}

}  // namespace clogbox

// `clogbox stats`: the summaries again, from one or more journals: a finished batch with other
// J_N, or the shards of one sweep merged into one (merge_batches, clogbox/batch_directory.h).
#include <cstdio>
#include <memory>

#include "clogbox/batch_directory.h"
#include "clogbox/journal.h"
#include "commands.h"
#include "gl_flag.h"
#include "stats_command.h"

namespace clogbox::cli {

void stats_command(const StatsOptions& o) {
  // Said here rather than by CLI11, whose words for a missing positional are "inputs is required".
  if (o.inputs.empty())
    throw UsageError(
        "stats needs a batch directory (or a runs.csv file) to read, or several to merge: "
        "clogbox stats DIR... [--out DIR]");
  MergeRequest request;
  request.inputs = o.inputs;
  request.out = o.out;
  request.ns = o.ns;
  request.drawing_backend = drawing_backend;
  const MergeOutcome merged = merge_batches(request);
  std::fputs(summary_table(merged.groups, o.ns, merged.precision).c_str(), stdout);
  std::fflush(stdout);
}

void add_stats_command(CLI::App& app) {
  auto o = std::make_shared<StatsOptions>();
  CLI::App* sub = app.add_subcommand(
      "stats",
      "Recompute summary.csv, distribution.csv and metadata.json from run journals. With one "
      "batch directory the files are rewritten there; several (the shards of one sweep) are "
      "merged, into --out if given.");
  sub->add_option("inputs", o->inputs, "batch directories (or runs.csv files); at least one")
      ->type_name("DIR...");
  sub->add_option("--N", o->ns, "the N of the J_N columns")
      ->delimiter(',')
      ->capture_default_str()
      ->type_name("LIST");
  sub->add_option("--out", o->out,
                  "write the merged runs.csv (sorted by shape, D, run), batch.json and the "
                  "summaries to this new directory")
      ->type_name("DIR");
  sub->callback([o] {
    drop_duplicates(o->ns);
    stats_command(*o);
  });
}

}  // namespace clogbox::cli

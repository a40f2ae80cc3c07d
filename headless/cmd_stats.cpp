// `clogbox stats`: the summaries again, from one or more journals: a finished batch with other
// J_N, or the shards of one sweep merged into one.
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <map>
#include <memory>

#include "batch_files.h"
#include "batch_precision.h"
#include "clogbox/config_io.h"
#include "clogbox/journal.h"
#include "clogbox/precision.h"
#include "commands.h"
#include "dir_lock.h"

namespace clogbox::cli {

namespace {

struct StatsOptions {
  std::vector<std::string> inputs;
  std::vector<int> ns = {15, 50};
  std::string out;
};

// Journal lines equal but for the wall-clock columns and unknown values: the same run computed
// twice.
bool same_run(const JournalRecord& a, const JournalRecord& b) {
  JournalRecord x = a, y = b;
  x.wall_s = y.wall_s = 0;
  // A journal of an earlier version does not know the later columns: they cannot differ.
  if (!x.transient_arches || !y.transient_arches) x.transient_arches = y.transient_arches = {};
  return format_journal_record(x) == format_journal_record(y);
}

std::string describe(const RunKey& k) {
  return shape_name(k.shape) + " D=" + format_double(k.aperture) + " #" + std::to_string(k.run);
}

void stats_command(const StatsOptions& o) {
  namespace fs = std::filesystem;
  // Said here rather than by CLI11, whose words for a missing positional are "inputs is required".
  if (o.inputs.empty())
    throw UsageError(
        "stats needs a batch directory (or a runs.csv file) to read, or several to merge: "
        "clogbox stats DIR... [--out DIR]");
  for (int n : o.ns)
    if (n < 1) throw UsageError("--N: " + std::to_string(n) + "; allowed: integers >= 1");
  // Where the outputs go: --out, or the one batch directory given; several without --out only
  // print the table. The directory written is locked (one writer at a time) before it is read.
  std::string out_dir = o.out;
  if (out_dir.empty() && o.inputs.size() == 1 && fs::is_directory(o.inputs[0]))
    out_dir = o.inputs[0];
  std::shared_ptr<DirectoryLock> lock;
  if (std::error_code ec; !out_dir.empty() && fs::is_directory(out_dir, ec))
    lock = lock_directory(out_dir, "stats", o.out.empty() ? "" : "--out");
  std::map<RunKey, JournalRecord> merged;
  std::optional<BatchManifest> manifest;
  std::string manifest_source;
  // --precision: the final sizes the inputs' manifests hold (shards finished with --targets).
  std::map<PointKey, int64_t> stored_targets;
  std::vector<ShardSpec> shards;
  std::vector<std::string> journals;
  for (const auto& input : o.inputs) {
    // A batch directory, or a journal file by itself.
    std::error_code ec;
    const bool is_dir = fs::is_directory(input, ec);
    const std::string journal = is_dir ? BatchPaths(input).journal : input;
    const std::string dir = is_dir ? input : fs::path(input).parent_path().string();
    if (!fs::exists(journal, ec)) throw UsageError(input + ": no run journal (runs.csv) there");
    const auto input_manifest = read_manifest(BatchPaths(dir.empty() ? "." : dir).manifest);
    if (const auto& m = input_manifest) {
      if (!manifest) {
        manifest = m;
        manifest_source = dir;
      } else if (auto diffs = manifest_differences(*manifest, *m, /*compare_shard=*/false);
                 !diffs.empty()) {
        throw UsageError(input + " is a batch of another configuration than " + manifest_source +
                         ": " + diffs.front());
      }
      merge_targets(stored_targets, "the batch.json of the inputs before " + input, m->targets,
                    BatchPaths(dir.empty() ? "." : dir).manifest);
      if (std::none_of(shards.begin(), shards.end(), [&](const ShardSpec& s) {
            return s.index == m->shard.index && s.count == m->shard.count;
          }))
        shards.push_back(m->shard);
    }
    JournalContents contents;
    try {
      contents = read_journal(journal, input_manifest ? &input_manifest->config : nullptr);
    } catch (const JournalError& e) {
      throw UsageError(e.what());
    }
    if (contents.torn_tail)
      std::fprintf(stderr, "clogbox stats: %s ends with a torn line (a killed batch); ignored\n",
                   journal.c_str());
    for (const auto& r : contents.records) {
      auto [it, inserted] = merged.emplace(r.key(), r);
      if (!inserted && !same_run(it->second, r))
        throw UsageError(journal + ": run " + describe(r.key()) +
                         " differs from the same run in an earlier journal");
    }
    journals.push_back(journal);
  }
  std::vector<JournalRecord> records;
  for (auto& [key, r] : merged) records.push_back(r);

  MetadataInfo meta;
  meta.command = "stats";
  meta.journals = journals;
  meta.shards = shards;
  if (manifest) {
    // The merged sweep is the whole sweep: every shard of it.
    BatchManifest whole = *manifest;
    whole.shard = {0, 1};
    whole.targets.clear();
    std::map<PointKey, int64_t> targets;
    if (whole.precision.enabled()) {
      // The pilots complete in the merge fix their points' sizes (the shards could not: each
      // holds a share of every pilot). They go into the merged batch.json, for batch --targets.
      targets = precision_targets(whole.precision, whole.sweep, records);
      std::fputs(target_lines("stats", whole.precision, stored_targets, targets, records).c_str(),
                 stderr);
      merge_targets(targets, "the merged pilots", stored_targets, "the inputs' batch.json");
      whole.targets = targets;
    } else {
      targets = known_targets(whole, records);
    }
    meta.manifest = whole;
    meta.expected_runs = planned_runs(whole, targets);
    // A run is one fill: under unclog it has a line per avalanche and is done once its sequence
    // ended, so runs are counted by their last lines, not by lines.
    const auto runs_done = static_cast<size_t>(std::count_if(
        records.begin(), records.end(), [](const JournalRecord& r) { return r.sequence_end; }));
    const size_t points = whole.sweep.shapes.size() * whole.sweep.apertures.size();
    meta.complete =
        static_cast<int64_t>(runs_done) == meta.expected_runs && targets.size() == points;
    if (whole.precision.enabled() && targets.size() < points)
      std::fprintf(stderr,
                   "clogbox stats: precision: %zu of the %zu points' pilots are complete in the "
                   "journals; the others' sizes are not fixed yet\n",
                   targets.size(), points);
    else if (!meta.complete)
      std::fprintf(stderr, "clogbox stats: %zu of the sweep's %lld runs are in the journals\n",
                   runs_done, static_cast<long long>(meta.expected_runs));
  } else {
    meta.expected_runs = static_cast<int64_t>(records.size());
  }

  std::vector<GroupStatistics> groups;
  if (!out_dir.empty()) {
    std::error_code ec;
    fs::create_directories(out_dir, ec);
    if (ec) throw UsageError("--out: cannot create " + out_dir + ": " + ec.message());
    if (!lock) lock = lock_directory(out_dir, "stats");
    if (!o.out.empty()) {
      // A merged directory is a batch of its own: its journal sorted by key and, when the
      // inputs had manifests, a batch.json for the whole sweep (so --resume can fill the gaps).
      const BatchPaths paths(out_dir);
      if (std::find(journals.begin(), journals.end(), paths.journal) != journals.end() ||
          fs::exists(paths.journal)) {
        throw UsageError("--out: " + out_dir + " already holds a journal; choose a new directory");
      }
      std::string text = journal_header();
      for (const auto& r : records) text += format_journal_record(r);
      if (meta.manifest) write_file_atomically(paths.manifest, manifest_to_json(*meta.manifest));
      write_file_atomically(paths.journal, text);
    }
    groups = write_outputs(out_dir, records, o.ns, meta);
  } else {
    groups = journal_statistics(records, o.ns);
  }
  std::fputs(summary_table(groups, o.ns, manifest && manifest->precision.enabled()).c_str(),
             stdout);
  std::fflush(stdout);
}

}  // namespace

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

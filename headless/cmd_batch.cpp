// `clogbox batch`: a sweep of shapes x apertures x runs into a directory: journal as it goes,
// summaries at the end, resumable after a kill, shardable across jobs.
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <map>
#include <memory>
#include <set>
#include <thread>

#include "batch_command.h"
#include "batch_files.h"
#include "batch_plugin.h"
#include "batch_precision.h"
#include "clogbox/batch.h"
#include "clogbox/config_io.h"
#include "clogbox/journal.h"
#include "clogbox/precision.h"
#include "commands.h"
#include "dir_lock.h"
#include "progress.h"

namespace clogbox::cli {

namespace {

// SIGINT / SIGTERM stop the batch after the runs in flight (their lines are written); a second
// signal kills at once (SA_RESETHAND restores the default).
volatile std::sig_atomic_t g_signal = 0;
extern "C" void on_signal(int sig) { g_signal = sig; }

void install_signal_handlers() {
  struct sigaction sa {};
  sa.sa_handler = on_signal;
  sa.sa_flags = SA_RESETHAND;
  sigemptyset(&sa.sa_mask);
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
}

Sweep make_sweep(const BatchOptions& o, const Config& base) {
  Sweep sweep;
  // Without --shapes / --apertures the sweep is the single --shape / --aperture.
  try {
    sweep.shapes = o.shapes.empty() ? std::vector<Shape>{base.shape} : parse_shape_list(o.shapes);
  } catch (const std::invalid_argument& e) {
    throw UsageError(std::string("--shapes: ") + e.what());
  }
  try {
    sweep.apertures =
        o.apertures.empty() ? std::vector<double>{base.aperture} : parse_aperture_list(o.apertures);
  } catch (const std::invalid_argument& e) {
    throw UsageError(std::string("--apertures: ") + e.what());
  }
  sweep.runs = o.precision_given && o.max_runs_given ? o.max_runs : o.runs;
  return sweep;
}

void check_sweep(const Config& base, const Sweep& sweep, const ConfigOptions& origin) {
  for (Shape shape : sweep.shapes)
    for (double d : sweep.apertures)
      check_config(run_config(base, shape, d), shape_name(shape) + " at D = " + format_double(d),
                   &origin);
}

// The runs (avalanche 0 keys) that are done: for unclog, only those whose whole sequence of
// avalanches is in the journal. A sequence cut short by a kill is run again; being
// deterministic, it gives the same avalanches, and the lines already written are not repeated.
std::set<RunKey> keys_of(const std::vector<JournalRecord>& records) {
  std::set<RunKey> keys;
  for (const auto& r : records)
    if (r.sequence_end) keys.insert({r.shape, r.aperture, r.run});
  return keys;
}

std::string joined(const std::vector<std::string>& items) {
  std::string text;
  for (const auto& item : items) text += (text.empty() ? "" : "; ") + item;
  return text;
}

// --targets WHERE: the final sizes that a merge of the shards' pilots fixed (WHERE/batch.json,
// written by `clogbox stats SHARD_DIRS... --out WHERE`), after checking that the merge is of this
// very batch: another configuration, sweep or rule would have fixed other sizes.
std::map<PointKey, int64_t> read_targets(const std::string& where, const BatchManifest& manifest) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const std::string path = fs::is_directory(where, ec) ? BatchPaths(where).manifest : where;
  const auto merged = read_manifest(path);
  if (!merged)
    throw UsageError("--targets: " + where +
                     ": no batch.json there; give the directory that `clogbox stats SHARD_DIRS... "
                     "--out DIR` wrote from the shards' pilots");
  const auto diffs = manifest_differences(*merged, manifest, /*compare_shard=*/false);
  if (!diffs.empty())
    throw UsageError("--targets: " + path +
                     " is of another batch (stored vs now): " + joined(diffs));
  if (merged->targets.empty())
    throw UsageError("--targets: " + path +
                     " fixes no point's size: no pilot was complete in that merge; merge the "
                     "pilots of every shard");
  return merged->targets;
}

// Every plugin's observer of one run as one (nullptr when none observes).
class Observers : public DischargeObserver {
 public:
  std::vector<std::unique_ptr<DischargeObserver>> list;
  void started(const Simulation& sim) override {
    for (auto& o : list) o->started(sim);
  }
  void stepped(const Simulation& sim) override {
    for (auto& o : list) o->stepped(sim);
  }
  void finished(const Simulation& sim) override {
    for (auto& o : list) o->finished(sim);
  }
};

std::unique_ptr<DischargeObserver> observe_run(const BatchOptions& o, const RunKey& key,
                                               const Config& config) {
  auto all = std::make_unique<Observers>();
  for (const auto& p : o.plugins)
    if (auto observer = p->observer(key, config)) all->list.push_back(std::move(observer));
  if (all->list.empty()) return nullptr;
  if (all->list.size() == 1) return std::move(all->list.front());
  return all;
}

}  // namespace

PrecisionRule batch_precision_rule(const BatchOptions& o) {
  PrecisionRule rule;
  if (!o.precision_given) {
    if (o.min_runs_given || o.max_runs_given || !o.targets.empty())
      throw UsageError(std::string(o.min_runs_given   ? "--min-runs"
                                   : o.max_runs_given ? "--max-runs"
                                                      : "--targets") +
                       ": only with --precision H");
    return rule;
  }
  rule.halfwidth = o.precision;
  rule.max_runs = o.max_runs_given ? o.max_runs : o.runs;  // make_sweep's runs
  if (rule.max_runs < 1)
    throw UsageError("--max-runs: " + std::to_string(rule.max_runs) + "; allowed: integers >= 1");
  rule.ns = o.ns;
  try {
    // The default pilot depends on H, so H is checked first (with a stand-in pilot of 1).
    rule.min_runs = 1;
    check_precision_rule(rule);
    rule.min_runs =
        o.min_runs_given ? o.min_runs : default_pilot_runs(rule.halfwidth, rule.max_runs);
    check_precision_rule(rule);
  } catch (const std::invalid_argument& e) {
    throw UsageError(e.what());
  }
  return rule;
}

void batch_command(const BatchOptions& o) {
  // Everything the user typed is checked before anything is written.
  const Config base = resolve_config(o.config, /*check=*/false);
  const Sweep sweep = make_sweep(o, base);
  check_sweep(base, sweep, o.config);
  ShardSpec shard;
  try {
    shard = parse_shard(o.shard);
  } catch (const std::invalid_argument& e) {
    throw UsageError(std::string("--shard: ") + e.what());
  }
  for (int n : o.ns)
    if (n < 1) throw UsageError("--N: " + std::to_string(n) + "; allowed: integers >= 1");
  const PrecisionRule rule = batch_precision_rule(o);

  const BatchPaths paths(o.out);
  BatchManifest manifest{CLOGBOX_VERSION, base, sweep, shard, rule, {}};
  namespace fs = std::filesystem;
  std::error_code ec;
  // One writer per directory: an existing one is locked before anything in it is read (a new one
  // once it is created, below), and stays locked until the batch returns.
  std::shared_ptr<DirectoryLock> lock;
  if (fs::is_directory(o.out, ec)) lock = lock_directory(o.out, "batch");
  const bool has_manifest = fs::exists(paths.manifest, ec);
  const bool has_journal = fs::exists(paths.journal, ec);
  std::vector<JournalRecord> done;
  uint64_t keep_bytes = 0;
  size_t old_columns = 0;  // the header's columns when the journal is of an earlier version
  bool resumed = false, grow_runs = false;
  std::map<PointKey, int64_t> stored_targets;
  if (has_manifest || has_journal) {
    if (!o.resume)
      throw UsageError("--out: " + o.out +
                       " already holds a batch; add --resume to finish it, or choose another "
                       "directory");
    if (!has_manifest)
      throw UsageError(paths.journal + " has no " + paths.manifest +
                       " beside it; cannot check it belongs to this configuration");
    const auto old = read_manifest(paths.manifest);
    // More runs than the batch was started with only extends it: runs 0 .. old-1 are a prefix
    // of the new sweep, with the same seeds. The manifest then records the new count.
    BatchManifest compared = *old;
    grow_runs = old->sweep.runs < manifest.sweep.runs;
    if (grow_runs) compared.sweep.runs = manifest.sweep.runs;
    const auto diffs = manifest_differences(compared, manifest);
    if (!diffs.empty())
      throw UsageError("--resume: " + paths.manifest +
                       " was started with another configuration (stored vs now): " + joined(diffs));
    // Sizes fixed under a smaller max-runs may have been clamped by it: not kept when it grows.
    if (!grow_runs) stored_targets = old->targets;
    if (has_journal) {
      try {
        JournalContents contents = read_journal(paths.journal, &base);
        done = std::move(contents.records);
        keep_bytes = contents.complete_bytes;
        old_columns = contents.columns < journal_columns().size() ? contents.columns : 0;
      } catch (const JournalError& e) {
        throw UsageError(std::string("--resume: ") + e.what());
      }
    }
    resumed = true;
  }
  // The final sizes known before any run: stored in batch.json, given by --targets, and from the
  // pilots in the journal; all must agree.
  manifest.targets = stored_targets;
  if (!o.targets.empty())
    merge_targets(manifest.targets, paths.manifest, read_targets(o.targets, manifest), o.targets);
  if (rule.enabled()) {
    auto from_journal = precision_targets(rule, sweep, done);
    merge_targets(from_journal, paths.journal, manifest.targets, paths.manifest);
  }
  const std::vector<WorkUnit> units = units_to_run(manifest, done);
  // Journal lines outside this batch's sweep or shard would mean a foreign journal.
  {
    const auto all = plan_work(sweep, shard);
    std::set<RunKey> planned;
    for (const auto& u : all)
      for (double d : u.apertures) planned.insert({u.shape, d, u.run});
    for (const auto& r : done)
      if (!planned.count({r.shape, r.aperture, r.run}))
        throw UsageError("--resume: " + paths.journal + " holds run " + shape_name(r.shape) +
                         " D=" + format_double(r.aperture) + " #" + std::to_string(r.run) +
                         ", which is not in this batch's sweep and shard");
  }
  const BatchStartInfo info{o.out, base, sweep, shard, resumed};
  for (const auto& p : o.plugins) p->check(info);

  // From here on files are written.
  fs::create_directories(o.out, ec);
  if (ec) throw UsageError("--out: cannot create " + o.out + ": " + ec.message());
  if (!lock) {
    lock = lock_directory(o.out, "batch");
    if (fs::exists(paths.manifest, ec) || fs::exists(paths.journal, ec))
      throw UsageError("--out: another process started a batch in " + o.out +
                       " meanwhile; add --resume to finish it, or choose another directory");
  }
  if (!has_manifest || grow_runs || manifest.targets != stored_targets)
    write_file_atomically(paths.manifest, manifest_to_json(manifest));
  if (old_columns > 0) {
    // New lines must match the header: the journal gets the current one first (docs/cli.md).
    keep_bytes = upgrade_journal(paths.journal, done);
    if (!o.quiet)
      std::fprintf(stderr,
                   "clogbox batch: %s had the header of an earlier version (%zu columns): "
                   "rewritten with the current one (%zu), the new columns of its %zu runs empty "
                   "(unknown)\n",
                   paths.journal.c_str(), old_columns, journal_columns().size(), done.size());
  }
  JournalWriter journal(paths.journal, !has_journal, keep_bytes);
  for (const auto& p : o.plugins) p->start(info);

  const int threads = o.threads > 0
                          ? o.threads
                          : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  const int64_t already = static_cast<int64_t>(keys_of(done).size());
  // Points whose pilot is unfinished count at max-runs until their size is fixed.
  auto targets = known_targets(manifest, done);
  Progress progress(already, planned_runs(manifest, targets), o.quiet);
  const auto t0 = std::chrono::steady_clock::now();
  install_signal_handlers();
  BatchCallbacks callbacks;
  std::set<RunKey> written;
  for (const auto& r : done) written.insert(r.key());
  callbacks.on_run = [&](const FinishedRun& run) {
    if (written.count(run.key)) return;  // re-run of an unfinished unclog sequence (read-only)
    journal.append(make_journal_record(run.key, run.result));
    for (const auto& p : o.plugins) p->on_run(run);
    if (run.result.sequence_end) progress.tick();  // progress counts runs, not avalanches
  };
  callbacks.stop_requested = [] { return g_signal != 0; };
  callbacks.observe = [&o](const RunKey& key, const Config& config) {
    return observe_run(o, key, config);
  };
  run_batch(base, units, threads, callbacks);
  if (rule.enabled() && g_signal == 0 &&
      targets.size() < sweep.shapes.size() * sweep.apertures.size()) {
    // Stage 2: the pilots are done (none can be missing unless stopped), so every point's final
    // size is now fixed, from the journal as it is on disk.
    const auto records = read_journal(paths.journal).records;
    const auto fixed = precision_targets(rule, sweep, records);
    if (!o.quiet) std::fputs(target_lines("batch", rule, targets, fixed, records).c_str(), stderr);
    targets = known_targets(manifest, records);
    progress.set_total(planned_runs(manifest, targets));
    run_batch(base, units_to_run(manifest, records), threads, callbacks);
  }
  const size_t points = sweep.shapes.size() * sweep.apertures.size();
  if (rule.enabled() && shard.count > 1 && g_signal == 0 && targets.size() < points && !o.quiet)
    // A shard holds only its share of each pilot: the sizes come from a merge of all shards.
    std::fprintf(stderr,
                 "clogbox batch: shard %s has run its share of the pilots (%zu of %zu points' "
                 "sizes known); merge the shards with `clogbox stats SHARD_DIRS... --out M`, then "
                 "finish this shard with the same command and --resume --targets M\n",
                 format_shard(shard).c_str(), targets.size(), points);
  progress.finish();
  for (const auto& p : o.plugins) p->finish();

  // The outputs come from the journal as it is on disk: runs of earlier sessions included.
  const JournalContents contents = read_journal(paths.journal);
  MetadataInfo meta;
  meta.command = "batch";
  meta.manifest = manifest;
  meta.journals = {paths.journal};
  meta.shards = {shard};
  meta.threads = threads;
  meta.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  targets = known_targets(manifest, contents.records);
  meta.expected_runs = planned_runs(manifest, targets);
  meta.complete = static_cast<int64_t>(keys_of(contents.records).size()) == meta.expected_runs &&
                  targets.size() == points;
  const auto groups = write_outputs(o.out, contents.records, o.ns, meta);
  std::fputs(summary_table(groups, o.ns, rule.enabled()).c_str(), stdout);
  std::fflush(stdout);
  if (g_signal != 0) {
    std::fprintf(stderr,
                 "clogbox batch: stopped by signal %d with %zu of %lld runs done; finish it with "
                 "the same command and --resume\n",
                 static_cast<int>(g_signal), contents.records.size(),
                 static_cast<long long>(meta.expected_runs));
    throw ExitStatus{128 + static_cast<int>(g_signal)};
  }
}

void add_batch_command(CLI::App& app, std::vector<std::shared_ptr<BatchPlugin>> plugins) {
  auto o = std::make_shared<BatchOptions>();
  o->plugins = std::move(plugins);
  CLI::App* sub = app.add_subcommand(
      "batch",
      "Run a sweep of avalanches (shapes x apertures x runs), one Box2D world per thread. Each "
      "(shape, run) packing is settled once and discharged through every aperture. Writes "
      "DIR/runs.csv as runs finish, then DIR/summary.csv, DIR/distribution.csv, "
      "DIR/metadata.json; prints the summary.");
  sub->add_option("--shapes", o->shapes,
                  "comma-separated shapes (" + shape_names_joined() + ") or all [default: --shape]")
      ->type_name("LIST")
      ->check(non_empty_list("shape names, comma-separated, or all"))
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeLast);
  sub->add_option("--apertures", o->apertures,
                  "comma-separated apertures in d, each a number or start:stop:step (inclusive) "
                  "[default: --aperture]")
      ->type_name("LIST")
      ->check(non_empty_list("apertures in d, comma-separated, each a number or start:stop:step"))
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeLast);
  sub->add_option("--runs", o->runs, "runs per shape and aperture")
      ->capture_default_str()
      ->check(CLI::Range(int64_t{1}, int64_t{100000000}))
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeLast);
  sub->add_option("--out", o->out, "output directory (created if needed)")
      ->required()
      ->type_name("DIR")
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeLast);
  sub->add_option("--threads", o->threads, "worker threads, one world each [default: all cores]")
      ->check(CLI::Range(0, 4096))
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeLast);
  sub->add_option("--shard", o->shard,
                  "run only shard i of n (0-based, 0 <= i < n, as Slurm's SLURM_ARRAY_TASK_ID): "
                  "unit k of the sweep goes to shard k mod n; merge shards with clogbox stats")
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeLast)
      ->capture_default_str()
      ->type_name("i/n");
  sub->add_flag("--resume", o->resume,
                "finish a killed or stopped batch in --out: checks it was started with the same "
                "configuration, then runs only the missing runs");
  sub->add_option("--N", o->ns, "the N of the J_N columns")
      ->delimiter(',')
      ->capture_default_str()
      ->type_name("LIST");
  CLI::Option* precision =
      sub->add_option(
             "--precision", o->precision,
             "run each (shape, D) point until the 95% Wilson intervals of its J_N (--N) are "
             "about +-H: a pilot of --min-runs fixes the point's final size, at most "
             "--max-runs (docs/cli.md)")
          ->type_name("H")
          ->multi_option_policy(CLI::MultiOptionPolicy::TakeLast);
  CLI::Option* min_runs =
      sub->add_option(
             "--min-runs", o->min_runs,
             "with --precision: the pilot's runs per point [default: the smallest pilot whose "
             "all-clog outcome ends the point, at most --max-runs; docs/cli.md]")
          ->type_name("M")
          ->multi_option_policy(CLI::MultiOptionPolicy::TakeLast);
  sub->add_option("--targets", o->targets,
                  "with --precision and --shard: the points' final sizes, fixed by a merge of the "
                  "shards' pilots (clogbox stats SHARD_DIRS... --out DIR; docs/cli.md)")
      ->type_name("DIR")
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeLast);
  CLI::Option* max_runs =
      sub->add_option("--max-runs", o->max_runs,
                      "with --precision: the most runs per point [default: --runs]")
          ->type_name("M")
          ->multi_option_policy(CLI::MultiOptionPolicy::TakeLast);
  sub->add_flag("--quiet", o->quiet, "no progress on stderr");
  add_config_flags(*sub, o->config);
  for (const auto& p : o->plugins) p->add_flags(*sub);
  sub->callback([o, precision, min_runs, max_runs] {
    o->precision_given = precision->count() > 0;
    o->min_runs_given = min_runs->count() > 0;
    o->max_runs_given = max_runs->count() > 0;
    drop_duplicates(o->ns);
    batch_command(*o);
  });
}

}  // namespace clogbox::cli

// `clogbox batch`: a sweep of shapes x apertures x runs into a directory: journal as it goes,
// summaries at the end, resumable after a kill, shardable across jobs.
#include <csignal>
#include <cstdio>
#include <memory>

#include "batch_command.h"
#include "batch_plugin.h"
#include "clogbox/batch.h"
#include "clogbox/batch_directory.h"
#include "clogbox/journal.h"
#include "clogbox/number_format.h"
#include "clogbox/run_cost.h"
#include "commands.h"
#include "gl_flag.h"
#include "plan_table.h"
#include "progress.h"

namespace clogbox::cli {

namespace {

// The flags of `clogbox batch`, as typed.
struct BatchOptions {
  ConfigOptions config;
  std::string shapes, apertures, out, shard = "0/1";
  int64_t runs = 1;
  int threads = 0;
  bool resume = false, quiet = false, plan = false;
  std::vector<int> ns = {15, 50};
  // --precision H (not given: a fixed --runs per point), --min-runs, --max-runs.
  PrecisionFlagSet precision;
  // --targets DIR: with --precision, the final sizes a merge of the shards' pilots fixed
  // (DIR/batch.json); empty: none.
  std::string targets;
  std::vector<std::shared_ptr<BatchPlugin>> plugins;
};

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

PrecisionFlags precision_flags(const BatchOptions& o) {
  PrecisionFlags f = o.precision.given();
  f.targets = !o.targets.empty();
  return f;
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
  const PrecisionFlags precision = o.precision.given();
  sweep.runs = precision.precision && precision.max_runs ? *precision.max_runs : o.runs;
  return sweep;
}

// The batch's progress bar (progress.h), from the library's counts.
class ProgressBar : public BatchProgress {
 public:
  explicit ProgressBar(bool quiet) : quiet_(quiet) {}
  void begin(int64_t already, int64_t total) override {
    bar_ = std::make_unique<Progress>(already, total, quiet_);
  }
  void total_changed(int64_t total) override { bar_->set_total(total); }
  void run_done() override { bar_->tick(); }
  void end() override { bar_->finish(); }

 private:
  bool quiet_;
  std::unique_ptr<Progress> bar_;
};

}  // namespace

void check_sweep(const Config& base, const Sweep& sweep, const ConfigOptions& origin) {
  for (Shape shape : sweep.shapes)
    for (double d : sweep.apertures)
      check_config(run_config(base, shape, d), shape_name(shape) + " at D = " + format_double(d),
                   &origin);
}

std::shared_ptr<DirectoryLock> run_batch_request(BatchRequest request) {
  request.progress = std::make_shared<ProgressBar>(request.quiet);
  OpenedBatch batch = open_batch(std::move(request));
  install_signal_handlers();
  const BatchOutcome done = run_batch_directory(batch, [] { return g_signal != 0; });
  std::fputs(
      summary_table(done.groups, batch.request.ns, batch.request.precision.enabled()).c_str(),
      stdout);
  std::fflush(stdout);
  if (done.stopped) {
    std::fprintf(stderr,
                 "clogbox batch: stopped by signal %d with %zu of %lld runs done; finish it with "
                 "the same command and --resume\n",
                 static_cast<int>(g_signal), done.journal_lines,
                 static_cast<long long>(done.expected_runs));
    throw ExitStatus{128 + static_cast<int>(g_signal)};
  }
  return batch.lock;
}

namespace {

// The request of the options over `base`, the configuration the caller resolved (`origin`, its
// flags and --config file, names the file in the errors of values it set): the checks of the
// flags, in their order, each a UsageError naming the flag. o.config is not read.
BatchRequest batch_request(const BatchOptions& o, const Config& base, const ConfigOptions& origin) {
  // Everything the user typed is checked before anything is written.
  BatchRequest r;
  r.sweep = make_sweep(o, base);
  check_sweep(base, r.sweep, origin);
  try {
    r.shard = parse_shard(o.shard);
  } catch (const std::invalid_argument& e) {
    throw UsageError(std::string("--shard: ") + e.what());
  }
  check_ns(o.ns);
  r.precision = precision_rule(precision_flags(o), o.runs, o.ns);
  r.out = o.out;
  r.base = base;
  r.targets = o.targets;
  r.resume = o.resume;
  r.threads = o.threads;
  r.ns = o.ns;
  r.quiet = o.quiet;
  r.hooks.assign(o.plugins.begin(), o.plugins.end());
  r.drawing_backend = drawing_backend;
  return r;
}

// Runs (or, with resume, finishes or extends to more runs) the batch in o.out; with --plan,
// checks the same flags and prints what is left to run and its cost instead, writing nothing.
void batch_command(const BatchOptions& o) {
  BatchRequest r = batch_request(o, resolve_config(o.config, /*check=*/false), o.config);
  if (!o.plan) {
    run_batch_request(std::move(r));
    return;
  }
  std::vector<PlanLine> lines;
  for (const PointCost& c : plan_batch(r)) lines.push_back({{}, c});
  print_plan({o.out, {}, r.sweep.runs, r.precision.enabled(), o.threads}, lines);
}

// --shapes, --apertures, --runs: the sweep of a batch.
void add_sweep_flags(CLI::App& sub, BatchOptions& o) {
  sub.add_option("--shapes", o.shapes,
                 "comma-separated shapes (" + shape_names_joined() + ") or all [default: --shape]")
      ->type_name("LIST")
      ->check(non_empty_list("shape names, comma-separated, or all"));
  sub.add_option("--apertures", o.apertures,
                 "comma-separated apertures in d, each a number or start:stop:step (inclusive) "
                 "[default: --aperture]")
      ->type_name("LIST")
      ->check(non_empty_list("apertures in d, comma-separated, each a number or start:stop:step"));
  sub.add_option("--runs", o.runs, "runs per shape and aperture")
      ->capture_default_str()
      ->check(CLI::Range(int64_t{1}, int64_t{100000000}));
}

}  // namespace

void add_batch_command(CLI::App& app, std::vector<std::shared_ptr<BatchPlugin>> plugins) {
  auto o = std::make_shared<BatchOptions>();
  o->plugins = std::move(plugins);
  CLI::App* sub = app.add_subcommand(
      "batch",
      "Run a sweep of avalanches (shapes x apertures x runs), one Box2D world per thread. Each "
      "(shape, run) packing is settled once and discharged through every aperture. Writes "
      "DIR/runs.csv as runs finish, then DIR/summary.csv, DIR/distribution.csv, "
      "DIR/metadata.json; prints the summary.");
  add_sweep_flags(*sub, *o);
  sub->add_option("--out", o->out, "output directory (created if needed)")
      ->required()
      ->type_name("DIR");
  sub->add_option("--threads", o->threads, "worker threads, one world each [default: all cores]")
      ->check(CLI::Range(0, 4096));
  sub->add_option("--shard", o->shard,
                  "run only shard i of n (0-based, 0 <= i < n, as Slurm's SLURM_ARRAY_TASK_ID): "
                  "unit k of the sweep goes to shard k mod n; merge shards with clogbox stats")
      ->capture_default_str()
      ->type_name("i/n");
  sub->add_flag("--resume", o->resume,
                "finish a killed or stopped batch in --out: checks it was started with the same "
                "configuration, then runs only the missing runs");
  sub->add_option("--N", o->ns, "the N of the J_N columns")
      ->delimiter(',')
      ->capture_default_str()
      ->type_name("LIST");
  o->precision.add_to(
      *sub,
      {"run each (shape, D) point until the 95% Wilson intervals of its J_N (--N) are about +-H: "
       "a pilot of --min-runs fixes the point's final size, at most --max-runs (docs/cli.md)",
       "--runs"});
  sub->add_option("--targets", o->targets,
                  "with --precision and --shard: the points' final sizes, fixed by a merge of the "
                  "shards' pilots (clogbox stats SHARD_DIRS... --out DIR; docs/cli.md)")
      ->type_name("DIR");
  sub->add_flag("--plan", o->plan,
                "run and write nothing: per point, the runs done and left (to --runs) and the "
                "core-hours left, from the seconds the journal's runs took")
      ->excludes("--shard")
      ->excludes("--targets");
  sub->add_flag("--quiet", o->quiet, "no progress on stderr");
  add_config_flags(*sub, o->config);
  for (const auto& p : o->plugins) p->add_flags(*sub);
  sub->callback([o] {
    drop_duplicates(o->ns);
    batch_command(*o);
  });
}

}  // namespace clogbox::cli

// `clogbox study FILE --out DIR`: every arm of a study file over its sweeps, one batch directory
// each (OUT/<arm>/<sweep>), then OUT/study.csv, OUT/study.png and a table of every arm at every
// point. The arms share the seeds, so each is also compared with the first (the default) run for
// run: OUT/study_paired.csv and a paired table per sweep (study_report.h).
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>
#include <sstream>

#include "batch_command.h"
#include "clogbox/batch.h"
#include "clogbox/file_io.h"
#include "clogbox/number_format.h"
#include "clogbox/run_cost.h"
#include "clogbox/study.h"
#include "commands.h"
#include "gl_flag.h"
#include "plan_table.h"
#include "study_merge.h"
#include "study_report.h"

namespace clogbox::cli {

namespace {

struct StudyOptions {
  std::string file, out, arms, sweeps;  // arms, sweeps: empty for all of the file's
  std::string shard = "0/1";
  std::vector<std::string> merge;  // --merge: the shards' study directories
  int64_t runs = 0;                // 0: the study file's
  int threads = 0;
  bool resume = false, report = false, plan = false, quiet = false, figure = true;
  std::vector<int> ns = {15, 50};
  // --precision H, --min-runs, --max-runs as for batch; --precision over the file's "precision".
  PrecisionFlagSet precision;
};

// The arms or sweeps of the file that `list` names (comma-separated; empty: all of them), in the
// list's order; UsageError naming `flag` and the names allowed for a name the file lacks.
template <typename Item>
std::vector<const Item*> chosen(const std::vector<Item>& all, const std::string& list,
                                const std::string& flag, const std::string& what) {
  std::vector<const Item*> out;
  if (list.empty()) {
    for (const Item& item : all) out.push_back(&item);
    return out;
  }
  std::stringstream ss(list);
  std::string name;
  while (std::getline(ss, name, ',')) {
    const Item* found = nullptr;
    for (const Item& item : all)
      if (item.name == name) found = &item;
    if (!found) {
      std::string names;
      for (const Item& item : all) names += (names.empty() ? "" : ", ") + item.name;
      throw UsageError(flag + ": no " + what + " '" + name + "' in the study; allowed: " + names);
    }
    out.push_back(found);
  }
  return out;
}

// The batch of one arm over one sweep: the arm's configuration, the sweep's points, the study's
// runs, precision rule and shard.
BatchRequest arm_request(const StudyPlan& plan, const StudyArm& arm, const StudySweep& sweep,
                         const StudyOptions& o, const PrecisionRule& rule, int64_t runs,
                         const ShardSpec& shard) {
  BatchRequest r;
  r.out = study_batch_dir(o.out, arm, sweep);
  try {
    r.base = arm_config(plan, arm);
    r.sweep = study_sweep(sweep, rule.enabled() ? rule.max_runs : runs);
  } catch (const std::exception& e) {  // parse_study checked both: not reached from a loaded plan
    throw UsageError(o.file + ": " + e.what());
  }
  check_sweep(r.base, r.sweep, {});
  r.precision = rule;
  r.shard = shard;
  std::error_code ec;
  r.resume = std::filesystem::exists(r.out + "/batch.json", ec);
  r.threads = o.threads;
  r.ns = o.ns;
  r.quiet = o.quiet;
  r.drawing_backend = drawing_backend;
  return r;
}

// Creates OUT (refused if it holds a study and there is no --resume), copies the study file there,
// then runs or resumes every chosen arm over its sweeps.
void run_arms(const StudyPlan& plan, const std::string& study_text,
              const std::vector<const StudyArm*>& arms,
              const std::vector<const StudySweep*>& sweeps, const StudyOptions& o,
              const PrecisionRule& rule, int64_t runs, const ShardSpec& shard) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (fs::exists(o.out, ec) && !fs::is_empty(o.out, ec) && !o.resume)
    throw UsageError("--out: " + o.out +
                     " already holds a study; add --resume to finish or extend it, or choose "
                     "another directory");
  fs::create_directories(o.out, ec);
  if (ec) throw UsageError("--out: cannot create " + o.out + ": " + ec.message());
  write_file_atomically(o.out + "/study.json", study_text);
  const std::string runs_text = rule.enabled() ? "precision +-" + format_double(rule.halfwidth) +
                                                     ", at most " + std::to_string(rule.max_runs)
                                               : std::to_string(runs);
  for (const StudyArm* arm : arms)
    for (const StudySweep* sweep : sweeps) {
      if (!arm->runs_sweep(sweep->name)) continue;
      BatchRequest request = arm_request(plan, *arm, *sweep, o, rule, runs, shard);
      std::fprintf(stderr, "clogbox study: arm %s, sweep %s (%s at D = %s), %s runs -> %s\n",
                   arm->name.c_str(), sweep->name.c_str(), sweep->shapes.c_str(),
                   sweep->apertures.c_str(), runs_text.c_str(), request.out.c_str());
      run_batch_request(std::move(request));  // a signal stops it (ExitStatus) and the study
    }
}

// --plan: every chosen arm's batch over each sweep planned as it would run (plan_batch: checked
// against its batch.json), in one table; nothing runs or is written.
void plan_arms(const StudyPlan& plan, const std::vector<const StudyArm*>& arms,
               const std::vector<const StudySweep*>& sweeps, const StudyOptions& o,
               const PrecisionRule& rule, int64_t runs) {
  std::vector<PlanLine> lines;
  for (const StudyArm* arm : arms)
    for (const StudySweep* sweep : sweeps) {
      if (!arm->runs_sweep(sweep->name)) continue;
      const BatchRequest request = arm_request(plan, *arm, *sweep, o, rule, runs, {});
      for (const PointCost& c : plan_batch(request)) lines.push_back({{arm->name, sweep->name}, c});
    }
  print_plan(
      {o.out, {"arm", "sweep"}, rule.enabled() ? rule.max_runs : runs, rule.enabled(), o.threads},
      lines);
}

// --shard, checked before anything runs. A precision rule fixes each point's size from its
// whole pilot, which no shard holds alone: such a study runs unsharded (or its batches as
// `batch --precision --shard --targets`, docs/cli.md).
ShardSpec study_shard(const StudyOptions& o, const PrecisionRule& rule) {
  ShardSpec shard;
  try {
    shard = parse_shard(o.shard);
  } catch (const std::invalid_argument& e) {
    throw UsageError(std::string("--shard: ") + e.what());
  }
  if (shard.count > 1 && rule.enabled())
    throw UsageError("--shard " + o.shard +
                     " with a precision rule: each point's size is fixed by its whole pilot, "
                     "which no shard holds; run a precision study unsharded");
  return shard;
}

void study_command(const StudyOptions& o) {
  // Read once: the plan and the copy a study directory keeps (study.json) are of the same text.
  const std::optional<std::string> study_text = read_file(o.file);
  if (!study_text) throw UsageError(o.file + ": cannot read the study file");
  StudyPlan plan;
  try {
    plan = parse_study(*study_text, o.file);
  } catch (const StudyError& e) {
    throw UsageError(e.what());
  }
  const auto arms = chosen(plan.arms, o.arms, "--arms", "arm");
  const auto sweeps = chosen(plan.sweeps, o.sweeps, "--sweeps", "sweep");
  for (int n : o.ns)
    if (n < 1) throw UsageError("--N: " + std::to_string(n) + "; allowed: integers >= 1");
  // The batches' precision rule, checked here as the batch checks it, before the study writes
  // anything; the flag wins over the file's "precision".
  PrecisionFlags flags = o.precision.given();
  if (!o.merge.empty() && (flags.precision || flags.min_runs || flags.max_runs))
    throw UsageError(
        "--merge runs nothing: the shards' batches keep the precision rule they ran with; "
        "drop --precision, --min-runs and --max-runs");
  if (!flags.precision && plan.precision > 0) flags.precision = plan.precision;
  const int64_t runs = o.runs > 0 ? o.runs : plan.runs;
  const PrecisionRule rule = precision_rule(flags, runs, o.ns);
  const ShardSpec shard = study_shard(o, rule);
  if (o.plan) {  // runs and writes nothing
    plan_arms(plan, arms, sweeps, o, rule, runs);
    return;
  }
  if (!o.merge.empty()) {
    merge_study({*study_text, o.merge, o.out, o.ns, o.quiet}, arms, sweeps);
  } else if (!o.report) {
    run_arms(plan, *study_text, arms, sweeps, o, rule, runs, shard);
  }
  report_study(plan, o.out, o.ns, o.figure);
  if (shard.count > 1 && !o.quiet)
    std::fprintf(stderr,
                 "clogbox study: the table is shard %d/%d's alone; when every shard has run: "
                 "clogbox study %s --merge SHARD_DIRS... --out DIR\n",
                 shard.index, shard.count, o.file.c_str());
}

}  // namespace

void add_study_command(CLI::App& app) {
  auto o = std::make_shared<StudyOptions>();
  CLI::App* sub = app.add_subcommand(
      "study",
      "Run every arm of a study file (a configuration each, e.g. one modelling knob changed) over "
      "its sweeps with shared seeds: one batch directory per arm and sweep (OUT/ARM/SWEEP), then "
      "OUT/study.csv, OUT/study.png and a table, and each arm read run by run against the first "
      "(OUT/study_paired.csv, McNemar's test). --resume finishes or extends (more --runs) it; "
      "--shard i/n runs a share of it, --merge joins the shards.");
  sub->add_option("file", o->file, "study file (JSON), e.g. assets/studies/fidelity-screen.json")
      ->required()
      ->type_name("FILE");
  sub->add_option("--out", o->out, "study directory")->required()->type_name("DIR");
  CLI::Option* runs =
      sub->add_option("--runs", o->runs, "runs per shape and aperture [default: the study file's]")
          ->check(CLI::Range(int64_t{1}, int64_t{100000000}));
  sub->add_option("--arms", o->arms, "run only these arms (comma-separated names)")
      ->type_name("LIST");
  sub->add_option("--sweeps", o->sweeps,
                  "run only these sweeps (comma-separated names); the report still reads every "
                  "journal in --out")
      ->type_name("LIST");
  sub->add_option("--threads", o->threads, "worker threads, one world each [default: all cores]")
      ->check(CLI::Range(0, 4096));
  CLI::Option* resume =
      sub->add_flag("--resume", o->resume, "finish or extend a study already in --out");
  CLI::Option* shard =
      sub->add_option("--shard", o->shard,
                      "run only shard i of n of every batch (0-based, as batch --shard), into "
                      "its own --out; merge the shards with --merge")
          ->capture_default_str()
          ->type_name("i/n");
  CLI::Option* report =
      sub->add_flag("--report", o->report,
                    "run nothing: summarise the journals already in --out (study.csv, "
                    "study_paired.csv, study.png)");
  sub->add_flag("--plan", o->plan,
                "run and write nothing: per arm, sweep and point, the runs done and left (to "
                "--runs) and the core-hours left, from the seconds the journals' runs took")
      ->excludes(shard)
      ->excludes(report);
  sub->add_flag("!--no-figure", o->figure, "do not render study.png");
  sub->add_option("--N", o->ns, "the N of the J_N columns")
      ->delimiter(',')
      ->capture_default_str()
      ->type_name("LIST");
  o->precision.add_to(
      *sub, {"every batch runs each (shape, D) point until its J_N intervals are about +-H, as "
             "batch --precision [default: the study file's \"precision\", if any]",
             "--runs"});
  sub->add_option("--merge", o->merge,
                  "run nothing: merge these shard directories (each --out of clogbox study FILE "
                  "--shard i/n) into the new study directory --out, then report")
      ->type_name("DIR...")
      ->excludes(resume)
      ->excludes(shard)
      ->excludes(report)
      ->excludes("--plan")
      ->excludes(runs);
  sub->add_flag("--quiet", o->quiet, "no progress on stderr");
  add_gl_flag(*sub);
  sub->callback([o] {
    drop_duplicates(o->ns);
    study_command(*o);
  });
}

}  // namespace clogbox::cli

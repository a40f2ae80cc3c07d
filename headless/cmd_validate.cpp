// `clogbox validate`: runs the six shapes of the paper at small apertures and prints each of the
// paper's shape claims with the intervals behind it: holds, fails, or not resolved at this
// sample size. Exit 0 when no claim fails, 1 when one fails, 2 on bad input.
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <memory>

#include "batch_command.h"
#include "clogbox/claims.h"
#include "clogbox/journal.h"
#include "clogbox/run_cost.h"
#include "clogbox/study.h"
#include "commands.h"
#include "gl_flag.h"
#include "plan_table.h"

namespace clogbox::cli {

namespace {

struct ValidateOptions {
  ConfigOptions config;
  bool quick = false, resume = false, quiet = false, plan = false;
  std::string apertures, out;  // apertures empty: 3.5,4.5 (the paper's small D); out empty: temp
  std::string rule = "intervals";  // checked by the flag: intervals or difference
  int64_t runs = 0;                // 0: 100 (quick: 8)
  int threads = 0;
  PrecisionFlagSet precision;
};

// The small silo of --quick: a few minutes on two cores, enough to see the pipeline give verdicts
// (most claims are then not resolved: that is what a small sample honestly says).
const Settings kQuickSilo = {
    {"grains", "150"}, {"width", "10"}, {"height", "25"}, {"clog-timeout", "1"}};

// The six shapes of the paper at the apertures, every flag checked (UsageError naming it) before
// anything is written; out and resume are the caller's.
BatchRequest validate_request(const ValidateOptions& o) {
  const std::vector<int> ns = {15, 50};
  const int64_t runs = o.runs > 0 ? o.runs : o.quick ? 8 : 100;
  BatchRequest r;
  r.precision = precision_rule(o.precision.given(), runs, ns);
  if (o.out.empty() && o.resume)
    throw UsageError("--resume: needs --out DIR (the batch to finish)");
  if (o.out.empty() && o.plan)
    throw UsageError(
        "--plan: needs --out DIR (the batch to plan; run a few runs there first, "
        "e.g. --runs 2, to measure their cost)");
  ConfigOptions config = o.config;
  if (o.quick) {  // the small silo first: the user's own flags still win
    Settings s = kQuickSilo;
    s.insert(s.end(), config.overrides.begin(), config.overrides.end());
    config.overrides = s;
  }
  r.base = resolve_config(config, /*check=*/false);
  r.sweep.shapes = parse_shape_list("disk,triangle,square,pentagon,hexagon,heptagon");
  try {
    r.sweep.apertures = parse_aperture_list(!o.apertures.empty() ? o.apertures : "3.5,4.5");
  } catch (const std::invalid_argument& e) {
    throw UsageError(std::string("--apertures: ") + e.what());
  }
  r.sweep.runs = r.precision.enabled() ? r.precision.max_runs : runs;
  check_sweep(r.base, r.sweep, config);
  r.threads = o.threads;
  r.ns = ns;
  r.quiet = o.quiet;
  r.drawing_backend = drawing_backend;
  return r;
}

void validate_command(const ValidateOptions& o) {
  BatchRequest request = validate_request(o);
  request.resume = o.resume;
  request.out = o.out;
  if (o.plan) {  // what the batch has left and its cost; nothing runs or is written
    std::vector<PlanLine> lines;
    for (const PointCost& c : plan_batch(request)) lines.push_back({{}, c});
    print_plan({o.out, {}, request.sweep.runs, request.precision.enabled(), o.threads}, lines);
    return;
  }
  namespace fs = std::filesystem;
  std::string temp;
  if (request.out.empty()) {
    std::string pattern = (fs::temp_directory_path() / "clogbox-validate-XXXXXX").string();
    if (!::mkdtemp(pattern.data())) throw std::runtime_error("cannot create a temporary directory");
    temp = request.out = pattern;
  }
  const std::string journal = request.out + "/runs.csv";
  try {
    run_batch_request(std::move(request));
  } catch (...) {
    if (!temp.empty()) fs::remove_all(temp);
    throw;
  }
  const JournalContents contents = read_journal(journal);
  if (!temp.empty()) fs::remove_all(temp);
  const VerdictRule rule =
      o.rule == "difference" ? VerdictRule::kDifference : VerdictRule::kIntervals;
  const auto claims = evaluate_paper_claims(journal_statistics(contents.records, {15, 50}), rule);
  std::printf("\n%s\n", verdict_rule_heading(rule).c_str());
  std::fputs(format_claims(claims, rule).c_str(), stdout);
  std::fflush(stdout);
  for (const auto& c : claims)
    if (c.verdict == Verdict::kFails) throw ExitStatus{1};
}

}  // namespace

void add_validate_command(CLI::App& app) {
  auto o = std::make_shared<ValidateOptions>();
  CLI::App* sub = app.add_subcommand(
      "validate",
      "Check the paper's shape claims statistically: run the six shapes at small apertures and "
      "print each claim (disks vs polygons, triangles vs squares, heptagons vs disks, the J_15 "
      "ordering) with its intervals and holds / fails / not resolved at this sample size. Exit "
      "0 when none fails, 1 when one fails.");
  sub->add_flag("--quick", o->quick,
                "a small silo (150 grains, 10 x 25 d, 1 s window) and 8 runs per point: "
                "minutes, for CI");
  sub->add_option("--apertures", o->apertures,
                  "apertures in d [default: 3.5,4.5]; claims at small D use "
                  "the smallest")
      ->type_name("LIST")
      ->check(non_empty_list("apertures in d, comma-separated, each a number or start:stop:step"));
  sub->add_option("--runs", o->runs, "runs per shape and aperture [default: 100; --quick: 8]")
      ->check(CLI::Range(int64_t{1}, int64_t{100000000}));
  sub->add_option("--out", o->out,
                  "keep the batch in this directory [default: a temporary one, removed]")
      ->type_name("DIR");
  sub->add_flag("--resume", o->resume, "finish or extend the batch in --out");
  sub->add_option("--rule", o->rule,
                  "how a comparison is judged: intervals (the two 95% Wilson intervals "
                  "disjoint, conservative) or difference (the 95% interval of the difference "
                  "excludes 0: the 5% test) [default: intervals]")
      ->type_name("RULE")
      ->check(CLI::IsMember({"intervals", "difference"}));
  sub->add_option("--threads", o->threads, "worker threads [default: all cores]")
      ->check(CLI::Range(0, 4096));
  o->precision.add_to(*sub,
                      {"run each (shape, D) point until its J_N intervals are about +-H, as batch "
                       "--precision (--runs is then the most per point)",
                       "--runs"});
  sub->add_flag("--plan", o->plan,
                "run and write nothing: per point, the runs done in --out and left and the "
                "core-hours left, from the seconds the journal's runs took");
  sub->add_flag("--quiet", o->quiet, "no progress on stderr");
  add_config_flags(*sub, o->config);
  sub->callback([o] { validate_command(*o); });
}

}  // namespace clogbox::cli

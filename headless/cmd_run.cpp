// `clogbox run`: one avalanche, printed as a JSON object on stdout.
#include <chrono>
#include <cstdio>
#include <memory>

#include "clogbox/simulation.h"
#include "commands.h"
#include "dump_flags.h"
#include "result_json.h"

namespace clogbox::cli {

namespace {

struct RunOptions {
  ConfigOptions config;
  DumpOptions dump;
  int64_t run_index = -1;
  bool compact = false;
};

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

void run_command(const RunOptions& o) {
  const Config config = resolve_config(o.config);
  const DumpSchedule schedule = dump_schedule(o.dump);
  std::unique_ptr<StateDump> dump;
  if (schedule.any()) {
    check_dump_directory(o.dump.dir, /*may_hold_files=*/false);
    create_dump_directory(o.dump.dir);
    dump = std::make_unique<StateDump>(o.dump.dir, schedule);
  }
  // --run-index reproduces one line of a batch journal: the batch derives every run's seed
  // from its base seed, the shape and the run index.
  const uint64_t seed =
      o.run_index >= 0 ? derive_run_seed(config.seed, config.shape, o.run_index) : config.seed;
  RunTimings timings;
  auto t0 = std::chrono::steady_clock::now();
  // Settle and discharge separately (this is what run_avalanche does) to time both halves.
  const Packing packing = settle_packing(config, seed);
  timings.settle_wall_s = seconds_since(t0);
  t0 = std::chrono::steady_clock::now();
  RunResult result = discharge_packing(config, packing, seed, dump.get());
  timings.discharge_wall_s = seconds_since(t0);
  if (dump)  // stdout stays the JSON alone
    std::fprintf(stderr, "clogbox run: %zu frame%s in %s (states.pvd, walls.vtp)%s\n",
                 dump->frames().size(), dump->frames().size() == 1 ? "" : "s", o.dump.dir.c_str(),
                 result.outcome == Outcome::kUnsettled ? "; none: the packing never settled" : "");
  const std::string text = run_result_json(config, result, timings, o.compact ? -1 : 2);
  std::printf("%s\n", text.c_str());
  std::fflush(stdout);
}

}  // namespace

void add_run_command(CLI::App& app) {
  auto options = std::make_shared<RunOptions>();
  CLI::App* sub = app.add_subcommand(
      "run",
      "Run one avalanche (fill, settle, open, discharge until the clog rule decides) and print "
      "it as JSON: configuration, seed, outcome, s, arch, timings.");
  add_config_flags(*sub, options->config);
  sub->add_option("--run-index", options->run_index,
                  "use the seed a batch gives run R: derive_run_seed(--seed, --shape, R)")
      ->type_name("R")
      ->check(integer_in(0, INT64_MAX));
  sub->add_flag("--compact", options->compact, "print the JSON on one line");
  add_dump_flags(*sub, options->dump, "one step_<step>.vtp per frame");
  sub->callback([options] { run_command(*options); });
}

}  // namespace clogbox::cli

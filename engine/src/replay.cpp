#include "clogbox/replay.h"

#include <cinttypes>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <optional>

#include "clogbox/file_io.h"
#include "clogbox/number_format.h"

namespace clogbox {

namespace fs = std::filesystem;

ReplayDirectory open_replay_directory(const std::string& dir) {
  ReplayDirectory d;
  d.dir = dir;
  d.manifest_path = (fs::path(dir) / "batch.json").string();
  d.journal_path = (fs::path(dir) / "runs.csv").string();
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) throw ReplayError(dir + ": not a directory");
  if (!fs::exists(d.journal_path, ec))
    throw ReplayError(dir + ": no journal " + d.journal_path +
                      " (not a batch or reproduce directory)");
  if (!fs::exists(d.manifest_path, ec))
    throw ReplayError(dir + ": no " + d.manifest_path +
                      ", so no configuration to rebuild the runs from");
  const std::optional<std::string> text = read_file(d.manifest_path);
  if (!text) throw ReplayError(d.manifest_path + ": cannot read the batch manifest");
  try {
    d.manifest = manifest_from_json(*text, d.manifest_path);
    d.records = read_journal(d.journal_path, &d.manifest.config).records;
  } catch (const std::exception& e) {  // invalid_argument (manifest) or JournalError
    throw ReplayError(e.what());
  }
  return d;
}

ReplayTarget replay_target(const ReplayDirectory& d, const JournalRecord& record) {
  ReplayTarget t;
  t.dir = d.dir;
  t.avalanche = record.avalanche;
  t.record = record;
  t.config = run_config(d.manifest.config, record.shape, record.aperture);
  if (auto errors = validate(t.config); !errors.empty())
    throw ReplayError(d.manifest_path + ": " + format_errors(errors));
  t.seed = derive_run_seed(d.manifest.config.seed, record.shape, record.run);
  return t;
}

ReplayTarget find_replay_target(const ReplayDirectory& d, Shape shape, double aperture, int64_t run,
                                int avalanche) {
  int64_t max_run = -1;
  for (const auto& r : d.records) {
    if (r.shape != shape || std::abs(r.aperture - aperture) > 1e-9) continue;
    max_run = std::max(max_run, r.run);
    if (r.run == run && r.avalanche == avalanche) return replay_target(d, r);
  }
  const std::string where = shape_name(shape) + " at D = " + format_double(aperture);
  throw ReplayError("run " + std::to_string(run) +
                    (avalanche ? " avalanche " + std::to_string(avalanche) : "") +
                    ": no journal line for " + where + " in " + d.journal_path +
                    (max_run < 0 ? " (none at all for " + where + ")"
                                 : " (its runs there go up to " + std::to_string(max_run) + ")"));
}

ReplayStart begin_replay(const Config& config, uint64_t seed, int avalanche) {
  ReplayStart start;
  start.sim = std::make_unique<Simulation>(config, seed);
  Simulation& sim = *start.sim;
  sim.load(settle_packing(config, seed));
  if (sim.phase() != Phase::kSettled) return start;
  sim.open_aperture();
  for (int index = 0; index < avalanche; ++index) {
    while (!phase_is_final(sim.phase())) sim.advance(1 << 20);
    // Only the unclog protocol has later avalanches in the same fill.
    if (sim.sequence_done() || config.protocol != Protocol::kUnclog) return start;
    sim.perturb();
  }
  start.reached = true;
  return start;
}

const RunResult& replay_result(const Simulation& sim) {
  return sim.results().empty() ? sim.result() : sim.results().back();
}

Replayed replay_avalanche(const Config& config, uint64_t seed, int avalanche,
                          const std::function<void(const Simulation&, double)>& on_step) {
  ReplayStart start = begin_replay(config, seed, avalanche);
  Simulation& sim = *start.sim;
  const bool filmed = start.reached && on_step;
  const double t0 = sim.time();
  if (filmed) on_step(sim, 0);
  while (!phase_is_final(sim.phase())) {
    if (!filmed) {
      sim.advance(1 << 20);
      continue;
    }
    sim.step();
    on_step(sim, sim.time() - t0);
  }
  return Replayed{replay_result(sim), sim.frame()};
}

ReplayVerdict compare_replay(const ReplayTarget& t, const RunResult& r) {
  char mine[17], theirs[17];
  std::snprintf(mine, sizeof mine, "%016" PRIx64, r.state_hash);
  std::snprintf(theirs, sizeof theirs, "%016" PRIx64, t.record.state_hash);
  ReplayVerdict v;
  v.exact = r.state_hash == t.record.state_hash && r.s == t.record.s &&
            r.outcome == t.record.outcome && r.seed == t.record.seed;
  char line[512];
  if (v.exact) {
    std::snprintf(line, sizeof line,
                  "replayed exactly: %s at D = %s run %lld%s: %s, s = %d, "
                  "state_hash %s",
                  shape_name(t.config.shape).c_str(), format_double(t.config.aperture).c_str(),
                  static_cast<long long>(t.record.run),
                  t.avalanche ? (" avalanche " + std::to_string(t.avalanche)).c_str() : "",
                  outcome_name(r.outcome), r.s, mine);
  } else {
    std::snprintf(line, sizeof line,
                  "replay differs from the journal: s = %d (journal %d), %s (journal %s), "
                  "state_hash %s (journal %s), seed %llu (journal %llu); another build or machine "
                  "can do this (Box2D is exact only for one binary on one machine)",
                  r.s, t.record.s, outcome_name(r.outcome), outcome_name(t.record.outcome), mine,
                  theirs, static_cast<unsigned long long>(r.seed),
                  static_cast<unsigned long long>(t.record.seed));
  }
  v.line = line;
  return v;
}

}  // namespace clogbox

#include "replay_from.h"

#include <cinttypes>
#include <cmath>
#include <filesystem>

#include "batch_files.h"
#include "clogbox/batch.h"
#include "clogbox/config_io.h"

namespace clogbox::cli {

namespace fs = std::filesystem;

void add_from_flags(CLI::App& app, FromOptions& from) {
  app.add_option("--from", from.dir,
                 "replay a run of this batch or reproduce directory (its batch.json and "
                 "runs.csv), chosen by --shape, --aperture, --run and --avalanche")
      ->type_name("DIR");
  app.add_option("--run", from.run, "with --from: the run index K of the journal line")
      ->type_name("K")
      ->check(integer_in(0, INT64_MAX));
  app.add_option("--avalanche", from.avalanche,
                 "with --from, under --protocol unclog: the avalanche of the run's fill "
                 "[default: 0]")
      ->type_name("A")
      ->check(integer_in(0, 1000000));
}

namespace {

std::string override_of(const ConfigOptions& flags, const std::string& field) {
  std::string value;
  for (const auto& [f, text] : flags.overrides)
    if (f == field) value = text;
  return value;
}

}  // namespace

ReplayTarget resolve_from(const FromOptions& from, const ConfigOptions& flags) {
  ReplayTarget t;
  t.dir = from.dir;
  t.avalanche = from.avalanche;
  if (!flags.config_file.empty())
    throw UsageError("--config: with --from the configuration is DIR/batch.json's; leave it out");
  for (const auto& [field, text] : flags.overrides)
    if (field != "shape" && field != "aperture")
      throw UsageError("--" + field + ": with --from the configuration is " + from.dir +
                       "/batch.json's; only --shape and --aperture choose the run");
  const std::string shape_text = override_of(flags, "shape");
  const std::string aperture_text = override_of(flags, "aperture");
  if (shape_text.empty() || aperture_text.empty() || from.run < 0)
    throw UsageError("--from " + from.dir +
                     ": give the run with --shape S --aperture D --run K (and --avalanche A)");
  const BatchPaths paths(from.dir);
  if (!fs::is_directory(from.dir)) throw UsageError("--from " + from.dir + ": not a directory");
  if (!fs::exists(paths.journal))
    throw UsageError("--from " + from.dir + ": no journal " + paths.journal +
                     " (not a batch or reproduce directory)");
  const auto manifest = read_manifest(paths.manifest);
  if (!manifest)
    throw UsageError("--from " + from.dir + ": no " + paths.manifest +
                     ", so no configuration to rebuild the run from");
  const auto shape = parse_shape(shape_text);
  if (!shape)
    throw UsageError("--shape: unknown shape '" + shape_text +
                     "'; allowed: " + shape_names_joined());
  const double aperture = std::strtod(aperture_text.c_str(), nullptr);
  t.config = run_config(manifest->config, *shape, aperture);
  check_config(t.config, "--from " + from.dir);
  std::vector<JournalRecord> records;
  try {
    records = read_journal(paths.journal, &manifest->config).records;
  } catch (const JournalError& e) {
    throw UsageError(std::string("--from: ") + e.what());
  }
  int64_t max_run = -1;
  for (const auto& r : records) {
    if (r.shape != *shape || std::abs(r.aperture - aperture) > 1e-9) continue;
    max_run = std::max(max_run, r.run);
    if (r.run == from.run && r.avalanche == from.avalanche) {
      t.record = r;
      t.seed = derive_run_seed(manifest->config.seed, *shape, from.run);
      return t;
    }
  }
  std::string where = shape_name(*shape) + " at D = " + format_double(aperture);
  throw UsageError("--run " + std::to_string(from.run) +
                   (from.avalanche ? " --avalanche " + std::to_string(from.avalanche) : "") +
                   ": no journal line for " + where + " in " + paths.journal +
                   (max_run < 0 ? " (none at all for " + where + ")"
                                : " (its runs there go up to " + std::to_string(max_run) + ")"));
}

Replayed replay_avalanche(const Config& config, uint64_t seed, int avalanche,
                          const std::function<void(const Simulation&, double)>& on_step) {
  Simulation sim(config, seed);
  sim.load(settle_packing(config, seed));
  Replayed out;
  if (sim.phase() != Phase::kSettled) {
    out.result = sim.result();
    out.final_frame = sim.frame();
    return out;
  }
  sim.open_aperture();
  for (int index = 0;; ++index) {
    const bool filmed = index == avalanche;
    const double t0 = sim.time();
    if (filmed && on_step) on_step(sim, 0);
    while (!phase_is_final(sim.phase())) {
      if (!filmed || !on_step) {
        sim.advance(1 << 20);
        continue;
      }
      sim.step();
      on_step(sim, sim.time() - t0);
    }
    if (filmed || sim.sequence_done() || config.protocol != Protocol::kUnclog) break;
    sim.perturb();
  }
  out.result = sim.results().empty() ? sim.result() : sim.results().back();
  out.final_frame = sim.frame();
  return out;
}

bool report_replay(const ReplayTarget& t, const RunResult& r, std::FILE* out) {
  char mine[17], theirs[17];
  std::snprintf(mine, sizeof mine, "%016" PRIx64, r.state_hash);
  std::snprintf(theirs, sizeof theirs, "%016" PRIx64, t.record.state_hash);
  const bool exact = r.state_hash == t.record.state_hash && r.size == t.record.s &&
                     r.outcome == t.record.outcome && r.seed == t.record.seed;
  if (exact) {
    std::fprintf(out, "replayed exactly: %s at D = %s run %lld: %s, s = %d, state_hash %s\n",
                 shape_name(t.config.shape).c_str(), format_double(t.config.aperture).c_str(),
                 static_cast<long long>(t.record.run), outcome_name(r.outcome), r.size, mine);
    return true;
  }
  std::fprintf(out,
               "replay differs from the journal: s = %d (journal %d), %s (journal %s), state_hash "
               "%s (journal %s), seed %llu (journal %llu); another build or machine can do this "
               "(Box2D is exact only for one binary on one machine)\n",
               r.size, t.record.s, outcome_name(r.outcome), outcome_name(t.record.outcome), mine,
               theirs, static_cast<unsigned long long>(r.seed),
               static_cast<unsigned long long>(t.record.seed));
  return false;
}

}  // namespace clogbox::cli

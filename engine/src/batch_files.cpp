#include "clogbox/batch_files.h"

#include <ctime>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "clogbox/batch_targets.h"
#include "clogbox/config_io.h"
#include "clogbox/file_io.h"

namespace clogbox {

BatchPaths::BatchPaths(const std::string& d)
    : dir(d),
      manifest(d + "/batch.json"),
      journal(d + "/runs.csv"),
      summary(d + "/summary.csv"),
      distribution(d + "/distribution.csv"),
      metadata(d + "/metadata.json") {}

std::optional<BatchManifest> read_manifest(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) return std::nullopt;
  const std::optional<std::string> text = read_file(path);
  if (!text) throw BatchError(path + ": cannot read the batch manifest");
  try {
    return manifest_from_json(*text, path);
  } catch (const std::invalid_argument& e) {
    throw BatchError(e.what());
  }
}

void refuse_other_configuration(const std::string& flag, const std::string& path,
                                const BatchManifest& stored, const BatchManifest& now,
                                RunCountRule runs) {
  BatchManifest compared = stored;
  // More runs than the batch was started with only extend it (runs 0 .. stored-1 are a prefix of
  // the new sweep, with the same seeds); a plan may count any number.
  if (runs == RunCountRule::kAny || stored.sweep.runs < now.sweep.runs)
    compared.sweep.runs = now.sweep.runs;
  std::string diffs;
  for (const std::string& d : manifest_differences(compared, now))
    diffs += (diffs.empty() ? "" : "; ") + d;
  if (!diffs.empty())
    throw BatchError(flag + ": " + path +
                     " was started with another configuration (stored vs now): " + diffs);
}

void refuse_journal_without_manifest(const std::string& flag, const BatchPaths& paths) {
  throw BatchError(flag + ": " + paths.journal + " has no " + paths.manifest +
                   " beside it; cannot check it belongs to this configuration");
}

namespace {

std::string utc_now() {
  const std::time_t t = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&t, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buf;
}

std::string metadata_json(const std::vector<JournalRecord>& records, const std::vector<int>& ns,
                          const MetadataInfo& info) {
  nlohmann::ordered_json j;
  j["program"] = "clogbox";
  j["version"] = CLOGBOX_VERSION;
  j["command"] = info.command;
  j["written_utc"] = utc_now();
  if (info.manifest) {
    const auto manifest = nlohmann::ordered_json::parse(manifest_to_json(*info.manifest));
    j["config"] = manifest["config"];
    j["sweep"] = manifest["sweep"];
    j["seeds"] = {{"base_seed", info.manifest->config.seed},
                  {"rule",
                   "run seed = derive_run_seed(base_seed, shape, run): independent of "
                   "D; each run's seed is the seed column of runs.csv"}};
  }
  std::vector<std::string> shards;
  for (const auto& s : info.shards) shards.push_back(format_shard(s));
  j["shards"] = shards;
  j["journals"] = info.journals;
  j["runs_in_journals"] = records.size();
  j["expected_runs"] = info.expected_runs;
  j["complete"] = info.complete;
  j["J_N"] = ns;
  // The off-screen GL backend, when this command draws pictures (--gl; issue 14).
  if (const auto& gl = info.gl)
    j["gl"] = {
        {"backend", gl->backend}, {"requested", gl->requested}, {"description", gl->description}};
  // How the clog windows closed: the exact early end (every grain asleep), the optional
  // quiescence shortcut, or the full clog timeout (issue 5 asks how often each happens).
  int64_t asleep = 0, quiescent = 0, discharged = 0;
  for (const auto& r : records) {
    if (r.outcome == Outcome::kUnsettled) continue;
    ++discharged;
    asleep += r.window_ended_asleep;
    quiescent += r.window_ended_quiescent;
  }
  j["clog_window"] = {{"avalanches", discharged},
                      {"ended_asleep", asleep},
                      {"ended_quiescent", quiescent},
                      {"ended_full_window", discharged - asleep - quiescent}};
  if (info.command == "batch") {
    j["threads"] = info.threads;
    j["wall_seconds"] = info.wall_seconds;
  }
  j["files"] = {{"runs.csv", "one line per run (journal)"},
                {"summary.csv", "per shape and D: counts, s, J_N with 95% Wilson intervals"},
                {"distribution.csv", "per shape and D: n_s counts and normalised fractions"}};
  return j.dump(2) + "\n";
}

}  // namespace

std::vector<GroupStatistics> write_outputs(const std::string& dir,
                                           const std::vector<JournalRecord>& records,
                                           const std::vector<int>& ns, const MetadataInfo& info) {
  const BatchPaths paths(dir);
  std::optional<Protocol> known;
  if (info.manifest) known = info.manifest->config.protocol;
  auto groups = journal_statistics(records, ns, known);
  if (info.manifest) set_runs_targets(groups, known_targets(*info.manifest, records));
  const Protocol protocol = known.value_or(Protocol::kRefill);
  write_file_atomically(paths.summary, summary_csv(groups, ns, protocol));
  write_file_atomically(paths.distribution, distribution_csv(groups));
  write_file_atomically(paths.metadata, metadata_json(records, ns, info));
  return groups;
}

}  // namespace clogbox

// merge_batches: the journals of several batch directories (the shards of one sweep) as one
// batch, or one batch's summaries made again (batch_directory.h).
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <map>

#include "clogbox/batch_directory.h"
#include "clogbox/batch_targets.h"
#include "clogbox/file_io.h"
#include "clogbox/number_format.h"
#include "clogbox/precision.h"

namespace clogbox {

namespace {

// Journal lines equal but for the timing columns and unknown values: the same run computed
// twice.
bool same_run(const JournalRecord& a, const JournalRecord& b) {
  JournalRecord x = without_timing(a), y = without_timing(b);
  // A journal of an earlier version does not know the later columns: they cannot differ.
  if (!x.transient_arches || !y.transient_arches) x.transient_arches = y.transient_arches = {};
  return format_journal_record(x) == format_journal_record(y);
}

std::string describe(const RunKey& k) {
  return shape_name(k.shape) + " D=" + format_double(k.aperture) + " #" + std::to_string(k.run);
}

// What the inputs hold together.
struct Inputs {
  std::map<RunKey, JournalRecord> runs;
  std::optional<BatchManifest> manifest;  // the first input's; the others must agree
  std::string manifest_source;
  // With a precision rule: the final sizes the inputs' manifests hold (shards finished with
  // targets).
  std::map<PointKey, int64_t> stored_targets;
  std::vector<ShardSpec> shards;
  std::vector<std::string> journals;
};

void add_manifest(Inputs& in, const std::string& input, const std::string& dir,
                  const BatchManifest& m) {
  if (!in.manifest) {
    in.manifest = m;
    in.manifest_source = dir;
  } else if (auto diffs = manifest_differences(*in.manifest, m, /*compare_shard=*/false);
             !diffs.empty()) {
    throw BatchError(input + " is a batch of another configuration than " + in.manifest_source +
                     ": " + diffs.front());
  }
  merge_targets(in.stored_targets, "the batch.json of the inputs before " + input, m.targets,
                BatchPaths(dir.empty() ? "." : dir).manifest);
  if (std::none_of(in.shards.begin(), in.shards.end(), [&](const ShardSpec& s) {
        return s.index == m.shard.index && s.count == m.shard.count;
      }))
    in.shards.push_back(m.shard);
}

// One input: a batch directory, or a journal file by itself.
void add_input(Inputs& in, const std::string& input, std::FILE* notes) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const bool is_dir = fs::is_directory(input, ec);
  const std::string journal = is_dir ? BatchPaths(input).journal : input;
  const std::string dir = is_dir ? input : fs::path(input).parent_path().string();
  if (!fs::exists(journal, ec)) throw BatchError(input + ": no run journal (runs.csv) there");
  const auto manifest = read_manifest(BatchPaths(dir.empty() ? "." : dir).manifest);
  if (manifest) add_manifest(in, input, dir, *manifest);
  JournalContents contents;
  try {
    contents = read_journal(journal, manifest ? &manifest->config : nullptr);
  } catch (const JournalError& e) {
    throw BatchError(e.what());
  }
  if (contents.torn_tail && notes)
    std::fprintf(notes, "clogbox stats: %s ends with a torn line (a killed batch); ignored\n",
                 journal.c_str());
  for (const auto& r : contents.records) {
    auto [it, inserted] = in.runs.emplace(r.key(), r);
    if (!inserted && !same_run(it->second, r))
      throw BatchError(journal + ": run " + describe(r.key()) +
                       " differs from the same run in an earlier journal");
  }
  in.journals.push_back(journal);
}

// The merged sweep is the whole sweep: every shard of it. Its expected runs, whether the
// journals hold them all and, under a precision rule, the sizes the merged pilots fix.
void describe_whole_sweep(MetadataInfo& meta, const Inputs& in,
                          const std::vector<JournalRecord>& records, std::FILE* notes) {
  BatchManifest whole = *in.manifest;
  whole.shard = {0, 1};
  whole.targets.clear();
  std::map<PointKey, int64_t> targets;
  if (whole.precision.enabled()) {
    // The pilots complete in the merge fix their points' sizes (the shards could not: each
    // holds a share of every pilot). They go into the merged batch.json, for targets.
    targets = precision_targets(whole.precision, whole.sweep, records);
    if (notes)
      std::fputs(
          target_lines("stats", whole.precision, in.stored_targets, targets, records).c_str(),
          notes);
    merge_targets(targets, "the merged pilots", in.stored_targets, "the inputs' batch.json");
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
  meta.complete = static_cast<int64_t>(runs_done) == meta.expected_runs && targets.size() == points;
  if (!notes) return;
  if (whole.precision.enabled() && targets.size() < points)
    std::fprintf(notes,
                 "clogbox stats: precision: %zu of the %zu points' pilots are complete in the "
                 "journals; the others' sizes are not fixed yet\n",
                 targets.size(), points);
  else if (!meta.complete)
    std::fprintf(notes, "clogbox stats: %zu of the sweep's %lld runs are in the journals\n",
                 runs_done, static_cast<long long>(meta.expected_runs));
}

// A merged directory is a batch of its own: its journal sorted by key and, when the inputs had
// manifests, a batch.json for the whole sweep (so a resume can fill the gaps).
void write_merged_batch(const std::string& out, const std::vector<std::string>& journals,
                        const std::vector<JournalRecord>& records, const MetadataInfo& meta) {
  const BatchPaths paths(out);
  if (std::find(journals.begin(), journals.end(), paths.journal) != journals.end() ||
      std::filesystem::exists(paths.journal))
    throw BatchError("--out: " + out + " already holds a journal; choose a new directory");
  std::string text = journal_header();
  for (const auto& r : records) text += format_journal_record(r);
  if (meta.manifest) write_file_atomically(paths.manifest, manifest_to_json(*meta.manifest));
  write_file_atomically(paths.journal, text);
}

}  // namespace

MergeOutcome merge_batches(const MergeRequest& request) {
  namespace fs = std::filesystem;
  if (request.inputs.empty()) throw BatchError("no batch directory to merge");
  check_ns(request.ns);
  // Where the outputs go: out, or the one batch directory given; several without out are only
  // summarised. The directory written is locked (one writer at a time) before it is read.
  std::string out_dir = request.out;
  if (out_dir.empty() && request.inputs.size() == 1 && fs::is_directory(request.inputs[0]))
    out_dir = request.inputs[0];
  std::shared_ptr<DirectoryLock> lock;
  if (std::error_code ec; !out_dir.empty() && fs::is_directory(out_dir, ec))
    lock = lock_directory(out_dir, "stats", request.out.empty() ? "" : "--out");
  Inputs in;
  for (const auto& input : request.inputs) add_input(in, input, request.notes);
  std::vector<JournalRecord> records;
  for (auto& [key, r] : in.runs) records.push_back(r);

  MetadataInfo meta;
  meta.command = "stats";
  meta.journals = in.journals;
  meta.shards = in.shards;
  if (in.manifest)
    describe_whole_sweep(meta, in, records, request.notes);
  else
    meta.expected_runs = static_cast<int64_t>(records.size());

  MergeOutcome outcome;
  outcome.precision = in.manifest && in.manifest->precision.enabled();
  if (out_dir.empty()) {
    outcome.groups = journal_statistics(records, request.ns);
    return outcome;
  }
  std::error_code ec;
  fs::create_directories(out_dir, ec);
  if (ec) throw BatchError("--out: cannot create " + out_dir + ": " + ec.message());
  if (!lock) lock = lock_directory(out_dir, "stats");
  if (!request.out.empty()) write_merged_batch(out_dir, in.journals, records, meta);
  if (request.drawing_backend) meta.gl = request.drawing_backend();
  outcome.groups = write_outputs(out_dir, records, request.ns, meta);
  return outcome;
}

}  // namespace clogbox

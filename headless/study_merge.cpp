// The shards of a study merged (study_merge.h).
#include "study_merge.h"

#include <cstdio>
#include <filesystem>
#include <optional>

#include "clogbox/batch_directory.h"
#include "clogbox/file_io.h"
#include "gl_flag.h"
#include "usage_error.h"

namespace clogbox::cli {

namespace {

namespace fs = std::filesystem;

// Every input is a study directory written from the same study file: the arms and sweeps its
// directories are named after are this file's.
void check_inputs(const StudyMerge& merge) {
  for (const std::string& input : merge.inputs) {
    const std::optional<std::string> text = read_file(input + "/study.json");
    if (!text)
      throw UsageError("--merge: " + input +
                       " is not a study directory (no study.json); give the --out directories "
                       "of clogbox study FILE --shard i/n");
    if (*text != merge.study_text)
      throw UsageError("--merge: " + input +
                       "/study.json is another study file; merge only shards of this one");
  }
  std::error_code ec;
  if (fs::exists(merge.out, ec) && !fs::is_empty(merge.out, ec))
    throw UsageError("--out: " + merge.out + " is not empty; --merge writes a new study directory");
}

// One merge per arm and sweep: the batch directories of the shards that hold it.
struct BatchMerge {
  const StudyArm* arm;
  const StudySweep* sweep;
  std::vector<std::string> inputs;
};

std::vector<BatchMerge> plan_merges(const StudyMerge& merge,
                                    const std::vector<const StudyArm*>& arms,
                                    const std::vector<const StudySweep*>& sweeps) {
  std::vector<BatchMerge> merges;
  std::error_code ec;
  for (const StudyArm* arm : arms)
    for (const StudySweep* sweep : sweeps) {
      if (!arm->runs_sweep(sweep->name)) continue;
      BatchMerge m{arm, sweep, {}};
      for (const std::string& input : merge.inputs) {
        const std::string dir = study_batch_dir(input, *arm, *sweep);
        if (fs::exists(dir + "/runs.csv", ec)) m.inputs.push_back(dir);
      }
      merges.push_back(m);
    }
  return merges;
}

}  // namespace

void merge_study(const StudyMerge& merge, const std::vector<const StudyArm*>& arms,
                 const std::vector<const StudySweep*>& sweeps) {
  check_inputs(merge);
  const std::vector<BatchMerge> merges = plan_merges(merge, arms, sweeps);
  // Every merge is checked (configurations, shards, runs) before the first is written, so a
  // refused merge leaves no half-merged study behind. One input has nothing to disagree with.
  for (const BatchMerge& m : merges)
    if (m.inputs.size() > 1) {
      MergeRequest check;
      check.inputs = m.inputs;
      check.ns = merge.ns;
      check.notes = nullptr;
      merge_batches(check);  // several inputs and no out: read and compared, nothing written
    }
  std::error_code ec;
  fs::create_directories(merge.out, ec);
  if (ec) throw UsageError("--out: cannot create " + merge.out + ": " + ec.message());
  write_file_atomically(merge.out + "/study.json", merge.study_text);
  for (const BatchMerge& m : merges) {
    if (m.inputs.empty()) {
      if (!merge.quiet)
        std::fprintf(stderr, "clogbox study: arm %s, sweep %s: in no shard yet; left out\n",
                     m.arm->name.c_str(), m.sweep->name.c_str());
      continue;
    }
    MergeRequest request;
    request.inputs = m.inputs;
    request.out = study_batch_dir(merge.out, *m.arm, *m.sweep);
    request.ns = merge.ns;
    request.notes = merge.quiet ? nullptr : stderr;
    request.drawing_backend = drawing_backend;
    if (!merge.quiet)
      std::fprintf(stderr, "clogbox study: arm %s, sweep %s: %zu shard(s) -> %s\n",
                   m.arm->name.c_str(), m.sweep->name.c_str(), request.inputs.size(),
                   request.out.c_str());
    merge_batches(request);
  }
}

}  // namespace clogbox::cli

#include "reproduce_outputs.h"

#include <cstdio>

#include "clogbox/batch_files.h"
#include "clogbox/file_io.h"
#include "clogbox/journal.h"
#include "reproduce_window.h"
#include "usage_error.h"

namespace clogbox::cli {

DirectoryOutputs make_directory_outputs(const std::string& dir, const FigureSettings& settings,
                                        const FigureSizes& sizes, std::FILE* log) {
  const BatchPaths paths(dir);
  const auto manifest = read_manifest(paths.manifest);
  JournalContents contents;
  try {
    contents = read_journal(paths.journal, manifest ? &manifest->config : nullptr);
  } catch (const JournalError& e) {
    throw UsageError(e.what());
  }
  DirectoryOutputs out;
  FigureJob job;
  job.dir = dir;
  job.log = log;
  job.records = std::move(contents.records);
  job.manifest = manifest;
  job.settings = settings;
  job.sizes = sizes;
  if (contents.torn_tail)
    out.figures.warnings.push_back(paths.journal +
                                   " ends with a torn line (a killed batch); left out");
  if (job.manifest) {
    const int64_t expected = count_runs(plan_work(job.manifest->sweep, job.manifest->shard));
    const auto have = static_cast<int64_t>(job.records.size());
    if (job.manifest->shard.count > 1)
      job.notes.push_back("shard " + format_shard(job.manifest->shard) +
                          " of the sweep only (merge the shards with clogbox plot)");
    if (have < expected)
      job.notes.push_back("incomplete: " + std::to_string(have) + " of " +
                          std::to_string(expected) + " runs");
  }
  const auto windows = window_counts(job.records);
  write_file_atomically(dir + "/clog_window.csv", window_csv(windows));
  out.window_line = window_summary_line(windows);
  FiguresWritten written = write_figures(job);
  out.figures.files = std::move(written.files);
  out.figures.files.push_back(dir + "/clog_window.csv");
  for (auto& w : written.warnings) out.figures.warnings.push_back(std::move(w));
  return out;
}

void report_outputs(const DirectoryOutputs& outputs, const std::string& command) {
  for (const auto& w : outputs.figures.warnings)
    std::fprintf(stderr, "clogbox %s: warning: %s\n", command.c_str(), w.c_str());
  std::fputs(outputs.window_line.c_str(), stdout);
  for (const auto& f : outputs.figures.files) std::printf("wrote %s\n", f.c_str());
  std::fflush(stdout);
}

}  // namespace clogbox::cli

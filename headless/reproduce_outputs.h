// Everything reproduce and plot derive from a batch directory's files: the figures
// (figures_write.h) and DIR/clog_window.csv, from DIR/runs.csv and DIR/batch.json alone.
#pragma once

#include <string>
#include <vector>

#include "figures_write.h"
#include "reproduce_preset.h"

namespace clogbox::cli {

struct DirectoryOutputs {
  FiguresWritten figures;
  std::string window_line;  // window_summary_line() of the journal
};

// Throws UsageError when DIR has no journal or it is malformed.
// `log`: where the figure code says what takes time (nullptr: nowhere).
DirectoryOutputs make_directory_outputs(const std::string& dir, const FigureSettings& settings,
                                        const FigureSizes& sizes = {}, std::FILE* log = nullptr);

// Prints the files written, the warnings and the window line (stdout / stderr).
void report_outputs(const DirectoryOutputs& outputs, const std::string& command);

}  // namespace clogbox::cli

// `clogbox plot DIR...`: the figures of `clogbox reproduce` again, from journals alone. One
// directory: figures written there. Several (the shards of one sweep): merged as `clogbox stats`
// merges them (stats_command.h) into --out (runs.csv, batch.json, summaries), then figures there.
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>

#include "clogbox/batch_files.h"
#include "clogbox/dir_lock.h"
#include "clogbox/file_io.h"
#include "commands.h"
#include "gl_flag.h"
#include "reproduce_flags.h"
#include "reproduce_outputs.h"
#include "reproduce_preset.h"
#include "stats_command.h"

namespace clogbox::cli {

namespace {

struct PlotOptions {
  std::vector<std::string> inputs;
  std::string out;
  FigureFlags figures;
};

void plot_command(const PlotOptions& o) {
  namespace fs = std::filesystem;
  // Said here rather than by CLI11, whose words for a missing positional are "inputs is required".
  if (o.inputs.empty())
    throw UsageError(
        "plot needs a batch or reproduce directory to draw, or several shards to merge into "
        "--out: clogbox plot DIR... [--out DIR]");
  for (const auto& dir : o.inputs)
    if (!fs::is_directory(dir) || !fs::exists(BatchPaths(dir).journal))
      throw UsageError(dir + ": not a batch directory (no runs.csv)");
  if (o.inputs.size() > 1 && o.out.empty())
    throw UsageError("--out: several directories are merged into a new one; give --out DIR");
  // The settings reproduce used, from the first input that has them.
  std::string info_text;
  for (const auto& dir : o.inputs)
    if (fs::exists(dir + "/reproduce.json")) {
      const std::optional<std::string> text = read_file(dir + "/reproduce.json");
      // Figures drawn with defaults in place of the settings reproduce used would be wrong.
      if (!text) throw UsageError(dir + "/reproduce.json: cannot read the settings of reproduce");
      info_text = *text;
      break;
    }
  FigureSettings settings =
      info_text.empty() ? FigureSettings{} : figure_settings_from_json(info_text, "reproduce.json");
  o.figures.apply(settings);
  FigureSizes sizes;
  o.figures.apply(sizes);

  start_gl();  // before a merge, so the merged metadata.json names the backend
  std::string dir = o.inputs.front();
  // The directory the figures go to has one writer at a time (a merged --out is locked by stats
  // while it is written, then here for the figures).
  std::shared_ptr<DirectoryLock> lock;
  if (o.out.empty()) lock = lock_directory(dir, "plot", "");
  if (!o.out.empty()) {
    StatsOptions merge{o.inputs, settings.ns, o.out};
    drop_duplicates(merge.ns);
    stats_command(merge);  // checks the shards belong together; prints the table
    lock = lock_directory(o.out, "plot");
    if (!info_text.empty()) write_file_atomically(o.out + "/reproduce.json", info_text);
    dir = o.out;
  }
  report_outputs(make_directory_outputs(dir, settings, sizes, stderr), "plot");
}

}  // namespace

void add_plot_command(CLI::App& app) {
  auto o = std::make_shared<PlotOptions>();
  CLI::App* sub = app.add_subcommand(
      "plot",
      "Re-make the figures of clogbox reproduce (figure2, figure3, figure1_montage: PNG + CSV) "
      "from the run journals alone. Several directories (shards) are merged into --out first.");
  sub->add_option("inputs", o->inputs, "batch or reproduce directories; at least one")
      ->type_name("DIR...");
  sub->add_option("--out", o->out,
                  "merge the inputs into this new directory (runs.csv, batch.json, summaries) "
                  "and draw the figures there")
      ->type_name("DIR");
  o->figures.add_to(*sub);
  add_gl_flag(*sub);
  sub->callback([o] { plot_command(*o); });
}

}  // namespace clogbox::cli

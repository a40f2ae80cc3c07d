// `clogbox reproduce --preset paper|quick --out DIR`: the seed paper's study in one command. A
// batch over the preset's sweep (run as `clogbox batch` runs one, batch_command.h: same journal,
// resume, shards, summaries), then Figures 2 and 3 and a Figure 1 montage from the sweep's own
// clogs, each PNG next to the CSV it is drawn from. Any grid, sample size or config flag overrides
// the preset.
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "batch_command.h"
#include "clogbox/batch.h"
#include "clogbox/batch_directory.h"
#include "clogbox/config_io.h"
#include "clogbox/dir_lock.h"
#include "clogbox/file_io.h"
#include "clogbox/run_cost.h"
#include "commands.h"
#include "gl_flag.h"
#include "plan_table.h"
#include "reproduce_flags.h"
#include "reproduce_outputs.h"
#include "reproduce_preset.h"
#include "reproduce_progress.h"

namespace clogbox::cli {

namespace {

struct ReproduceOptions {
  std::string preset, out, shapes, apertures, shard = "0/1";
  int64_t runs = 0;  // 0: the preset's
  int threads = 0;
  bool resume = false, quiet = false, plan = false;
  // --precision, --min-runs, --max-runs, --targets: the batch checks them (max-runs defaults to
  // the preset's runs, the batch's --runs).
  PrecisionFlagSet precision;
  std::string targets;
  ConfigOptions config;
  FigureFlags figures;
};

// defaults < preset's config < --config FILE < flags.
Config resolve_over_preset(const ReproduceOptions& o, const Preset& preset) {
  Config c = preset_config(preset);
  if (!o.config.config_file.empty()) c = load_config_file(o.config.config_file, c);
  for (const auto& [field, text] : o.config.overrides)
    if (auto error = set_config_field(c, field, text))
      throw UsageError("--" + field + ": " + *error);
  return c;
}

// The precision rule's flags: the preset's sweep.precision / sweep.min_runs unless the flags say
// otherwise (a --precision of its own drops the preset's pilot size too).
PrecisionFlags precision_flags(const ReproduceOptions& o, const Preset& preset) {
  const PrecisionFlags given = o.precision.given();
  PrecisionFlags f = given;
  if (!given.precision) f.precision = preset.precision;
  if (!given.min_runs && !given.precision) f.min_runs = preset.min_runs;
  f.targets = !o.targets.empty();
  return f;
}

// The batch of the preset's sweep over `config`, with the flags given to reproduce over the
// preset's values, checked in `batch`'s order (sweep, shard, N, precision), each a UsageError
// naming the flag, before anything is written.
BatchRequest batch_request(const ReproduceOptions& o, const Preset& preset, const Config& config,
                           std::vector<int> ns) {
  BatchRequest r;
  try {
    r.sweep.shapes = parse_shape_list(o.shapes.empty() ? preset.shapes : o.shapes);
  } catch (const std::invalid_argument& e) {
    throw UsageError(std::string("--shapes: ") + e.what());
  }
  try {
    r.sweep.apertures = parse_aperture_list(o.apertures.empty() ? preset.apertures : o.apertures);
  } catch (const std::invalid_argument& e) {
    throw UsageError(std::string("--apertures: ") + e.what());
  }
  // The resolved configuration itself: no --config file names the values it set.
  check_sweep(config, r.sweep, {});
  try {
    r.shard = parse_shard(o.shard);
  } catch (const std::invalid_argument& e) {
    throw UsageError(std::string("--shard: ") + e.what());
  }
  drop_duplicates(ns);
  check_ns(ns);
  const int64_t runs = o.runs > 0 ? o.runs : preset.runs;
  r.precision = precision_rule(precision_flags(o, preset), runs, ns);
  r.sweep.runs = r.precision.enabled() ? r.precision.max_runs : runs;
  r.out = o.out;
  r.base = config;
  r.targets = o.targets;
  r.resume = o.resume;
  r.threads = o.threads;
  r.ns = std::move(ns);
  r.quiet = true;  // the batch's bar is replaced by ReproduceProgress (the hook below)
  r.drawing_backend = drawing_backend;
  return r;
}

// The sweep actually run, with the preset's value beside each override, so a log of a trimmed
// run (one aperture, fewer runs) never reads as the preset's whole study.
std::string sweep_text(const ReproduceOptions& o, const Preset& preset) {
  auto item = [](const std::string& name, const std::string& value,
                 const std::string& preset_value) {
    return name + " " + value + (value == preset_value ? "" : " (preset: " + preset_value + ")");
  };
  const std::string runs = std::to_string(o.runs > 0 ? o.runs : preset.runs);
  return item("shapes", o.shapes.empty() ? preset.shapes : o.shapes, preset.shapes) + "; " +
         item("apertures", o.apertures.empty() ? preset.apertures : o.apertures, preset.apertures) +
         "; " + item("runs per point", runs, std::to_string(preset.runs));
}

// The note on every figure (and in reproduce.json) states the configuration that ran: the
// preset's own note when its configuration ran unchanged, else the preset's name and every field
// changed from the paper's defaults, with the paper's values, so a figure of an overridden run
// never carries the preset's nominal silo.
std::string figure_note(const Preset& preset, const Config& ran) {
  if (config_differences(preset_config(preset), ran).empty()) return preset.figures.note;
  const Config paper;
  std::string values, papers;
  for (const auto& f : config_differences(paper, ran)) {
    if (f == "shape" || f == "aperture") continue;  // the sweep's, shown on the figures
    values += (values.empty() ? "" : ", ") + f + " = " + get_config_field(ran, f);
    papers += (papers.empty() ? "" : ", ") + get_config_field(paper, f);
  }
  if (values.empty()) return preset.name + " preset with overrides: the paper's configuration";
  return preset.name + " preset with overrides: " + values + " (paper: " + papers + ")";
}

void reproduce_command(const ReproduceOptions& o) {
  const Preset preset = load_preset(o.preset);
  const Config config = resolve_over_preset(o, preset);
  FigureSettings settings = preset.figures;
  settings.note = figure_note(preset, config);
  o.figures.apply(settings);
  FigureSizes sizes;
  o.figures.apply(sizes);
  std::string header = "clogbox reproduce: preset " + preset.name + " (" + preset.path + ")\n" +
                       preset.description + "\n";
  std::string changed;
  for (const auto& f : config_differences(Config{}, config)) {
    if (f == "shape" || f == "aperture") continue;
    changed += (changed.empty() ? "" : ", ") + f + " = " + get_config_field(config, f);
  }
  header += "changed from the paper's defaults: " + (changed.empty() ? "nothing" : changed) +
            "\nsweep: " + sweep_text(o, preset) + "\n";
  if (o.plan) {  // what the batch has left and its cost; nothing runs, is drawn or written
    const BatchRequest request = batch_request(o, preset, config, settings.ns);
    std::vector<PlanLine> lines;
    for (const PointCost& c : plan_batch(request)) lines.push_back({{}, c});
    std::fputs(header.c_str(), stdout);
    print_plan({o.out, {}, request.sweep.runs, request.precision.enabled(), o.threads}, lines);
    return;
  }
  start_gl();  // the figures' backend, decided before the batch (metadata.json names it)

  // DIR stays locked from the batch's start to the last figure: an existing directory from now
  // on, a new one from the moment the batch has created and locked it.
  std::shared_ptr<DirectoryLock> lock;
  std::error_code ec;
  if (std::filesystem::is_directory(o.out, ec)) lock = lock_directory(o.out, "reproduce");
  BatchRequest request = batch_request(o, preset, config, settings.ns);
  request.hooks = {std::make_shared<ReproduceProgress>(o.quiet, header)};
  const auto batch_lock = run_batch_request(std::move(request));
  if (!lock) lock = batch_lock;

  // The figures and window counts come from the files alone, as `clogbox plot DIR` makes them.
  write_file_atomically(o.out + "/reproduce.json", reproduce_info_json(preset, settings));
  report_outputs(make_directory_outputs(o.out, settings, sizes, o.quiet ? nullptr : stderr),
                 "reproduce");
}

}  // namespace

void add_reproduce_command(CLI::App& app) {
  auto o = std::make_shared<ReproduceOptions>();
  CLI::App* sub = app.add_subcommand(
      "reproduce",
      "Reproduce the seed paper: a batch over a preset's sweep (assets/reproduce/NAME.json: "
      "paper = the whole study, quick = a reduced one for a first look), then DIR/figure2.png, "
      "DIR/figure3.png and DIR/figure1_montage.png beside the CSVs they are drawn from. Flags "
      "override the preset; --resume and --shard work as for batch.");
  sub->add_option("--preset", o->preset, "a preset name (paper, quick) or a preset file")
      ->required()
      ->type_name("NAME");
  sub->add_option("--out", o->out, "output directory (created if needed)")
      ->required()
      ->type_name("DIR");
  sub->add_option("--shapes", o->shapes, "override the preset's shapes")
      ->type_name("LIST")
      ->check(non_empty_list("shape names, comma-separated, or all"));
  sub->add_option("--apertures", o->apertures,
                  "override the preset's apertures (numbers or start:stop:step)")
      ->type_name("LIST")
      ->check(non_empty_list("apertures in d, comma-separated, each a number or start:stop:step"));
  sub->add_option("--runs", o->runs, "override the preset's runs per shape and aperture")
      ->check(CLI::Range(int64_t{1}, int64_t{100000000}));
  sub->add_option("--threads", o->threads, "worker threads [default: all cores]")
      ->check(CLI::Range(0, 4096));
  sub->add_option("--shard", o->shard,
                  "run only shard i of n (0-based); merge the shards with clogbox plot")
      ->capture_default_str()
      ->type_name("i/n");
  sub->add_flag("--resume", o->resume, "finish a killed or stopped reproduce in --out");
  o->precision.add_to(*sub, {"each (shape, D) point runs until its J_N intervals are about +-H (as "
                             "for batch; the preset's runs are the most per point)",
                             "the preset's runs"});
  sub->add_option("--targets", o->targets,
                  "with --precision and --shard: the points' final sizes fixed by a merge of the "
                  "shards' pilots (as for batch)")
      ->type_name("DIR");
  sub->add_flag("--plan", o->plan,
                "run, draw and write nothing: per point, the runs done and left and the "
                "core-hours left, from the seconds the journal's runs took (as batch --plan)")
      ->excludes("--shard")
      ->excludes("--targets");
  sub->add_flag("--quiet", o->quiet, "no progress on stderr");
  o->figures.add_to(*sub);
  add_gl_flag(*sub);
  add_config_flags(*sub, o->config);
  sub->callback([o] { reproduce_command(*o); });
}

}  // namespace clogbox::cli

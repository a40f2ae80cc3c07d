// `clogbox compare REFILL_DIR UNCLOG_DIR --out FILE.png`: J_N(D) of the refill and the unclog
// protocol side by side (issue 6), from the two batches' journals alone. Two panels, "(a) refill"
// and "(b) unclog", share both axes' ranges and the shape colours and markers of figures.h, so a
// shape's points can be compared across the panels by position; FILE.csv beside the PNG holds the
// numbers (journal_statistics, as summary.csv and figure3.csv).
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include "clogbox/batch_files.h"
#include "clogbox/file_io.h"
#include "clogbox/journal.h"
#include "clogbox/number_format.h"
#include "clogbox/render/figures.h"
#include "clogbox/render/plot.h"
#include "cmd_snapshot.h"
#include "commands.h"
#include "figures_data.h"
#include "gl_flag.h"
#include "offscreen/offscreen_render.h"

namespace clogbox::cli {

namespace {

struct CompareOptions {
  std::string refill_dir, unclog_dir, out, size = "2000x900", format;
  int n = 50;
  int supersample = 3;
};

// One protocol's side of the comparison.
struct Side {
  Protocol protocol = Protocol::kRefill;
  std::vector<GroupStatistics> groups;
  std::vector<render::ShapeSweep> sweeps;
};

// Reads DIR's journal and checks that batch.json says it was made with `expected`.
Side read_side(const std::string& dir, Protocol expected, const std::string& which, int n) {
  namespace fs = std::filesystem;
  const BatchPaths paths(dir);
  if (!fs::is_directory(dir) || !fs::exists(paths.journal))
    throw UsageError(which + " " + dir + ": not a batch directory (no runs.csv)");
  const auto manifest = read_manifest(paths.manifest);
  if (!manifest)
    throw UsageError(which + " " + dir + ": no batch.json, so its protocol is unknown");
  if (manifest->config.protocol != expected)
    throw UsageError(which + " " + dir + ": a batch of the " +
                     protocol_name(manifest->config.protocol) + " protocol, expected " +
                     protocol_name(expected));
  std::vector<JournalRecord> records;
  try {
    records = read_journal(paths.journal, &manifest->config).records;
  } catch (const JournalError& e) {
    throw UsageError(e.what());
  }
  if (records.empty()) throw UsageError(which + " " + dir + ": the journal holds no runs yet");
  Side side;
  side.protocol = expected;
  side.groups = journal_statistics(records, {n});
  side.sweeps = figure3_data(side.groups);
  return side;
}

// protocol,shape,D,N,J,low,high,n: one line per plotted point.
std::string compare_csv(const std::vector<const Side*>& sides, int n) {
  std::string out = "protocol,shape,D,N,J,low,high,n\n";
  for (const Side* side : sides)
    for (const auto& g : side->groups) {
      const auto it = g.summary.jamming.find(n);
      if (it == g.summary.jamming.end() || it->second.trials == 0) continue;
      const Proportion& j = it->second;
      out += protocol_name(side->protocol) + "," + shape_name(g.shape) + "," +
             format_double(g.aperture) + "," + std::to_string(n) + "," + format_double(j.value) +
             "," + format_double(j.low) + "," + format_double(j.high) + "," +
             std::to_string(j.trials) + "\n";
    }
  return out;
}

std::set<Shape> shapes_of(const Side& side) {
  std::set<Shape> s;
  for (const auto& sw : side.sweeps) s.insert(sw.shape);
  return s;
}

render::Figure compare_figure(const Side& refill, const Side& unclog, int n) {
  render::Plot a = render::jamming_plot(refill.sweeps, n, "(a) refill");
  render::Plot b = render::jamming_plot(unclog.sweeps, n, "(b) unclog");
  // The unclog counts are of the avalanches after a perturbation only. One note line in each
  // panel, so both axes get the same height.
  int64_t dropped = 0;
  for (const auto& g : unclog.groups) dropped += g.dropped_first_of_fill;
  a.annotations.push_back("every avalanche from a fresh fill");
  b.annotations.push_back("first avalanche of each fill left out (" + std::to_string(dropped) +
                          " in all)");
  // One x range for both panels (y is [0, 1] in every jamming_plot), so positions compare.
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (const Side* side : {&refill, &unclog})
    for (const auto& g : side->groups) {
      lo = std::min(lo, g.aperture);
      hi = std::max(hi, g.aperture);
    }
  const double span = hi > lo ? hi - lo : 1.0;
  for (render::Plot* p : {&a, &b}) {
    p->x.min = lo - 0.06 * span;  // room for the sideways spread of the markers (1.5%)
    p->x.max = hi + 0.06 * span;
  }
  // One legend serves both panels unless they hold different shapes; it goes where it hides the
  // least data.
  a.legend = b.legend = render::LegendPosition::kBest;
  if (shapes_of(refill) == shapes_of(unclog)) b.legend = render::LegendPosition::kNone;
  render::Figure fig;
  fig.panels = {std::move(a), std::move(b)};
  fig.columns = 2;
  return fig;
}

void print_table(const std::vector<const Side*>& sides, int n) {
  std::printf("%-8s %-9s %6s %7s %16s %6s\n", "protocol", "shape", "D",
              ("J_" + std::to_string(n)).c_str(), "95% Wilson", "n");
  for (const Side* side : sides)
    for (const auto& g : side->groups) {
      const auto it = g.summary.jamming.find(n);
      if (it == g.summary.jamming.end() || it->second.trials == 0) continue;
      const Proportion& j = it->second;
      std::printf("%-8s %-9s %6s %7.3f   [%5.3f, %5.3f] %6lld\n",
                  protocol_name(side->protocol).c_str(), shape_name(g.shape).c_str(),
                  format_double(g.aperture).c_str(), j.value, j.low, j.high,
                  static_cast<long long>(j.trials));
    }
}

void compare_command(const CompareOptions& o) {
  namespace fs = std::filesystem;
  if (o.n < 1) throw UsageError("--N: must be at least 1, got " + std::to_string(o.n));
  if (o.supersample < 1 || o.supersample > 4)
    throw UsageError("--supersample: must be 1 to 4, got " + std::to_string(o.supersample));
  const ImageSize size = parse_image_size(o.size, "--size");
  const std::string ext = fs::path(o.out).extension().string();
  if (ext != ".png" && ext != ".svg")
    throw UsageError("--out: expected a .png or .svg file name, got '" + o.out + "'");
  const PictureFormat format = picture_format(o.format, o.out, "--out");
  check_output_path(o.out, "--out");
  const std::string csv_path = fs::path(o.out).replace_extension(".csv").string();

  const Side refill = read_side(o.refill_dir, Protocol::kRefill, "REFILL_DIR", o.n);
  const Side unclog = read_side(o.unclog_dir, Protocol::kUnclog, "UNCLOG_DIR", o.n);
  const std::vector<const Side*> sides = {&refill, &unclog};
  if (format == PictureFormat::kPng) start_gl();

  const render::FigureLayout layout =
      render::layout_figure_detailed(compare_figure(refill, unclog, o.n), size.width, size.height);
  if (format == PictureFormat::kSvg) {
    write_file_atomically(csv_path, compare_csv(sides, o.n));
    write_picture(layout.draw, size.width, size.height, o.supersample, format, o.out, "--out");
  } else {
    // Rendered before anything is written: a failing off-screen context leaves no half output.
    const render::Image image =
        offscreen::render_offscreen(layout.draw, size.width, size.height, o.supersample);
    write_file_atomically(csv_path, compare_csv(sides, o.n));
    write_image(image, o.out, "--out");
  }

  print_table(sides, o.n);
  for (const auto& panel : layout.panels)
    for (const auto& w : panel.warnings)
      std::fprintf(stderr, "clogbox compare: warning: %s\n", w.c_str());
  std::printf("compare: wrote %s\ncompare: wrote %s\n", o.out.c_str(), csv_path.c_str());
}

}  // namespace

void add_compare_command(CLI::App& app) {
  auto o = std::make_shared<CompareOptions>();
  CLI::App* sub = app.add_subcommand(
      "compare",
      "J_N(D) of a refill batch and an unclog batch side by side, with 95% Wilson bars, for "
      "every shape present (PNG, and a CSV of the numbers beside it).");
  sub->add_option("refill_dir", o->refill_dir,
                  "batch or reproduce directory of the refill protocol")
      ->required()
      ->type_name("REFILL_DIR");
  sub->add_option("unclog_dir", o->unclog_dir,
                  "batch or reproduce directory of the unclog protocol")
      ->required()
      ->type_name("UNCLOG_DIR");
  sub->add_option("--out", o->out,
                  "the picture to write (.png or .svg); FILE.csv is written beside it")
      ->required()
      ->type_name("FILE.png|FILE.svg");
  add_format_flag(*sub, o->format);
  sub->add_option("--N", o->n, "the N of J_N (default 50)")->type_name("N");
  sub->add_option("--size", o->size, "picture size in pixels (default 2000x900)")->type_name("WxH");
  sub->add_option("--supersample", o->supersample, "supersampling factor, 1 to 4 (default 3)")
      ->type_name("K");
  add_gl_flag(*sub);
  sub->callback([o] { compare_command(*o); });
}

}  // namespace clogbox::cli

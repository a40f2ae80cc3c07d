// `clogbox study FILE --out DIR`: every arm of a study file over its sweeps, one batch directory
// each (OUT/<arm>/<sweep>), then OUT/study.csv, OUT/study.png and a table of every arm at every
// point. The arms share the seeds, so each is compared with the default run for run.
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <set>
#include <sstream>

#include "batch_command.h"
#include "clogbox/batch.h"
#include "clogbox/config_io.h"
#include "clogbox/journal.h"
#include "clogbox/render/figures.h"
#include "clogbox/render/plot.h"
#include "clogbox/study.h"
#include "cmd_snapshot.h"
#include "commands.h"
#include "gl_flag.h"
#include "offscreen/offscreen_render.h"

namespace clogbox::cli {

namespace {

struct StudyOptions {
  std::string file, out, arms;
  int64_t runs = 0;  // 0: the study file's
  int threads = 0;
  bool resume = false, report = false, quiet = false, figure = true;
  std::vector<int> ns = {15, 50};
  // --precision H, --min-runs, --max-runs as for batch; --precision over the file's "precision".
  double precision = 0;
  int64_t min_runs = 0, max_runs = 0;
  bool precision_given = false, min_runs_given = false, max_runs_given = false;
};

std::vector<const StudyArm*> chosen_arms(const StudyPlan& plan, const std::string& list) {
  std::vector<const StudyArm*> out;
  if (list.empty()) {
    for (const auto& a : plan.arms) out.push_back(&a);
    return out;
  }
  std::stringstream ss(list);
  std::string name;
  while (std::getline(ss, name, ',')) {
    const StudyArm* found = nullptr;
    for (const auto& a : plan.arms)
      if (a.name == name) found = &a;
    if (!found) {
      std::string all;
      for (const auto& a : plan.arms) all += (all.empty() ? "" : ", ") + a.name;
      throw UsageError("--arms: no arm '" + name + "' in the study; allowed: " + all);
    }
    out.push_back(found);
  }
  return out;
}

// Rows for every arm x point whose batch directory has a journal (arm order, then key order).
std::vector<StudyRow> collect_rows(const StudyPlan& plan, const std::string& out,
                                   const std::vector<int>& ns) {
  namespace fs = std::filesystem;
  std::vector<StudyRow> rows;
  for (const StudyArm& arm : plan.arms)
    for (const StudySweep& sweep : plan.sweeps) {
      if (!arm.runs_sweep(sweep.name)) continue;
      const std::string journal = study_batch_dir(out, arm, sweep) + "/runs.csv";
      std::error_code ec;
      if (!fs::exists(journal, ec)) continue;
      JournalContents contents;
      try {
        contents = read_journal(journal);
      } catch (const JournalError& e) {
        throw UsageError(e.what());
      }
      for (auto& g : journal_statistics(contents.records, ns)) rows.push_back({arm.name, g});
    }
  return rows;
}

// J_N by arm (named on the x axis), one series per (shape, D), one panel per N.
render::Figure study_figure(const StudyPlan& plan, const std::vector<StudyRow>& rows,
                            const std::vector<int>& ns) {
  std::vector<std::string> arm_names;
  for (const auto& a : plan.arms) arm_names.push_back(a.name);
  auto arm_index = [&](const std::string& name) {
    for (size_t i = 0; i < arm_names.size(); ++i)
      if (arm_names[i] == name) return double(i + 1);
    return 0.0;
  };
  std::set<std::pair<Shape, double>> points;
  for (const auto& r : rows) points.insert({r.stats.shape, r.stats.aperture});
  render::Figure fig;
  for (int n : ns) {
    render::Plot p;
    p.title = "J_" + std::to_string(n) + " by arm (95% Wilson bars)";
    p.x.title = "arm";
    p.x.min = 0.5;
    p.x.max = double(arm_names.size()) + 0.5;
    for (size_t i = 0; i < arm_names.size(); ++i)
      p.x.categories.push_back({double(i + 1), arm_names[i]});
    p.y.title = "J_" + std::to_string(n);
    p.y.min = 0;
    p.y.max = 1.05;
    p.legend = render::LegendPosition::kBest;
    size_t k = 0;
    for (const auto& [shape, d] : points) {
      render::Series s;
      s.label = shape_name(shape) + ", D = " + format_double(d);
      s.color = render::shape_color(shape);
      s.marker = render::shape_marker(shape);
      // A little sideways per point so bars at one arm do not hide each other.
      const double offset = points.size() > 1 ? 0.25 * (double(k) / (points.size() - 1) - 0.5) : 0;
      for (const auto& r : rows) {
        if (r.stats.shape != shape || r.stats.aperture != d) continue;
        const Proportion& j = r.stats.summary.jamming.at(n);
        if (j.trials == 0) continue;
        s.x.push_back(arm_index(r.arm) + offset);
        s.y.push_back(j.value);
        s.y_low.push_back(j.low);
        s.y_high.push_back(j.high);
      }
      p.series.push_back(s);
      ++k;
    }
    fig.panels.push_back(p);
  }
  fig.columns = 1;
  return fig;
}

void study_command(const StudyOptions& o) {
  StudyPlan plan;
  try {
    plan = load_study_file(o.file);
  } catch (const StudyError& e) {
    throw UsageError(e.what());
  }
  const auto arms = chosen_arms(plan, o.arms);
  for (int n : o.ns)
    if (n < 1) throw UsageError("--N: " + std::to_string(n) + "; allowed: integers >= 1");
  // The batches' --precision flags, checked here as the batch checks them, before the study
  // writes anything.
  BatchOptions rule;
  rule.precision_given = o.precision_given || plan.precision > 0;
  rule.precision = o.precision_given ? o.precision : plan.precision;
  rule.min_runs_given = o.min_runs_given;
  rule.min_runs = o.min_runs;
  rule.max_runs_given = o.max_runs_given;
  rule.max_runs = o.max_runs;
  rule.runs = o.runs > 0 ? o.runs : plan.runs;
  rule.ns = o.ns;
  batch_precision_rule(rule);
  namespace fs = std::filesystem;
  std::error_code ec;
  if (!o.report) {
    if (fs::exists(o.out, ec) && !fs::is_empty(o.out, ec) && !o.resume)
      throw UsageError("--out: " + o.out +
                       " already holds a study; add --resume to finish or extend it, or choose "
                       "another directory");
    fs::create_directories(o.out, ec);
    if (ec) throw UsageError("--out: cannot create " + o.out + ": " + ec.message());
    const std::string plan_copy = o.out + "/study.json";
    {
      std::ifstream in(o.file, std::ios::binary);
      std::ostringstream ss;
      ss << in.rdbuf();
      write_file_atomically(plan_copy, ss.str());
    }
    for (const StudyArm* arm : arms)
      for (const StudySweep& sweep : plan.sweeps) {
        if (!arm->runs_sweep(sweep.name)) continue;
        BatchOptions b = rule;
        b.out = study_batch_dir(o.out, *arm, sweep);
        b.shapes = sweep.shapes;
        b.apertures = sweep.apertures;
        b.threads = o.threads;
        b.quiet = o.quiet;
        b.resume = fs::exists(b.out + "/batch.json", ec);
        b.config.overrides = arm_settings(plan, *arm);
        const std::string runs = b.precision_given
                                     ? "precision +-" + format_double(b.precision) + ", at most " +
                                           std::to_string(b.max_runs_given ? b.max_runs : b.runs)
                                     : std::to_string(b.runs);
        std::fprintf(stderr, "clogbox study: arm %s, sweep %s (%s at D = %s), %s runs -> %s\n",
                     arm->name.c_str(), sweep.name.c_str(), sweep.shapes.c_str(),
                     sweep.apertures.c_str(), runs.c_str(), b.out.c_str());
        batch_command(b);  // a signal stops it (ExitStatus) and with it the study
      }
  }
  const std::vector<StudyRow> rows = collect_rows(plan, o.out, o.ns);
  if (rows.empty()) throw UsageError(o.out + ": no journal of this study's arms and sweeps yet");
  write_file_atomically(o.out + "/study.csv", study_csv(rows, o.ns));
  std::fputs(study_table(rows, o.ns).c_str(), stdout);
  std::printf("study: wrote %s/study.csv\n", o.out.c_str());
  if (o.figure) {
    start_gl();
    const int w = 1600, h = 900 * int(o.ns.size());
    const render::FigureLayout layout =
        render::layout_figure_detailed(study_figure(plan, rows, o.ns), w, h);
    const render::Image image = offscreen::render_offscreen(layout.draw, w, h, 2);
    write_image(image, o.out + "/study.png", "--out");
    std::printf("study: wrote %s/study.png\n", o.out.c_str());
  }
}

}  // namespace

void add_study_command(CLI::App& app) {
  auto o = std::make_shared<StudyOptions>();
  CLI::App* sub = app.add_subcommand(
      "study",
      "Run every arm of a study file (a configuration each, e.g. one modelling knob changed) over "
      "its sweeps with shared seeds: one batch directory per arm and sweep (OUT/ARM/SWEEP), then "
      "OUT/study.csv, OUT/study.png and a table. --resume finishes or extends (more --runs) it.");
  sub->add_option("file", o->file, "study file (JSON), e.g. assets/studies/fidelity-screen.json")
      ->required()
      ->type_name("FILE");
  sub->add_option("--out", o->out, "study directory")->required()->type_name("DIR");
  sub->add_option("--runs", o->runs, "runs per shape and aperture [default: the study file's]")
      ->check(CLI::Range(int64_t{1}, int64_t{100000000}));
  sub->add_option("--arms", o->arms, "run only these arms (comma-separated names)")
      ->type_name("LIST");
  sub->add_option("--threads", o->threads, "worker threads, one world each [default: all cores]")
      ->check(CLI::Range(0, 4096));
  sub->add_flag("--resume", o->resume, "finish or extend a study already in --out");
  sub->add_flag("--report", o->report,
                "run nothing: summarise the journals already in --out (study.csv, study.png)");
  sub->add_flag("!--no-figure", o->figure, "do not render study.png");
  sub->add_option("--N", o->ns, "the N of the J_N columns")
      ->delimiter(',')
      ->capture_default_str()
      ->type_name("LIST");
  CLI::Option* precision =
      sub->add_option("--precision", o->precision,
                      "every batch runs each (shape, D) point until its J_N intervals are about "
                      "+-H, as batch --precision [default: the study file's \"precision\", if any]")
          ->type_name("H");
  CLI::Option* min_runs =
      sub->add_option("--min-runs", o->min_runs, "with --precision: the pilot's runs per point")
          ->type_name("M");
  CLI::Option* max_runs =
      sub->add_option("--max-runs", o->max_runs,
                      "with --precision: the most runs per point [default: --runs]")
          ->type_name("M");
  sub->add_flag("--quiet", o->quiet, "no progress on stderr");
  add_gl_flag(*sub);
  sub->callback([o, precision, min_runs, max_runs] {
    o->precision_given = precision->count() > 0;
    o->min_runs_given = min_runs->count() > 0;
    o->max_runs_given = max_runs->count() > 0;
    drop_duplicates(o->ns);
    study_command(*o);
  });
}

}  // namespace clogbox::cli

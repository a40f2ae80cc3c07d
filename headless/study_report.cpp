// `clogbox study`'s summary of a study directory (study_report.h).
#include "study_report.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <set>

#include "clogbox/batch_files.h"
#include "clogbox/file_io.h"
#include "clogbox/journal.h"
#include "clogbox/number_format.h"
#include "clogbox/paired.h"
#include "clogbox/render/figures.h"
#include "clogbox/render/plot.h"
#include "clogbox/study_shapes.h"
#include "cmd_snapshot.h"
#include "gl_flag.h"
#include "offscreen/offscreen_render.h"
#include "usage_error.h"

namespace clogbox::cli {

namespace {

// One arm's batch over one sweep, as its directory holds it.
struct ArmSweepJournal {
  const StudyArm* arm = nullptr;
  const StudySweep* sweep = nullptr;
  std::vector<JournalRecord> records;
  std::optional<Protocol> protocol;  // batch.json's, when it is there
};

// Every arm x sweep batch with a journal, in arm order, then sweep order.
std::vector<ArmSweepJournal> read_journals(const StudyPlan& plan, const std::string& out) {
  namespace fs = std::filesystem;
  std::vector<ArmSweepJournal> journals;
  for (const StudyArm& arm : plan.arms)
    for (const StudySweep& sweep : plan.sweeps) {
      if (!arm.runs_sweep(sweep.name)) continue;
      const std::string dir = study_batch_dir(out, arm, sweep);
      std::error_code ec;
      if (!fs::exists(dir + "/runs.csv", ec)) continue;
      ArmSweepJournal j{&arm, &sweep, {}, std::nullopt};
      try {
        j.records = read_journal(dir + "/runs.csv").records;
      } catch (const JournalError& e) {
        throw UsageError(e.what());
      }
      if (const auto manifest = read_manifest(dir + "/batch.json"))
        j.protocol = manifest->config.protocol;
      journals.push_back(std::move(j));
    }
  return journals;
}

// Rows for every arm x point of the journals, in their order.
std::vector<StudyRow> study_rows(const std::vector<ArmSweepJournal>& journals,
                                 const std::vector<int>& ns) {
  std::vector<StudyRow> rows;
  for (const ArmSweepJournal& j : journals)
    for (auto& g : journal_statistics(j.records, ns)) rows.push_back({j.arm->name, g});
  return rows;
}

const ArmSweepJournal* find_journal(const std::vector<ArmSweepJournal>& journals,
                                    const StudyArm& arm, const StudySweep& sweep) {
  for (const ArmSweepJournal& j : journals)
    if (j.arm == &arm && j.sweep == &sweep) return &j;
  return nullptr;
}

// Every arm after the first against the first (the reference), over each sweep both have a
// journal of. The protocol decides which avalanches count: batch.json's when both batches name
// the same one, else each journal's own lines decide (paired_shifts without a protocol).
std::vector<StudyPairing> study_pairings(const StudyPlan& plan,
                                         const std::vector<ArmSweepJournal>& journals,
                                         const std::vector<int>& ns) {
  std::vector<StudyPairing> pairings;
  const StudyArm& reference = plan.arms.front();
  for (size_t i = 1; i < plan.arms.size(); ++i)
    for (const StudySweep& sweep : plan.sweeps) {
      const ArmSweepJournal* a = find_journal(journals, plan.arms[i], sweep);
      const ArmSweepJournal* b = find_journal(journals, reference, sweep);
      if (!a || !b) continue;
      const std::optional<Protocol> protocol =
          a->protocol && a->protocol == b->protocol ? a->protocol : std::nullopt;
      pairings.push_back({plan.arms[i].name, reference.name, sweep.name,
                          paired_shifts(a->records, b->records, ns, protocol)});
    }
  return pairings;
}

// Per arm, whether its knob moves one point more than another: the differences of its paired
// shifts between the points of all its sweeps (none when the arm shares a single point).
void print_shift_differences(const std::vector<StudyShiftDifferences>& arms) {
  for (const StudyShiftDifferences& arm : arms) {
    std::printf("\n");
    std::fputs(shift_difference_table(arm.arm, arm.reference, arm.differences).c_str(), stdout);
  }
}

// Within each arm's batch over each sweep, its shapes against each other at each aperture
// (study_shapes.h): a table and OUT/study_shapes.csv, when some sweep has two shapes.
void report_shapes(const std::vector<ArmSweepJournal>& journals, const std::vector<int>& ns,
                   const std::string& out) {
  std::vector<StudyShapeDifference> differences;
  for (const ArmSweepJournal& j : journals) {
    const auto d =
        study_shape_differences(j.arm->name, j.sweep->name, journal_statistics(j.records, ns), ns);
    differences.insert(differences.end(), d.begin(), d.end());
  }
  if (differences.empty()) return;
  std::printf("\n");
  std::fputs(study_shapes_table(differences).c_str(), stdout);
  write_file_atomically(out + "/study_shapes.csv", study_shapes_csv(differences));
  std::printf("study: wrote %s/study_shapes.csv\n", out.c_str());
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
    // Arms fill the x axis and their bars reach every corner: the legend goes beside the axes
    // (in both panels, so that their arms stay one above the other).
    p.legend = render::LegendPosition::kOutsideRight;
    size_t k = 0;
    int rank = 0;  // of d among this shape's apertures: `points` is ordered by shape, then D
    std::optional<Shape> previous;
    for (const auto& [shape, d] : points) {
      rank = previous == shape ? rank + 1 : 0;
      previous = shape;
      render::Series s;
      s.label = shape_name(shape) + ", D = " + format_double(d);
      // One shape at several apertures (heptagons at D = 3.5, 4.5 and 6) in tints and hollow
      // markers, so the legend tells them apart.
      render::style_shape_at_aperture(s, shape, rank);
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

}  // namespace

void report_study(const StudyPlan& plan, const std::string& out, const std::vector<int>& ns,
                  bool figure) {
  const std::vector<ArmSweepJournal> journals = read_journals(plan, out);
  const std::vector<StudyRow> rows = study_rows(journals, ns);
  if (rows.empty()) throw UsageError(out + ": no journal of this study's arms and sweeps yet");
  write_file_atomically(out + "/study.csv", study_csv(rows, ns));
  std::fputs(study_table(rows, ns).c_str(), stdout);
  std::printf("study: wrote %s/study.csv\n\n", out.c_str());
  std::fputs(study_diagnostics_table(rows).c_str(), stdout);
  report_shapes(journals, ns, out);
  // A study of one arm, or one whose other arms have no journal yet, has nothing to pair: no
  // table, and no study_paired.csv written (nor one removed: like study.png under --no-figure, a
  // file left by an earlier report stays).
  const std::vector<StudyPairing> pairings =
      plan.arms.size() > 1 ? study_pairings(plan, journals, ns) : std::vector<StudyPairing>{};
  if (!pairings.empty()) {
    for (const StudyPairing& p : pairings) {
      // Both journals exist but share no avalanche yet (one was just started): a line saying
      // so, where a table would be a header over nothing.
      if (p.shifts.empty()) {
        std::printf("\nsweep %s: no paired runs of %s and %s yet\n", p.sweep.c_str(), p.arm.c_str(),
                    p.reference.c_str());
        continue;
      }
      std::printf("\nsweep %s:\n", p.sweep.c_str());
      std::fputs(paired_table(p.arm, p.reference, p.shifts).c_str(), stdout);
    }
    const std::vector<StudyShiftDifferences> differences = study_shift_differences(pairings);
    print_shift_differences(differences);
    write_file_atomically(out + "/study_paired.csv", study_paired_csv(pairings));
    std::printf("study: wrote %s/study_paired.csv\n", out.c_str());
    // Written when some arm has two points to compare, as its table is printed only then.
    if (!differences.empty()) {
      write_file_atomically(out + "/study_differences.csv", study_differences_csv(differences));
      std::printf("study: wrote %s/study_differences.csv\n", out.c_str());
    }
  }
  if (figure) {
    start_gl();
    const int w = 1600, h = 900 * int(ns.size());
    const render::FigureLayout layout =
        render::layout_figure_detailed(study_figure(plan, rows, ns), w, h);
    const render::Image image = offscreen::render_offscreen(layout.draw, w, h, 2);
    write_image(image, out + "/study.png", "--out");
    std::printf("study: wrote %s/study.png\n", out.c_str());
  }
}

}  // namespace clogbox::cli

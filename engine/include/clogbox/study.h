// A study: several arms (a configuration each: the default, or one modelling knob changed) run
// over the same sweeps of shapes x apertures with the same seeds, so every arm is compared with
// the default run for run (paired). Each arm x sweep is an ordinary batch directory,
// OUT/<arm>/<sweep>/, resumable and extendable to more runs. The study file is JSON:
//   { "description": "...", "runs": 10, "precision": 0.1, "set": {config key: value, ...},
//     "sweeps": [{"name": "heptagon-4.5", "shapes": "heptagon", "apertures": "4.5"}, ...],
//     "arms":   [{"name": "default", "set": {}}, {"name": "walls-box", "set": {"walls": "box"},
//                 "sweeps": ["heptagon-4.5"]}] }          (an arm's "sweeps": only those)
// "precision" (optional) makes every batch a `batch --precision H` one, "runs" its most runs per
// point.
#pragma once

#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "clogbox/batch.h"
#include "clogbox/journal.h"
#include "clogbox/paired.h"

namespace clogbox {

// (config key, value as text), applied in order over the defaults with set_config_field().
using Settings = std::vector<std::pair<std::string, std::string>>;

struct StudySweep {
  std::string name;       // directory name: [a-z0-9.-]+
  std::string shapes;     // as batch --shapes
  std::string apertures;  // as batch --apertures
};

struct StudyArm {
  std::string name;                 // directory name: [a-z0-9.-]+
  std::string note;                 // what the arm changes and why, for tables
  Settings set;                     // over the study's own settings
  std::vector<std::string> sweeps;  // the sweeps this arm runs, by name; empty: every sweep
  bool runs_sweep(const std::string& sweep) const;
};

struct StudyPlan {
  std::string description;
  int64_t runs = 0;      // per shape and aperture (with precision: at most)
  double precision = 0;  // --precision H of every batch; 0: a fixed number of runs
  Settings set;          // every arm's base
  std::vector<StudySweep> sweeps;
  std::vector<StudyArm> arms;
};

struct StudyError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Parses and checks a study file: every key known, every setting a valid value of its field,
// every arm's configuration valid, names unique. Throws StudyError naming `source` and the key.
StudyPlan parse_study(std::string_view text, const std::string& source);
StudyPlan load_study_file(const std::string& path);

// The arm's settings: the study's, then the arm's own.
Settings arm_settings(const StudyPlan& plan, const StudyArm& arm);
// The arm's configuration: its settings over the defaults (shape and aperture come from the
// sweep). A plan from parse_study() always applies; a setting that does not throws StudyError.
Config arm_config(const StudyPlan& plan, const StudyArm& arm);
// The sweep's shapes and apertures with `runs` per point (parse_study() checked the lists).
Sweep study_sweep(const StudySweep& sweep, int64_t runs);
// OUT/<arm>/<sweep>
std::string study_batch_dir(const std::string& out, const StudyArm& arm, const StudySweep& sweep);

// One line of the study's table: an arm at one (shape, D).
struct StudyRow {
  std::string arm;
  GroupStatistics stats;
};
// OUT/study.csv: arm,shape,aperture,runs,avalanches,unsettled,J_<N>,low,high...,mean_s,median_s,
// mean_arch,arch_side_share,packing_fraction,packing_order,awake_grains (means), then the
// diagnostics' sample sizes and 95% intervals: clogs,arch_side_share_low/high,windows_asleep
// (share of the clog windows that ended asleep) and its low/high,packings,packing_fraction_low/
// high,packing_order_low/high,awake_grains_low/high (a bound not known is empty).
std::string study_csv(const std::vector<StudyRow>& rows, const std::vector<int>& ns);
// The same as an aligned table for a terminal.
std::string study_table(const std::vector<StudyRow>& rows, const std::vector<int>& ns);
// The diagnostics of each row with their 95% intervals and sample sizes, as a terminal table: the
// arch's side-to-side share and the share of clog windows that ended asleep (over the clogs),
// the packing fraction and order (over the fills), the grains awake at the window's end (over
// the avalanches). The first table's columns are these intervals' means.
std::string study_diagnostics_table(const std::vector<StudyRow>& rows);

// An arm read run by run against the reference arm (the study's first) over one sweep both ran.
struct StudyPairing {
  std::string arm, reference, sweep;
  std::vector<PairedShift> shifts;  // paired_shifts(arm's journal, reference's journal, ...)
};
// OUT/study_paired.csv: arm,reference,sweep,shape,aperture,N,pairs,only_arm,only_reference,both,
// shift,shift_low,shift_high,mcnemar_p; one line per pairing, point and N, in the order given.
std::string study_paired_csv(const std::vector<StudyPairing>& pairings);

// Does an arm move one point more than another? Its shifts against the reference over all its
// sweeps, differenced between every two points at each N (shift_differences).
struct StudyShiftDifferences {
  std::string arm, reference;
  std::vector<ShiftDifference> differences;
};
// Per arm of `pairings` (in their order), its differences; arms with fewer than two points at an
// N have none and are left out.
std::vector<StudyShiftDifferences> study_shift_differences(
    const std::vector<StudyPairing>& pairings);
// OUT/study_differences.csv: arm,reference,N,first_shape,first_aperture,first_shift,second_shape,
// second_aperture,second_shift,difference,low,high; one line per arm, N and two points.
std::string study_differences_csv(const std::vector<StudyShiftDifferences>& arms);

}  // namespace clogbox

// The Figure 1 montage of a reproduced sweep: for each montage shape, the first clog (lowest run
// index) at the aperture nearest the requested one, rebuilt from the journal alone. The run's
// packing is settled again from its seed and discharged with replay_final_frame(): the simulation
// is deterministic, so the picture is that run's own final state (checked: the replay clogs with
// the same s).
#pragma once

#include <string>
#include <vector>

#include "clogbox/batch.h"
#include "clogbox/journal.h"
#include "clogbox/render/panels.h"

namespace clogbox::cli {

struct MontagePanel {
  JournalRecord record;  // the clog shown
  render::Panel panel;   // its final frame and label
  bool replay_matches = false;
};

// The records chosen for the montage: one clog per shape of `shapes` (in that order) at the
// aperture of the records nearest `target`. Shapes without a clog there are left out.
std::vector<JournalRecord> choose_montage_runs(const std::vector<JournalRecord>& records,
                                               const std::vector<Shape>& shapes, double target);

// Rebuilds the final frame of each chosen run (one thread per panel). `base` is the batch's base
// configuration (its manifest); shape and aperture come from the record.
std::vector<MontagePanel> build_montage(const Config& base,
                                        const std::vector<JournalRecord>& chosen);

}  // namespace clogbox::cli

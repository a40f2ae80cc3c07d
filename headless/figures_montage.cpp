#include "figures_montage.h"

#include <future>
#include <map>

#include "clogbox/config_io.h"
#include "figures_data.h"

namespace clogbox::cli {

std::vector<JournalRecord> choose_montage_runs(const std::vector<JournalRecord>& records,
                                               const std::vector<Shape>& shapes, double target) {
  const double aperture = nearest_aperture(records, target);
  std::map<Shape, const JournalRecord*> first;
  for (const auto& r : records) {
    if (r.aperture != aperture || r.outcome != Outcome::kClogged) continue;
    auto& slot = first[r.shape];
    if (slot == nullptr || r.run < slot->run) slot = &r;
  }
  std::vector<JournalRecord> chosen;
  for (Shape shape : shapes)
    if (const auto it = first.find(shape); it != first.end()) chosen.push_back(*it->second);
  return chosen;
}

std::vector<MontagePanel> build_montage(const Config& base,
                                        const std::vector<JournalRecord>& chosen) {
  std::vector<std::future<Frame>> jobs;
  for (const auto& r : chosen) {
    const Config config = run_config(base, r.shape, r.aperture);
    const uint64_t seed = r.seed;
    jobs.push_back(std::async(std::launch::async, [config, seed] {
      return replay_final_frame(config, settle_packing(config, seed), seed);
    }));
  }
  std::vector<MontagePanel> panels;
  for (size_t i = 0; i < chosen.size(); ++i) {
    MontagePanel m;
    m.record = chosen[i];
    m.panel.frame = jobs[i].get();
    m.replay_matches = m.panel.frame.passed == m.record.s && m.panel.frame.phase == Phase::kClogged;
    m.panel.label = render::panel_letter(static_cast<int>(i)) + " " + shape_name(m.record.shape) +
                    "s, run " + std::to_string(m.record.run) +
                    ", s = " + std::to_string(m.record.s);
    panels.push_back(std::move(m));
  }
  return panels;
}

}  // namespace clogbox::cli

#include "result_json.h"

#include <cstdio>
#include <nlohmann/json.hpp>

#include "clogbox/config_io.h"

namespace clogbox::cli {

std::string run_result_json(const Config& config, const RunResult& r, const RunTimings& timings,
                            int indent) {
  nlohmann::ordered_json j;
  j["program"] = "clogbox";
  j["version"] = CLOGBOX_VERSION;
  j["configuration"] = nlohmann::ordered_json::parse(config_to_json(config, -1));
  j["seed"] = r.seed;
  j["outcome"] = outcome_name(r.outcome);
  j["s"] = r.s;
  j["censored"] = r.censored;
  j["remaining"] = r.remaining;
  j["arch"] = {{"size", r.arch.grains.size()}, {"grains", r.arch.grains},
               {"path", r.arch.path},          {"span", r.arch.span},
               {"com_height", r.arch.height},  {"side_share", r.arch_side_share}};
  j["duration_s"] = r.duration_s;
  j["flow_time_s"] = r.flow_time_s;
  j["flow_rate"] = r.flow_rate;
  j["window_ended_asleep"] = r.window_ended_asleep;
  j["window_ended_quiescent"] = r.window_ended_quiescent;
  j["discharge_steps"] = r.discharge_steps;
  // Arches that spanned the aperture and broke before the clog (docs/physics.md, "Transient
  // arches"), as in the journal's transient_arches column.
  j["transient_arches"] = r.transient_arches;
  j["awake_at_end"] = {{"grains", r.awake_grains},
                       {"mean_height", r.awake_height},
                       {"mean_distance_from_aperture", r.awake_distance}};
  char hash[17];
  std::snprintf(hash, sizeof hash, "%016llx", static_cast<unsigned long long>(r.state_hash));
  j["state_hash"] = hash;
  const Packing& p = r.packing_info;
  j["packing"] = {{"settled", p.settled},
                  {"fill_height", p.fill_height},
                  {"wall_top", p.wall_top},
                  {"settle_time_s", p.settle_time_s},
                  {"settle_steps", p.settle_steps},
                  {"packing_fraction", p.packing_fraction},
                  {"packing_order", p.packing_order}};
  if (config.protocol == Protocol::kTap)
    j["packing"]["packing_fraction_before_tap"] = p.packing_fraction_before_tap;
  j["timings"] = {{"settle_wall_s", timings.settle_wall_s},
                  {"discharge_wall_s", timings.discharge_wall_s},
                  {"wall_s", timings.settle_wall_s + timings.discharge_wall_s},
                  {"dt_s", config.dt()},
                  {"tau_s", config.tau()}};
  return j.dump(indent);
}

}  // namespace clogbox::cli

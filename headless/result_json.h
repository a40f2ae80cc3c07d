// One avalanche as a JSON object: what `clogbox run` prints.
#pragma once

#include <string>

#include "clogbox/config.h"
#include "clogbox/simulation.h"

namespace clogbox::cli {

struct RunTimings {
  double settle_wall_s = 0;     // real seconds spent filling and settling
  double discharge_wall_s = 0;  // real seconds spent discharging
};

std::string run_result_json(const Config& config, const RunResult& result,
                            const RunTimings& timings, int indent = 2);

}  // namespace clogbox::cli

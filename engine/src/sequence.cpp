// All the avalanches of one fill under the configured protocol.
#include "clogbox/protocol.h"
#include "clogbox/simulation.h"

namespace clogbox {

std::vector<RunResult> discharge_sequence(const Config& config, const Packing& packing,
                                          uint64_t seed, DischargeObserver* observer) {
  if (!protocol_info(config.protocol).avalanche_sequence)
    return {discharge_packing(config, packing, seed, observer)};
  Simulation sim(config, seed);
  sim.load(packing);
  if (sim.phase() != Phase::kSettled) return {sim.result()};
  sim.open_aperture();
  for (;;) {
    if (observer) observer->started(sim);
    while (!phase_is_final(sim.phase())) {
      if (!observer) {
        sim.advance(1 << 20);
        continue;
      }
      sim.step();  // what advance() does, one step at a time so the observer sees each
      observer->stepped(sim);
    }
    if (sim.sequence_done()) break;
    sim.perturb();
  }
  if (observer) observer->finished(sim);
  std::vector<RunResult> out = sim.results();
  for (size_t i = 0; i < out.size(); ++i) out[i].sequence_end = i + 1 == out.size();
  return out;
}

}  // namespace clogbox

// The one-call avalanche for batches: settle a packing, then discharge it (docs/physics.md, "One
// avalanche"). A discharge always starts from a stored packing, fresh or reused, so both agree.
// An observer (a state dump) watches step by step without touching the world.
#include "clogbox/simulation.h"

namespace clogbox {

namespace {
constexpr int64_t kChunk = 1 << 20;  // advance() in chunks; the phase logic decides the end
}

Packing settle_packing(const Config& config, uint64_t seed) {
  Simulation sim(config, seed);
  sim.fill();
  while (sim.phase() == Phase::kSettling) sim.advance(kChunk);
  return sim.packing();
}

RunResult discharge_packing(const Config& config, const Packing& packing, uint64_t seed,
                            DischargeObserver* observer) {
  Simulation sim(config, seed);
  sim.load(packing);
  if (sim.phase() != Phase::kSettled) return sim.result();
  sim.open_aperture();
  if (!observer) {
    while (!phase_is_final(sim.phase())) sim.advance(kChunk);
    return sim.result();
  }
  // advance() is step() in a loop, so stepping one at a time here is the same avalanche.
  observer->started(sim);
  while (!phase_is_final(sim.phase())) {
    sim.step();
    observer->stepped(sim);
  }
  observer->finished(sim);
  return sim.result();
}

RunResult run_avalanche(const Config& config, uint64_t seed) {
  return discharge_packing(config, settle_packing(config, seed), seed);
}

}  // namespace clogbox

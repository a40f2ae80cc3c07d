// The unclog protocol: after a clog the grains in line of sight of the aperture are reinjected at
// the top and the discharge goes on, up to config.avalanches avalanches per fill. Grains that
// pass come back at the top too, so a wide aperture ends an avalanche once N grains have passed.
#include "line_of_sight.h"
#include "protocol_rules.h"
#include "random.h"
#include "reinject.h"

namespace clogbox {

namespace {

// A fill is given up after this many perturbations that restart nothing.
constexpr int kMaxPerturbationTries = 100;

class UnclogRules final : public ProtocolRules {
 public:
  explicit UnclogRules(uint64_t seed) : rng_(seed ^ 0x5EED0F5EED0F5EEDull) {}

  void grain_out(SiloState& s, int id) override {  // every grain that leaves comes back
    Reinjector::reinject(s.silo, s.bodies, s.passed, id, rng_);
    s.passed[id] = 0;
    --s.below;
  }
  bool exhausted(const SiloState& s, int passed_count) const override {
    return passed_count >= s.config.grains;
  }
  bool discharge_waits_window() const override { return false; }

  bool retry_empty_clog(SiloState& s) override {
    if (s.result.first_of_fill || s.result.perturbation_tries >= kMaxPerturbationTries)
      return false;
    remove_line_of_sight(s);
    ++s.result.perturbation_tries;
    return true;
  }
  bool sequence_done(const SiloState& s, Outcome outcome, size_t avalanches) const override {
    return outcome != Outcome::kClogged || int(avalanches) >= s.config.avalanches ||
           s.result.perturbation_tries >= kMaxPerturbationTries;
  }
  void perturb(SiloState& s) override { remove_line_of_sight(s); }
  bool shows_line_of_sight() const override { return true; }
  std::vector<ProtocolNote> notes(const ProtocolView& v) const override {
    std::vector<ProtocolNote> out{{"unclog: avalanche " + std::to_string(v.result.avalanche + 1) +
                                   " of at most " + std::to_string(v.config.avalanches) +
                                   " of this fill"}};
    if (v.phase == Phase::kClogged && !v.sequence_done)
      out.push_back({std::to_string(v.line_of_sight) +
                         (v.line_of_sight == 1 ? " grain" : " grains") +
                         " in line of sight (ringed), removed by the next perturbation",
                     true});
    return out;
  }

 private:
  void remove_line_of_sight(SiloState& s) {
    for (int id : line_of_sight_grains(s.silo, s.bodies, s.passed))
      Reinjector::reinject(s.silo, s.bodies, s.passed, id, rng_);
    s.wake_all();
  }
  Rng rng_;  // reinjection positions, from the run's seed
};

}  // namespace

std::unique_ptr<ProtocolRules> make_unclog_rules(uint64_t seed) {
  return std::make_unique<UnclogRules>(seed);
}

}  // namespace clogbox

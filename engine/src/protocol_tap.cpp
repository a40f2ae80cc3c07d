// The tap protocol: once the pile has come to rest it is tapped config.taps times (the silo, a
// kinematic body, moves up and back by a half-sine pulse, TapPulse) and left to settle after
// each tap, before the aperture opens. The packing fraction before the first tap is recorded.
#include <cstdio>
#include <string>

#include "protocol_rules.h"
#include "tap_pulse.h"

namespace clogbox {

namespace {

std::string fixed4(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4f", v);
  return buf;
}

class TapRules final : public ProtocolRules {
 public:
  explicit TapRules(const Config& config) : pulse_(config) {}

  void reset() override { taps_done_ = 0; }
  bool take_over_at_rest(SiloState& s, double packing_fraction) override {
    if (taps_done_ >= s.config.taps) return false;
    if (taps_done_ == 0) s.info.packing_fraction_before_tap = packing_fraction;
    step_ = 0;
    s.wake_all();  // resting grains must feel the box move
    return true;
  }
  bool step_own_phase(SiloState& s) override {
    b2Body* box = s.silo.box();
    box->SetLinearVelocity(b2Vec2(0, float(pulse_.velocity_at_step(step_))));
    s.silo.step();
    if (++step_ < pulse_.steps()) return false;
    // Back exactly where it started, then the pile settles again.
    box->SetLinearVelocity(b2Vec2(0, 0));
    box->SetTransform(b2Vec2(0, 0), 0);
    ++taps_done_;
    s.wake_all();
    return true;
  }
  int cycles_done() const override { return taps_done_; }
  std::vector<ProtocolNote> notes(const ProtocolView& v) const override {
    std::vector<ProtocolNote> out{{"tap: " + std::to_string(taps_done_) + " of " +
                                   std::to_string(v.config.taps) + " taps done"}};
    const double before = v.packing ? v.packing->packing_fraction_before_tap : 0;
    const double after = v.packing ? v.packing->packing_fraction : 0;
    if (before > 0 && after > 0)
      out.push_back(
          {"packing fraction: " + fixed4(before) + " before tapping, " + fixed4(after) + " after"});
    else if (before > 0)
      out.push_back({"packing fraction before tapping: " + fixed4(before)});
    else if (after > 0)
      out.push_back({"packing fraction: " + fixed4(after) + " (no taps)"});
    return out;
  }

 private:
  TapPulse pulse_;
  int taps_done_ = 0;
  int64_t step_ = 0;
};

}  // namespace

std::unique_ptr<ProtocolRules> make_tap_rules(const Config& config) {
  return std::make_unique<TapRules>(config);
}

}  // namespace clogbox

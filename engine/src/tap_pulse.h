// One tap (tap protocol): the box moves up and back as z(t) = Z sin(pi t / T) for 0 <= t <= T,
// a half-sine displacement whose peak acceleration Z (pi / T)^2 is tap_intensity * g.
#pragma once

#include <cmath>
#include <cstdint>

#include "clogbox/config.h"

namespace clogbox {

class TapPulse {
 public:
  explicit TapPulse(const Config& c)
      : duration_(c.tap_duration),
        dt_(c.dt()),
        amplitude_(c.tap_intensity * c.gravity_units() * (c.tap_duration / kPi) *
                   (c.tap_duration / kPi)),
        steps_(std::max<int64_t>(1, int64_t(std::ceil(c.tap_duration / c.dt() - 1e-9)))) {}

  double amplitude() const { return amplitude_; }  // Z, in d
  int64_t steps() const { return steps_; }
  double displacement(double t) const { return amplitude_ * std::sin(kPi * t / duration_); }
  // The box's velocity during step k: the exact mean over the step, so that integrating it
  // step by step reproduces z(t) at every step's end.
  double velocity_at_step(int64_t k) const {
    const double t0 = double(k) * dt_, t1 = std::min(double(k + 1) * dt_, duration_);
    return t1 > t0 ? (displacement(t1) - displacement(t0)) / dt_ : 0.0;
  }

 private:
  static constexpr double kPi = 3.14159265358979323846;
  double duration_, dt_, amplitude_;
  int64_t steps_;
};

}  // namespace clogbox

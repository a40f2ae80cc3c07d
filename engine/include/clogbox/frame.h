// What a renderer (or a test) needs to know about a silo at one instant: plain data, no Box2D
// types, no OpenGL. Filled by Simulation::frame(); drawn by engine/render.
#pragma once

#include <cstdint>
#include <vector>

#include "clogbox/geometry.h"

namespace clogbox {

enum class Phase {
  kEmpty,        // world built, no grains yet
  kSettling,     // grains placed, falling with the aperture closed
  kSettled,      // static packing, aperture closed, waiting to open
  kUnsettled,    // settling hit its time cap: the run is recorded as unsettled, never discharged
  kTapping,      // tap protocol: the box is being tapped before opening
  kDischarging,  // aperture open, grains flowing
  kClogged,      // clog rule fired with grains held over the aperture (an arch)
  kDischarged,   // clog rule fired with nothing over the aperture: censored avalanche
  kTimedOut      // max_discharge_time reached without a verdict
};
const char* phase_name(Phase phase);
bool phase_is_final(Phase phase);  // unsettled, clogged, discharged, timed out

struct GrainState {
  int id = 0;                  // index in fill order, stable for the life of the silo
  double x = 0, y = 0;         // centre, in d
  double angle = 0;            // radians
  double speed = 0;            // |v| in d/s
  double vx = 0, vy = 0;       // velocity, d/s
  double omega = 0;            // angular velocity, rad/s (counter-clockwise positive)
  int contacts = 0;            // touching grains and walls
  bool in_arch = false;        // part of the blocking arch (after a clog)
  bool passed = false;         // centre fell below the base (still drawn until removed)
  bool line_of_sight = false;  // unclog protocol, after a clog: removed by the next perturbation
};

struct Segment {
  Vec2 a, b;
};

struct Frame {
  GrainGeometry geometry;           // the one grain shape of this silo
  std::vector<GrainState> grains;   // every grain still in the world
  std::vector<Segment> walls;       // side walls and base segments, as they are now
  double width = 20, height = 180;  // silo box, in d
  double wall_top = 180;            // side walls may be extended above height for the fill
  double aperture = 3.5;            // D, centred at x = width / 2
  bool aperture_open = false;
  double base_offset = 0;  // vertical displacement of the box (tap protocol)
  int taps_done = 0;       // tap protocol: taps applied so far
  int avalanche = 0;       // unclog protocol: avalanche of this fill (0 = first)
  Phase phase = Phase::kEmpty;
  double time = 0;        // simulated seconds since the aperture opened (or fill start)
  int passed = 0;         // grains that have passed the aperture
  int total_grains = 0;   // N
  std::vector<int> arch;  // grain ids of the arch, left to right (after a clog)
  // While discharging: the arch the last check found (empty when none), which may still break;
  // and the arches that formed and broke so far (docs/physics.md, "Transient arches").
  std::vector<int> live_arch;
  int transient_arches = 0;
};

}  // namespace clogbox

// Hand-built silo frames for the render tests: a small clogged pile of squares (an arch over the
// aperture, nothing below it) and the same silo discharged. Geometry only; no physics.
#pragma once

#include <cmath>

#include "clogbox/frame.h"
#include "clogbox/geometry.h"

namespace clogbox::test {

inline Frame empty_silo(double width = 12, double height = 30, double aperture = 3) {
  Frame f;
  f.geometry = make_grain_geometry(Shape::kSquare, SizeCriterion::kArea);
  f.width = width;
  f.height = height;
  f.wall_top = height;
  f.aperture = aperture;
  f.aperture_open = true;
  const double l = (width - aperture) / 2, r = (width + aperture) / 2;
  f.walls = {
      {{0, 0}, {0, height}}, {{width, 0}, {width, height}}, {{0, 0}, {l, 0}}, {{r, 0}, {width, 0}}};
  f.phase = Phase::kDischarged;
  return f;
}

// Squares on a lattice of pitch 1 d above the base. Over the aperture the lowest row is missing
// and the row above it (y = 1.5) is the arch.
inline Frame clogged_silo() {
  Frame f = empty_silo();
  const double l = (f.width - f.aperture) / 2, r = (f.width + f.aperture) / 2;
  int id = 0;
  for (int row = 0; row < 8; ++row) {
    for (int col = 0; col < 12; ++col) {
      GrainState g;
      g.x = col + 0.5;
      g.y = row + 0.5;
      const bool over = g.x > l && g.x < r;
      if (over && row == 0) continue;
      g.id = id++;
      g.angle = 0.1 * col;
      g.contacts = (row + col) % 7;
      g.speed = 0.1 * row;
      g.in_arch = over && row == 1;
      if (g.in_arch) f.arch.push_back(g.id);
      f.grains.push_back(g);
    }
  }
  f.phase = Phase::kClogged;
  f.total_grains = static_cast<int>(f.grains.size()) + 3;
  f.passed = 3;
  return f;
}

// A few grains left in the corners: what a silo that emptied looks like.
inline Frame discharged_silo() {
  Frame f = empty_silo();
  int id = 0;
  for (double x : {0.5, 1.5, 10.5, 11.5}) {
    GrainState g;
    g.id = id++;
    g.x = x;
    g.y = 0.5;
    f.grains.push_back(g);
  }
  f.phase = Phase::kDischarged;
  return f;
}

}  // namespace clogbox::test

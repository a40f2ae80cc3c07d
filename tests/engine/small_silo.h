// Small, fast silos for physics tests: the paper's rules and materials, fewer grains.
#pragma once

#include "clogbox/config.h"

inline clogbox::Config small_silo(clogbox::Shape shape, double aperture) {
  clogbox::Config c;
  c.shape = shape;
  c.aperture = aperture;
  c.grains = 150;
  c.width = 10;
  c.height = 25;
  c.clog_timeout = 1.0;
  return c;
}

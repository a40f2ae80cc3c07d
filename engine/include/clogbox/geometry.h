// Grain geometry: equal-area (or equal circumdiameter / perimeter) disks and regular polygons,
// in units of the disk diameter d.
#pragma once

#include <vector>

#include "clogbox/config.h"

namespace clogbox {

struct Vec2 {
  double x = 0, y = 0;
};

// What the shape's part (engine/src/shapes/) tells everyone else: its sizes and its outline.
struct GrainGeometry {
  Shape shape = Shape::kDisk;
  // The outline: a circle of circumradius when round, else the polygon local_vertices.
  bool round = true;
  double circumradius = 0.5;  // R_n: the farthest point from the centre (the disk's radius)
  double inradius = 0.5;      // the largest circle inside, about the centre (apothem)
  double min_width = 1.0;     // the narrowest caliper width: no smaller aperture can pass it
  double area = 0;            // exact area of the ideal shape
  double perimeter = 0;
  std::vector<Vec2> local_vertices;  // counter-clockwise, body frame (empty when round)
};

// The geometry of one grain of `shape` sized by `criterion` relative to a disk of diameter 1.
// Throws std::invalid_argument for a shape nobody registered.
GrainGeometry make_grain_geometry(Shape shape, SizeCriterion criterion);

// A grain's outline in the silo, counter-clockwise: the local_vertices turned by `angle` about
// the centre (x, y), or for a round grain a regular polygon of `disk_points` vertices on its
// circle, the first at `angle` (so the outline shows how far the disk has rolled).
std::vector<Vec2> grain_outline(const GrainGeometry& g, double x, double y, double angle,
                                int disk_points);

}  // namespace clogbox

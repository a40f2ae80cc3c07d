// Grain geometry: equal-area (or equal circumdiameter / perimeter) disks and regular polygons,
// in units of the disk diameter d.
#pragma once

#include <vector>

#include "clogbox/config.h"

namespace clogbox {

struct Vec2 {
  double x = 0, y = 0;
};

struct GrainGeometry {
  Shape shape = Shape::kDisk;
  int vertices = 0;           // 0 for the disk
  double circumradius = 0.5;  // R_n (the disk's radius for the disk)
  double inradius = 0.5;      // apothem (the radius for the disk)
  double area = 0;            // exact area of the ideal shape
  double perimeter = 0;
  std::vector<Vec2> local_vertices;  // counter-clockwise, body frame, one vertex on +x axis
};

// The geometry of one grain of `shape` sized by `criterion` relative to a disk of diameter 1.
GrainGeometry make_grain_geometry(Shape shape, SizeCriterion criterion);

// A grain's outline in the silo, counter-clockwise: the polygon's local_vertices turned by
// `angle` about the centre (x, y), or for the disk a regular polygon of `disk_points` vertices
// on its circle, the first at `angle` (so the outline shows how far the disk has rolled).
std::vector<Vec2> grain_outline(const GrainGeometry& g, double x, double y, double angle,
                                int disk_points);

}  // namespace clogbox

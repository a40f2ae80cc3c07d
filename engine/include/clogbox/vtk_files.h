// VTK XML files of a silo's state, for ParaView and VTK's own readers: the grains of one Frame as
// PolyData (each grain's outline a polygon, its state as cell data), the walls as PolyData, and a
// .pvd collection that makes the frames a time series. Plain ASCII XML (format="ascii"): a dump
// is read by people and small scripts as well as by ParaView, and ASCII needs no byte order,
// header width or base64; docs/cli.md ("State dumps") lists the arrays and their units.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "clogbox/frame.h"

namespace clogbox {

// A disk's outline is a regular polygon of this many vertices: its area is within 0.7% of the
// disk's, and it looks round in ParaView at the size of a silo.
inline constexpr int kDiskOutlinePoints = 32;

// What a grains file records about its instant besides the grains (as field data).
struct VtkFrameFacts {
  double time = 0;           // simulated s since the aperture first opened
  int64_t step = 0;          // time steps since the aperture first opened
  double grain_size = 0.01;  // d in metres: positions are in d, velocities in d/s
};

// The grains of `frame` (every grain still in the world, passed ones included until removed) as
// a VTK XML PolyData document: one polygon per grain (grain_outline, kDiskOutlinePoints for
// disks), cell data id, velocity (3 components, z = 0), angular_velocity, angle, contacts,
// passed (0/1), in_arch (0/1); field data TimeValue, step, avalanche, grains_passed,
// grains_total, clogged, aperture, width, grain_size.
std::string grains_vtp(const Frame& frame, const VtkFrameFacts& facts);

// Part codes of the walls file's "part" cell data.
enum class VtkWallPart { kSideWall = 1, kBase = 2, kApertureEdge = 3 };

// The walls of `frame` as PolyData: the side walls and the base pieces as lines, and (aperture
// open) the aperture's two edges as vertices, each with its "part" (VtkWallPart).
std::string walls_vtp(const Frame& frame);

// A .pvd collection: one DataSet per frame, timestep = its simulated time in s, file relative to
// the .pvd's directory.
struct PvdEntry {
  double time = 0;
  std::string file;
};
std::string pvd_collection(const std::vector<PvdEntry>& entries);

}  // namespace clogbox

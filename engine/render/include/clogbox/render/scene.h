// Frame + Camera + Style -> DrawList: the picture of a silo (walls, base with the aperture's gap,
// grains, the arch, the unclog protocol's line-of-sight grains, the tap protocol's moving box,
// colour scale, scale bar, labels). Pure C++, no GL: tests inspect the list.
#pragma once

#include "clogbox/frame.h"
#include "clogbox/render/camera.h"
#include "clogbox/render/draw_list.h"
#include "clogbox/render/style.h"

namespace clogbox::render {

// Appends the silo as seen by `camera` to `list`, clipped to the camera's viewport, background
// included (the viewport is filled with style.background first).
void build_scene(const Frame& frame, const Camera& camera, const Style& style, DrawList& list);

// The fill colour of one grain under `style` (arch highlight, then the line-of-sight highlight,
// then the colour mode); `speed_max` is the top of the speed scale actually used (see
// scene_speed_max()).
Color grain_color(const GrainState& grain, bool in_arch, const Style& style, double speed_max);
double scene_speed_max(const Frame& frame, const Style& style);

// The colour scales of the speed and contacts modes.
Color speed_color(double fraction);  // 0..1, perceptually ordered dark blue -> yellow
Color contacts_color(int contacts);  // 0..6+

}  // namespace clogbox::render

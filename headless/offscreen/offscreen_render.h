// Pictures without a display: a temporary off-screen context, the shared GL path of
// clogbox/render/render.h, and the context gone again. Safe to call from several threads at once
// (each call has its own context).
#pragma once

#include "clogbox/frame.h"
#include "clogbox/render/camera.h"
#include "clogbox/render/draw_list.h"
#include "clogbox/render/image.h"
#include "clogbox/render/style.h"

namespace clogbox::offscreen {

// Largest off-screen buffer side: bigger pictures are drawn in tiles (bounded memory).
inline constexpr int kMaxBufferSide = 4096;

render::Image render_offscreen(const render::DrawList& list, int width, int height,
                               int supersample = 3);

// One silo snapshot of `width` x `height` pixels with the framing `view`.
render::Image render_frame_offscreen(const Frame& frame, render::View view,
                                     const render::Style& style, int width, int height,
                                     int supersample = 3);

}  // namespace clogbox::offscreen

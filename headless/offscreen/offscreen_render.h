// Pictures without a display: a temporary off-screen context, the shared GL path of
// clogbox/render/render.h. Each thread keeps one context (and its compiled shaders and font
// textures) for all its pictures, so several threads may render at once and a batch does not pay
// llvmpipe's start-up for every snapshot.
#pragma once

#include "clogbox/frame.h"
#include "clogbox/render/camera.h"
#include "clogbox/render/draw_list.h"
#include "clogbox/render/image.h"
#include "clogbox/render/style.h"

namespace clogbox::offscreen {

// The off-screen buffer: pictures bigger than this are drawn in tiles (bounded memory). 2400 x
// 1800 is the default 1600 x 1200 snapshot at 3x supersampling in exactly 2 x 2 tiles, and a
// multiple of 2 and 3 on both sides so tiles are whole output pixels.
inline constexpr int kBufferWidth = 2400, kBufferHeight = 1800;

render::Image render_offscreen(const render::DrawList& list, int width, int height,
                               int supersample = 3);

// One silo snapshot of `width` x `height` pixels with the framing `view`.
render::Image render_frame_offscreen(const Frame& frame, render::View view,
                                     const render::Style& style, int width, int height,
                                     int supersample = 3);

}  // namespace clogbox::offscreen

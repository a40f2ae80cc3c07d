// Picture of a draw list (or a silo) as an Image, through the GL context that is current: drawn at
// `supersample` times the size in tiles no larger than the drawable, read back with glReadPixels
// and box-filtered down. The viewer calls this to save its view; the headless program calls it
// through an off-screen context (headless/offscreen/offscreen_render.h). Same code path for both.
#pragma once

#include "clogbox/frame.h"
#include "clogbox/render/camera.h"
#include "clogbox/render/draw_list.h"
#include "clogbox/render/gl_backend.h"
#include "clogbox/render/image.h"
#include "clogbox/render/style.h"

namespace clogbox::render {

struct RenderOptions {
  int supersample = 3;  // anti-aliasing: 3 x 3 samples per pixel, deterministic
  // The drawable's size: tiles are at most this big. The headless program's buffer, or the
  // viewer's framebuffer (its contents are overwritten: redraw the window afterwards).
  int drawable_width = 0, drawable_height = 0;
  Color background{1, 1, 1, 1};
};

// `list` covers [0, width) x [0, height) pixels. Throws std::invalid_argument on a bad size.
Image render_to_image(const DrawList& list, int width, int height, GlRenderer& renderer,
                      const RenderOptions& options);

// The silo of `frame` seen by `camera` (normally a camera whose viewport is the whole image).
Image render_frame_to_image(const Frame& frame, const Camera& camera, const Style& style, int width,
                            int height, GlRenderer& renderer, const RenderOptions& options);

}  // namespace clogbox::render

// The headless side of render_to_image(): the off-screen context supplies the drawable.
#include "offscreen/offscreen_render.h"

#include <algorithm>

#include "clogbox/render/render.h"
#include "clogbox/render/scene.h"
#include "offscreen/offscreen_context.h"

namespace clogbox::offscreen {

render::Image render_offscreen(const render::DrawList& list, int width, int height,
                               int supersample) {
  const int ss = std::max(1, supersample);
  auto context = create_offscreen_context(std::clamp(width * ss, 1, kMaxBufferSide),
                                          std::clamp(height * ss, 1, kMaxBufferSide));
  render::GlRenderer renderer;
  render::RenderOptions options;
  options.supersample = ss;
  options.drawable_width = context->width();
  options.drawable_height = context->height();
  render::Image image = render::render_to_image(list, width, height, renderer, options);
  renderer.release();  // while the context is still current
  return image;
}

render::Image render_frame_offscreen(const Frame& frame, render::View view,
                                     const render::Style& style, int width, int height,
                                     int supersample) {
  const render::Camera camera = render::make_camera(
      view, frame, {0, 0, static_cast<float>(width), static_cast<float>(height)}, style);
  render::DrawList list;
  render::build_scene(frame, camera, style, list);
  return render_offscreen(list, width, height, supersample);
}

}  // namespace clogbox::offscreen

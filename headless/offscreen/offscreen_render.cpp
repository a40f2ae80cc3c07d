// The headless side of render_to_image(): the off-screen context supplies the drawable.
#include "offscreen/offscreen_render.h"

#include <algorithm>

#include "clogbox/render/render.h"
#include "clogbox/render/scene.h"
#include "offscreen/offscreen_context.h"

namespace clogbox::offscreen {

namespace {

// This thread's context and the renderer whose textures live in it. The renderer is destroyed
// first (members in reverse order), while the context still exists.
struct ThreadRenderer {
  std::unique_ptr<OffscreenContext> context;
  render::GlRenderer renderer;
  ~ThreadRenderer() {
    if (context) {
      context->make_current();
      renderer.release();
    }
  }
};

ThreadRenderer& thread_renderer() {
  thread_local ThreadRenderer tr;
  if (!tr.context) tr.context = create_offscreen_context(kBufferWidth, kBufferHeight);
  tr.context->make_current();
  return tr;
}

}  // namespace

render::Image render_offscreen(const render::DrawList& list, int width, int height,
                               int supersample) {
  ThreadRenderer& tr = thread_renderer();
  render::RenderOptions options;
  options.supersample = std::clamp(supersample, 1, 6);
  options.drawable_width = tr.context->width();
  options.drawable_height = tr.context->height();
  return render::render_to_image(list, width, height, tr.renderer, options);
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

// Supersampled, tiled rendering into an Image through the current context. Tiling lets the same
// code save a 4800 x 3600 supersampled picture from a small window or a bounded OSMesa buffer.
#include "clogbox/render/render.h"

#include <GL/gl.h>

#include <algorithm>
#include <cstring>
#include <stdexcept>
#include <string>

#include "clogbox/render/scene.h"

namespace clogbox::render {

Image render_to_image(const DrawList& list, int width, int height, GlRenderer& renderer,
                      const RenderOptions& options) {
  if (width <= 0 || height <= 0)
    throw std::invalid_argument("image size must be positive, got " + std::to_string(width) + "x" +
                                std::to_string(height));
  const int ss = std::max(1, options.supersample);
  if (options.drawable_width <= 0 || options.drawable_height <= 0)
    throw std::invalid_argument("render_to_image: the drawable's size is not set");
  const int big_w = width * ss, big_h = height * ss;
  Image big(big_w, big_h);
  const int tw = std::min(options.drawable_width, big_w), th = std::min(options.drawable_height, big_h);
  std::vector<uint8_t> tile(static_cast<size_t>(tw) * th * 4);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  for (int ty = 0; ty < big_h; ty += th) {
    for (int tx = 0; tx < big_w; tx += tw) {
      GlTarget target;
      target.framebuffer_width = options.drawable_width;
      target.framebuffer_height = options.drawable_height;
      target.scale = static_cast<float>(ss);
      target.origin = {static_cast<float>(tx) / ss, static_cast<float>(ty) / ss};
      target.clear_color = options.background;
      renderer.draw(list, target);
      glFinish();
      // The tile is the framebuffer's top-left tw x th; GL rows count from the bottom.
      const int cw = std::min(tw, big_w - tx), ch = std::min(th, big_h - ty);
      glReadPixels(0, options.drawable_height - ch, cw, ch, GL_RGBA, GL_UNSIGNED_BYTE, tile.data());
      for (int row = 0; row < ch; ++row) {
        const uint8_t* src = tile.data() + static_cast<size_t>(ch - 1 - row) * cw * 4;
        std::memcpy(big.pixel(tx, ty + row), src, static_cast<size_t>(cw) * 4);
      }
    }
  }
  // The picture is opaque: blending also wrote alpha, which a PNG reader should not see.
  for (size_t i = 3; i < big.rgba.size(); i += 4) big.rgba[i] = 255;
  return downsample(big, ss);
}

Image render_frame_to_image(const Frame& frame, const Camera& camera, const Style& style,
                            int width, int height, GlRenderer& renderer,
                            const RenderOptions& options) {
  DrawList list;
  build_scene(frame, camera, style, list);
  RenderOptions opts = options;
  opts.background = style.background;
  return render_to_image(list, width, height, renderer, opts);
}

}  // namespace clogbox::render

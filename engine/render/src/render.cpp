// Supersampled, tiled rendering into an Image through the current context. Tiling lets the same
// code save a 4800 x 3600 supersampled picture from a small window or a bounded OSMesa buffer.
#include "clogbox/render/render.h"

#include <GL/gl.h>

#include <algorithm>
#include <stdexcept>
#include <string>

#include "clogbox/render/scene.h"

namespace clogbox::render {

namespace {

// Box-filters a tile read with glReadPixels (rows bottom-up, `w` x `h`, both multiples of ss)
// into dst at (dx, dy), top-down. Done per tile so the full supersampled picture never exists.
void downsample_tile(const std::vector<uint8_t>& tile, int w, int h, int ss, Image& dst, int dx,
                     int dy) {
  const int ow = w / ss, oh = h / ss, n = ss * ss;
  std::vector<uint32_t> acc(static_cast<size_t>(w) * 4);
  for (int oy = 0; oy < oh; ++oy) {
    std::fill(acc.begin(), acc.end(), 0u);
    for (int k = 0; k < ss; ++k) {
      const int top_row = oy * ss + k;  // counted from the top of the tile
      const uint8_t* src = tile.data() + static_cast<size_t>(h - 1 - top_row) * w * 4;
      for (size_t i = 0; i < acc.size(); ++i) acc[i] += src[i];
    }
    uint8_t* out = dst.pixel(dx, dy + oy);
    for (int ox = 0; ox < ow; ++ox, out += 4) {
      for (int c = 0; c < 3; ++c) {
        uint32_t sum = 0;
        for (int k = 0; k < ss; ++k) sum += acc[static_cast<size_t>(ox * ss + k) * 4 + c];
        out[c] = static_cast<uint8_t>((sum + n / 2) / n);
      }
      out[3] = 255;  // the picture is opaque, whatever blending wrote into alpha
    }
  }
}

}  // namespace

Image render_to_image(const DrawList& list, int width, int height, GlRenderer& renderer,
                      const RenderOptions& options) {
  if (width <= 0 || height <= 0)
    throw std::invalid_argument("image size must be positive, got " + std::to_string(width) + "x" +
                                std::to_string(height));
  const int ss = std::max(1, options.supersample);
  if (options.drawable_width < ss || options.drawable_height < ss)
    throw std::invalid_argument("render_to_image: the drawable's size is not set");
  // Tiles are whole output pixels: a multiple of ss samples on each side.
  const int tw = std::min(options.drawable_width / ss, width) * ss;
  const int th = std::min(options.drawable_height / ss, height) * ss;
  const int big_w = width * ss, big_h = height * ss;
  Image out(width, height);
  // Kept between calls: a fresh buffer of this size costs more in page faults than the drawing.
  thread_local std::vector<uint8_t> tile;
  tile.resize(static_cast<size_t>(tw) * th * 4);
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
      // The tile is the framebuffer's top-left cw x ch; GL rows count from the bottom.
      const int cw = std::min(tw, big_w - tx), ch = std::min(th, big_h - ty);
      glReadPixels(0, options.drawable_height - ch, cw, ch, GL_RGBA, GL_UNSIGNED_BYTE, tile.data());
      downsample_tile(tile, cw, ch, ss, out, tx / ss, ty / ss);
    }
  }
  return out;
}

Image render_frame_to_image(const Frame& frame, const Camera& camera, const Style& style, int width,
                            int height, GlRenderer& renderer, const RenderOptions& options) {
  DrawList list;
  build_scene(frame, camera, style, list);
  RenderOptions opts = options;
  opts.background = style.background;
  return render_to_image(list, width, height, renderer, opts);
}

}  // namespace clogbox::render

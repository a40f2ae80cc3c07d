// DrawList -> OpenGL, into whatever context is current (the viewer's GLFW window, an OSMesa
// buffer). Uses only OpenGL 1.1 fixed-function calls and client-side vertex arrays, which every
// compatibility context provides; this library links no GL library itself: each program links its
// own (libGL for the viewer, libOSMesa for the headless program).
//
// Requirements on the caller: a compatibility-profile context is current (GLFW's default, OSMesa's
// default). It may be called from inside an ImGui draw callback: a bound shader program, vertex
// array and GL_ARRAY_BUFFER are unbound for the drawing and bound again afterwards, and all other
// state the backend changes is saved and restored (glPushAttrib / glPushClientAttrib / matrices).
#pragma once

#include <map>
#include <utility>

#include "clogbox/render/draw_list.h"

namespace clogbox::render {

struct GlTarget {
  int framebuffer_width = 0, framebuffer_height = 0;  // the drawable, in pixels
  float scale = 1;     // framebuffer pixels per draw-list pixel (supersampling, HiDPI)
  Point origin{0, 0};  // the draw-list point shown at the framebuffer's top-left (tiles)
  bool clear = true;   // clear the framebuffer to clear_color first
  Color clear_color{1, 1, 1, 1};
};

class GlRenderer {
 public:
  GlRenderer() = default;  // no GL calls: textures are made on first use in the current context
  ~GlRenderer();           // releases textures if the context that made them is still current
  GlRenderer(const GlRenderer&) = delete;
  GlRenderer& operator=(const GlRenderer&) = delete;

  void draw(const DrawList& list, const GlTarget& target);
  // Deletes the font textures now (call with the context current before destroying it).
  void release();

 private:
  unsigned texture_for(int size_px, int page);
  void draw_texts(const DrawList& list, const GlTarget& target);
  std::map<std::pair<int, int>, unsigned> textures_;  // font atlas textures by (size, page)
};

}  // namespace clogbox::render

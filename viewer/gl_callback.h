// Draws a render::DrawList (a plot from the shared plot layout) at its place in an ImGui window:
// an ImGui draw callback runs the render library's GL backend in the middle of ImGui's own drawing,
// so windows and popups above the plot still cover it. The lists live until the frame is drawn.
#pragma once

#include <deque>

#include "clogbox/render/draw_list.h"
#include "clogbox/render/gl_backend.h"

struct ImDrawList;
struct ImDrawCmd;

namespace clogbox::viewer {

class GlCallbacks {
 public:
  explicit GlCallbacks(render::GlRenderer& renderer) : renderer_(renderer) {}
  // Clears the previous frame's lists (call before building the UI).
  void begin_frame(int framebuffer_width, int framebuffer_height, float framebuffer_scale);
  // Queues `list` on `target`, drawn where the callback sits in ImGui's order. The list's units
  // are ImGui units divided by `ui_scale` (so a plot laid out at nominal size grows with HiDPI).
  void add(ImDrawList* target, render::DrawList list, float ui_scale = 1);

 private:
  struct Item {
    GlCallbacks* owner;
    render::DrawList list;
    float ui_scale;
  };
  static void run(const ImDrawList*, const ImDrawCmd* cmd);
  render::GlRenderer& renderer_;
  std::deque<Item> items_;  // a deque: callbacks keep pointers to the items
  render::GlTarget target_;
};

}  // namespace clogbox::viewer

// The GLFW window, its GL context and Dear ImGui's GLFW + OpenGL2 backends. OpenGL2 because the
// render library draws with GL 1.1 client-side arrays too: one compatibility context serves both,
// with no shader state to save between them. HiDPI: fonts and sizes follow the content scale.
#pragma once

#include <string>

#include "clogbox/render/image.h"

struct GLFWwindow;

namespace clogbox::viewer {

class Window {
 public:
  // Throws std::runtime_error (with GLFW's reason) when no window or context can be made.
  Window(int width, int height, const std::string& title);
  ~Window();
  Window(const Window&) = delete;
  Window& operator=(const Window&) = delete;

  bool should_close() const;
  // Polls events and starts an ImGui frame (rebuilding fonts first if the content scale changed).
  void begin_frame();
  // Clears the framebuffer; the caller then draws the scene and calls finish_frame().
  void clear(float r, float g, float b);
  // Draws ImGui's output over the scene; the back buffer then holds the finished window.
  void render_ui();
  void swap();

  int framebuffer_width() const { return fb_w_; }
  int framebuffer_height() const { return fb_h_; }
  float framebuffer_scale() const;  // framebuffer pixels per ImGui unit (window coordinate)
  float content_scale() const { return content_scale_; }  // the monitor's UI scale (HiDPI)
  // ImGui units per unscaled UI unit: the content scale over the framebuffer scale (X11 reports
  // HiDPI as content scale with a 1:1 framebuffer; macOS as a 2:1 framebuffer).
  float ui_scale() const;

  // The whole back buffer (panels included) as an image, row 0 at the top.
  render::Image read_back_buffer() const;

 private:
  void rebuild_fonts();
  GLFWwindow* window_ = nullptr;
  int fb_w_ = 0, fb_h_ = 0;
  float content_scale_ = 1;
  float ui_scale_ = 1;
  bool fonts_dirty_ = true;
  friend void on_content_scale(GLFWwindow*, float, float);
};

}  // namespace clogbox::viewer

#include "window.h"

#include <GLFW/glfw3.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl2.h>
#include <imgui.h>

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <stdexcept>

namespace clogbox::viewer {

namespace {

std::string g_glfw_error;

void on_glfw_error(int code, const char* description) {
  g_glfw_error = "GLFW error " + std::to_string(code) + ": " + description;
}

// The UI font is the render library's (CLOGBOX_FONT, else DejaVu Sans), so panels and pictures
// read alike; ImGui's built-in font is the fallback when neither file exists.
std::string ui_font_path() {
  if (const char* env = std::getenv("CLOGBOX_FONT"); env && *env) return env;
  return "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";
}

}  // namespace

void on_content_scale(GLFWwindow* w, float x, float) {
  auto* self = static_cast<Window*>(glfwGetWindowUserPointer(w));
  if (self && x > 0 && x != self->content_scale_) {
    self->content_scale_ = x;
    self->fonts_dirty_ = true;
  }
}

Window::Window(int width, int height, const std::string& title) {
  glfwSetErrorCallback(on_glfw_error);
  if (!glfwInit()) throw std::runtime_error("cannot initialise GLFW: " + g_glfw_error);
  // A GL 2.1 (compatibility) context: fixed-function state and client-side vertex arrays, which
  // both ImGui's OpenGL2 backend and the render library use. Mesa/llvmpipe under Xvfb gives it.
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 2);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 1);
  glfwWindowHint(GLFW_SCALE_TO_MONITOR, GLFW_TRUE);
  window_ = glfwCreateWindow(width, height, title.c_str(), nullptr, nullptr);
  if (!window_) {
    const std::string reason = g_glfw_error;
    glfwTerminate();
    throw std::runtime_error("cannot open a window (is DISPLAY set? try xvfb-run): " + reason);
  }
  glfwMakeContextCurrent(window_);
  glfwSwapInterval(1);
  glfwSetWindowUserPointer(window_, this);
  float sx = 1, sy = 1;
  glfwGetWindowContentScale(window_, &sx, &sy);
  content_scale_ = sx > 0 ? sx : 1;
  glfwSetWindowContentScaleCallback(window_, on_content_scale);

  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  ImGui::GetIO().IniFilename = nullptr;  // the layout is fixed; no imgui.ini in the user's cwd
  ImGui_ImplGlfw_InitForOpenGL(window_, true);
  ImGui_ImplOpenGL2_Init();
  glfwGetFramebufferSize(window_, &fb_w_, &fb_h_);
}

Window::~Window() {
  ImGui_ImplOpenGL2_Shutdown();
  ImGui_ImplGlfw_Shutdown();
  ImGui::DestroyContext();
  glfwDestroyWindow(window_);
  glfwTerminate();
}

bool Window::should_close() const { return glfwWindowShouldClose(window_); }

void Window::rebuild_fonts() {
  ImGuiIO& io = ImGui::GetIO();
  io.Fonts->Clear();
  // Glyphs are rasterised at framebuffer resolution and shown at 1 / fb scale, so they stay
  // sharp on a 2:1 framebuffer and follow the content scale on a 1:1 one.
  int ww = 0, wh = 0, fw = 0, fh = 0;
  glfwGetWindowSize(window_, &ww, &wh);
  glfwGetFramebufferSize(window_, &fw, &fh);
  const float fb_scale = ww > 0 && fw > 0 ? static_cast<float>(fw) / ww : 1.0f;
  const float size = 15.0f * std::max(content_scale_, fb_scale);
  io.FontGlobalScale = 1.0f / fb_scale;
  ui_scale_ = content_scale_ / fb_scale;
  const std::string path = ui_font_path();
  bool loaded = false;
  if (std::ifstream(path).good()) loaded = io.Fonts->AddFontFromFileTTF(path.c_str(), size);
  if (!loaded) {
    ImFontConfig config;
    config.SizePixels = 13.0f * std::max(content_scale_, fb_scale);
    io.Fonts->AddFontDefault(&config);
  }
  ImGui_ImplOpenGL2_DestroyFontsTexture();
  ImGui_ImplOpenGL2_CreateFontsTexture();
  // Sizes (padding, spacing, scrollbars) follow the scale from the unscaled defaults.
  ImGuiStyle style;
  ImGui::StyleColorsDark(&style);
  style.WindowRounding = 0;
  style.ScaleAllSizes(ui_scale_);
  ImGui::GetStyle() = style;
  fonts_dirty_ = false;
}

void Window::begin_frame() {
  glfwPollEvents();
  if (fonts_dirty_) rebuild_fonts();
  glfwGetFramebufferSize(window_, &fb_w_, &fb_h_);
  ImGui_ImplOpenGL2_NewFrame();
  ImGui_ImplGlfw_NewFrame();
  ImGui::NewFrame();
}

void Window::clear(float r, float g, float b) {
  glViewport(0, 0, fb_w_, fb_h_);
  glClearColor(r, g, b, 1);
  glClear(GL_COLOR_BUFFER_BIT);
}

void Window::render_ui() {
  ImGui::Render();
  glViewport(0, 0, fb_w_, fb_h_);
  ImGui_ImplOpenGL2_RenderDrawData(ImGui::GetDrawData());
}

void Window::swap() { glfwSwapBuffers(window_); }

float Window::ui_scale() const { return ui_scale_; }

float Window::framebuffer_scale() const {
  const ImVec2 s = ImGui::GetIO().DisplayFramebufferScale;
  return s.x > 0 ? s.x : 1;
}

render::Image Window::read_back_buffer() const {
  render::Image image(fb_w_, fb_h_);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadBuffer(GL_BACK);
  std::vector<uint8_t> rows(image.rgba.size());
  glReadPixels(0, 0, fb_w_, fb_h_, GL_RGBA, GL_UNSIGNED_BYTE, rows.data());
  // GL's row 0 is the bottom one.
  const size_t stride = static_cast<size_t>(fb_w_) * 4;
  for (int y = 0; y < fb_h_; ++y)
    std::memcpy(image.rgba.data() + y * stride, rows.data() + (fb_h_ - 1 - y) * stride, stride);
  for (size_t i = 3; i < image.rgba.size(); i += 4) image.rgba[i] = 255;  // the window is opaque
  return image;
}

}  // namespace clogbox::viewer

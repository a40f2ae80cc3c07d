// The EGL backend: Mesa's surfaceless platform (EGL_MESA_platform_surfaceless, reached through
// eglGetPlatformDisplayEXT), a pbuffer as the drawable and an OpenGL compatibility-profile context.
// Needs neither a display server nor a GPU: without a render node Mesa draws with llvmpipe, as
// OSMesa does. The display is initialised once per process and shared by every thread's context.
#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <GL/gl.h>

#include <cstdio>
#include <cstring>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "offscreen/offscreen_context.h"

namespace clogbox::offscreen {
namespace {

std::string egl_error_text(const char* call) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "%s failed (EGL error 0x%04x)", call,
                static_cast<unsigned>(eglGetError()));
  return buf;
}

bool has_extension(const char* list, const char* name) {
  if (!list) return false;
  const size_t n = std::strlen(name);
  for (const char* p = list; (p = std::strstr(p, name)) != nullptr; p += n)
    if ((p == list || p[-1] == ' ') && (p[n] == ' ' || p[n] == '\0')) return true;
  return false;
}

// The process's EGL display and the RGBA8 pbuffer config every context uses. It lives until the
// process ends and is never terminated: eglTerminate at exit would unload Mesa's driver while the
// exit-time leak check still needs its name (scripts/lsan.supp), and the process is ending anyway.
class Display {
 public:
  static Display& get() {
    static Display* d = new Display;
    return *d;
  }
  // Throws OffscreenError with the reason when EGL cannot be used here (every time it is asked).
  void check() const {
    if (!error_.empty()) throw OffscreenError(error_);
  }
  EGLDisplay display() const { return display_; }
  EGLConfig config() const { return config_; }
  const std::string& summary() const { return summary_; }

  Display(const Display&) = delete;
  Display& operator=(const Display&) = delete;

 private:
  Display() {
    try {
      open();
    } catch (const OffscreenError& e) {
      error_ = e.what();
      if (display_ != EGL_NO_DISPLAY) eglTerminate(display_);
      display_ = EGL_NO_DISPLAY;
    }
  }

  void open() {
    // Client extensions (EGL 1.5, or EGL_EXT_client_extensions): the platforms this libEGL knows.
    const char* client = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
    if (!has_extension(client, "EGL_EXT_platform_base") ||
        !has_extension(client, "EGL_MESA_platform_surfaceless"))
      throw OffscreenError(
          "libEGL offers no surfaceless platform (needs EGL_EXT_platform_base and "
          "EGL_MESA_platform_surfaceless; Debian: libegl-mesa0)");
    auto get_platform_display = reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(
        eglGetProcAddress("eglGetPlatformDisplayEXT"));
    if (!get_platform_display) throw OffscreenError("eglGetPlatformDisplayEXT is missing");
    display_ = get_platform_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
    if (display_ == EGL_NO_DISPLAY)
      throw OffscreenError(egl_error_text("eglGetPlatformDisplayEXT(surfaceless)"));
    EGLint major = 0, minor = 0;
    if (!eglInitialize(display_, &major, &minor))
      throw OffscreenError(egl_error_text("eglInitialize"));
    if (major < 1 || (major == 1 && minor < 5)) {
      const char* ext = eglQueryString(display_, EGL_EXTENSIONS);
      if (!has_extension(ext, "EGL_KHR_create_context"))
        throw OffscreenError("EGL " + std::to_string(major) + "." + std::to_string(minor) +
                             " without EGL_KHR_create_context: no compatibility profile");
    }
    // Exactly 8 bits per channel with alpha, no multisampling: the pixels glReadPixels returns
    // must be those of an RGBA8 buffer, as OSMesa's are. eglChooseConfig would also offer deeper
    // or multisampled configs first, so the exact one is picked from its list.
    const EGLint wanted[] = {EGL_SURFACE_TYPE,
                             EGL_PBUFFER_BIT,
                             EGL_RENDERABLE_TYPE,
                             EGL_OPENGL_BIT,
                             EGL_RED_SIZE,
                             8,
                             EGL_GREEN_SIZE,
                             8,
                             EGL_BLUE_SIZE,
                             8,
                             EGL_ALPHA_SIZE,
                             8,
                             EGL_NONE};
    EGLint count = 0;
    if (!eglChooseConfig(display_, wanted, nullptr, 0, &count) || count <= 0)
      throw OffscreenError("no EGL config with an RGBA8 pbuffer and desktop OpenGL");
    std::vector<EGLConfig> configs(static_cast<size_t>(count));
    eglChooseConfig(display_, wanted, configs.data(), count, &count);
    bool found = false;
    for (EGLint i = 0; i < count && !found; ++i) {
      const auto attr = [&](EGLint name) {
        EGLint v = -1;
        eglGetConfigAttrib(display_, configs[static_cast<size_t>(i)], name, &v);
        return v;
      };
      if (attr(EGL_RED_SIZE) == 8 && attr(EGL_GREEN_SIZE) == 8 && attr(EGL_BLUE_SIZE) == 8 &&
          attr(EGL_ALPHA_SIZE) == 8 && attr(EGL_SAMPLES) == 0) {
        config_ = configs[static_cast<size_t>(i)];
        found = true;
      }
    }
    if (!found) throw OffscreenError("no EGL config with exactly 8 bits per channel");
    const char* vendor = eglQueryString(display_, EGL_VENDOR);
    summary_ = "EGL " + std::to_string(major) + "." + std::to_string(minor) + " " +
               (vendor ? vendor : "unknown vendor") + ", surfaceless platform";
  }

  EGLDisplay display_ = EGL_NO_DISPLAY;
  EGLConfig config_ = nullptr;
  std::string summary_, error_;
};

class EglContext final : public OffscreenContext {
 public:
  EglContext(int width, int height) : width_(width), height_(height) {
    if (width <= 0 || height <= 0)
      throw OffscreenError("off-screen buffer size must be positive, got " + std::to_string(width) +
                           "x" + std::to_string(height));
    Display& d = Display::get();
    d.check();
    dpy_ = d.display();
    // The bound API is per thread: each thread that makes a context binds desktop GL itself.
    if (!eglBindAPI(EGL_OPENGL_API)) throw OffscreenError(egl_error_text("eglBindAPI(OpenGL)"));
    // Compatibility profile: the renderer uses OpenGL 1.1 fixed-function calls. No depth or
    // stencil buffer were asked for: a 2D scene drawn in order needs neither.
    const EGLint context_attribs[] = {EGL_CONTEXT_OPENGL_PROFILE_MASK,
                                      EGL_CONTEXT_OPENGL_COMPATIBILITY_PROFILE_BIT, EGL_NONE};
    context_ = eglCreateContext(dpy_, d.config(), EGL_NO_CONTEXT, context_attribs);
    if (context_ == EGL_NO_CONTEXT)
      throw OffscreenError(egl_error_text("eglCreateContext(OpenGL compatibility profile)"));
    const EGLint surface_attribs[] = {EGL_WIDTH, width, EGL_HEIGHT, height, EGL_NONE};
    surface_ = eglCreatePbufferSurface(dpy_, d.config(), surface_attribs);
    if (surface_ == EGL_NO_SURFACE) {
      const std::string error = egl_error_text("eglCreatePbufferSurface") + " for " +
                                std::to_string(width) + "x" + std::to_string(height);
      eglDestroyContext(dpy_, context_);
      throw OffscreenError(error);
    }
    try {
      make_current();
      // The GL entry points this program is linked with must reach this context (with OSMesa
      // linked too they are Mesa's own, which serve Mesa's EGL; another vendor's would not).
      if (!glGetString(GL_VERSION))
        throw OffscreenError("the EGL context is current but the linked GL calls do not reach it");
    } catch (...) {
      release();
      throw;
    }
    summary_ = d.summary();
  }
  ~EglContext() override { release(); }

  void make_current() override {
    if (!eglMakeCurrent(dpy_, surface_, surface_, context_))
      throw OffscreenError(egl_error_text("eglMakeCurrent") + " for a " + std::to_string(width_) +
                           "x" + std::to_string(height_) + " pbuffer");
  }
  int width() const override { return width_; }
  int height() const override { return height_; }
  Backend backend() const override { return Backend::kEgl; }
  std::string description() const override {
    const auto text = [](GLenum name) {
      const auto* s = reinterpret_cast<const char*>(glGetString(name));
      return std::string(s ? s : "unknown");
    };
    return summary_ + "; " + text(GL_RENDERER) + "; OpenGL " + text(GL_VERSION);
  }

 private:
  void release() {
    if (eglGetCurrentContext() == context_)
      eglMakeCurrent(dpy_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    if (surface_ != EGL_NO_SURFACE) eglDestroySurface(dpy_, surface_);
    if (context_ != EGL_NO_CONTEXT) eglDestroyContext(dpy_, context_);
    surface_ = EGL_NO_SURFACE;
    context_ = EGL_NO_CONTEXT;
  }

  int width_, height_;
  EGLDisplay dpy_ = EGL_NO_DISPLAY;
  EGLContext context_ = EGL_NO_CONTEXT;
  EGLSurface surface_ = EGL_NO_SURFACE;
  std::string summary_;
};

}  // namespace

std::unique_ptr<OffscreenContext> create_egl_context(int width, int height) {
  return std::make_unique<EglContext>(width, height);
}

}  // namespace clogbox::offscreen

// The OSMesa backend: Mesa's software rasteriser (llvmpipe) drawing into memory we own. Needs no
// display, so it runs in CI with DISPLAY unset.
#include <GL/osmesa.h>

#include <memory>
#include <string>

#include "offscreen/offscreen_context.h"

namespace clogbox::offscreen {
namespace {

class OsmesaContext final : public OffscreenContext {
 public:
  OsmesaContext(int width, int height) : width_(width), height_(height) {
    if (width <= 0 || height <= 0)
      throw OffscreenError("off-screen buffer size must be positive, got " + std::to_string(width) +
                           "x" + std::to_string(height));
    // Compatibility profile: the renderer uses OpenGL 1.1 fixed-function calls. No depth or
    // stencil buffer: a 2D scene drawn in order needs neither.
    const int attribs[] = {OSMESA_FORMAT,
                           OSMESA_RGBA,
                           OSMESA_DEPTH_BITS,
                           0,
                           OSMESA_STENCIL_BITS,
                           0,
                           OSMESA_ACCUM_BITS,
                           0,
                           OSMESA_PROFILE,
                           OSMESA_COMPAT_PROFILE,
                           0};
    ctx_ = OSMesaCreateContextAttribs(attribs, nullptr);
    if (!ctx_) throw OffscreenError("OSMesaCreateContextAttribs failed (Mesa's libOSMesa)");
    // Not zeroed: GL clears what it draws into, and zeroing 17 MB costs page faults for nothing.
    buffer_.reset(new unsigned char[static_cast<size_t>(width) * static_cast<size_t>(height) * 4]);
    make_current();
  }
  ~OsmesaContext() override { OSMesaDestroyContext(ctx_); }

  void make_current() override {
    if (!OSMesaMakeCurrent(ctx_, buffer_.get(), GL_UNSIGNED_BYTE, width_, height_))
      throw OffscreenError("OSMesaMakeCurrent failed for a " + std::to_string(width_) + "x" +
                           std::to_string(height_) + " buffer");
  }
  int width() const override { return width_; }
  int height() const override { return height_; }
  Backend backend() const override { return Backend::kOsmesa; }
  std::string description() const override {
    const auto text = [](GLenum name) {
      const auto* s = reinterpret_cast<const char*>(glGetString(name));
      return std::string(s ? s : "unknown");
    };
    return "OSMesa; " + text(GL_RENDERER) + "; OpenGL " + text(GL_VERSION);
  }

 private:
  int width_, height_;
  OSMesaContext ctx_ = nullptr;
  std::unique_ptr<unsigned char[]> buffer_;
};

}  // namespace

std::unique_ptr<OffscreenContext> create_osmesa_context(int width, int height) {
  return std::make_unique<OsmesaContext>(width, height);
}

}  // namespace clogbox::offscreen

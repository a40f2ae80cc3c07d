// An OpenGL context with its own pixel buffer and no window or display: what the headless program
// renders into. Two backends, each optional at build time (CMake CLOGBOX_EGL, CLOGBOX_OSMESA):
// EGL on Mesa's surfaceless platform with a pbuffer (egl_context.cpp), and OSMesa
// (osmesa_context.cpp), which Mesa has dropped from its newest releases. The process uses one
// backend for all its contexts (`--gl auto|egl|osmesa`); the renderer only ever sees a current
// compatibility-profile context and its drawable size.
#pragma once

#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace clogbox::offscreen {

struct OffscreenError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

enum class Backend { kAuto, kEgl, kOsmesa };

const char* backend_name(Backend backend);  // "auto", "egl", "osmesa"
std::optional<Backend> parse_backend(std::string_view name);
// The backends this program was built with (kEgl first when both).
std::vector<Backend> built_backends();
bool is_built(Backend backend);

class OffscreenContext {
 public:
  virtual ~OffscreenContext() = default;
  // Makes this context current on the calling thread (one thread at a time).
  virtual void make_current() = 0;
  virtual int width() const = 0;  // of the drawable, in pixels
  virtual int height() const = 0;
  virtual Backend backend() const = 0;          // kEgl or kOsmesa
  virtual std::string description() const = 0;  // backend and GL renderer, for logs and errors
};

// The backend the next contexts are made with: kAuto (the default) takes EGL if it initialises
// and OSMesa otherwise. Call before the first context is made; a request for a backend that is not
// built throws OffscreenError.
void request_backend(Backend backend);
Backend requested_backend();

// Decides the backend once for the whole process (trying EGL first under kAuto) by making a small
// context, and returns it; later calls return the same. Throws OffscreenError when the requested
// backend (or, under kAuto, every backend) fails, with each backend's reason.
Backend resolve_backend();
// Once resolved: "egl" or "osmesa" with the GL renderer and version, e.g. "egl (EGL 1.5 Mesa
// Project, surfaceless platform; llvmpipe (LLVM 15.0.6, 256 bits); OpenGL 4.5 (Compatibility
// Profile) Mesa 22.3.6)". Empty before. Under kAuto with EGL failing, says why EGL was not used.
std::string resolved_backend_description();
std::optional<Backend> resolved_backend();  // nothing before resolve_backend() succeeded

// A compatibility-profile context with an RGBA8 buffer of width x height, made current, from the
// resolved backend (resolving it first if needed). Throws OffscreenError when it cannot.
std::unique_ptr<OffscreenContext> create_offscreen_context(int width, int height);

// Backend factories (egl_context.cpp, osmesa_context.cpp; only those built are defined).
std::unique_ptr<OffscreenContext> create_egl_context(int width, int height);
std::unique_ptr<OffscreenContext> create_osmesa_context(int width, int height);

}  // namespace clogbox::offscreen

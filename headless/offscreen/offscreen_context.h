// An OpenGL context with its own pixel buffer and no window or display: what the headless program
// renders into. Behind an interface because Mesa has dropped OSMesa from its newest releases; an
// EGL (surfaceless / pbuffer) backend can be added beside osmesa_context.cpp and chosen in
// create_offscreen_context().
#pragma once

#include <memory>
#include <stdexcept>
#include <string>

namespace clogbox::offscreen {

struct OffscreenError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

class OffscreenContext {
 public:
  virtual ~OffscreenContext() = default;
  // Makes this context current on the calling thread (one thread at a time).
  virtual void make_current() = 0;
  virtual int width() const = 0;  // of the drawable, in pixels
  virtual int height() const = 0;
  virtual std::string description() const = 0;  // backend and GL renderer, for error messages
};

// A compatibility-profile context with an RGBA8 buffer of width x height, made current.
// Throws OffscreenError when no backend can provide one.
std::unique_ptr<OffscreenContext> create_offscreen_context(int width, int height);

}  // namespace clogbox::offscreen

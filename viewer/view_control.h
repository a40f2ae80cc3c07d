// Which part of the silo the view shows. The framings are the snapshots' own (render::silo_camera,
// render::aperture_camera) and follow the frame and the window size; a wheel zoom or a drag
// switches to a free camera that keeps its centre and scale until the user picks a framing again.
#pragma once

#include "clogbox/frame.h"
#include "clogbox/render/camera.h"
#include "clogbox/render/style.h"

namespace clogbox::viewer {

enum class Framing { kSilo, kAperture, kFree };
const char* framing_name(Framing framing);

class ViewControl {
 public:
  void show_silo() { framing_ = Framing::kSilo; }
  void show_aperture() { framing_ = Framing::kAperture; }
  Framing framing() const { return framing_; }

  // The camera for this frame in `viewport` (framebuffer pixels). Remembers it for zoom/pan.
  const render::Camera& update(const Frame& frame, render::Viewport viewport,
                               const render::Style& style);
  const render::Camera& camera() const { return camera_; }

  // Wheel: `notches` > 0 zooms in about `pixel` (framebuffer pixels). Drag: moves the picture.
  void zoom(render::Point pixel, double notches);
  void pan(float dx, float dy);

  static constexpr double kZoomPerNotch = 1.15;
  static constexpr double kMinScale = 0.5, kMaxScale = 2000;  // pixels per d

 private:
  Framing framing_ = Framing::kSilo;
  render::Camera camera_;
  bool has_camera_ = false;
};

}  // namespace clogbox::viewer

#include "view_control.h"

#include <algorithm>
#include <cmath>

namespace clogbox::viewer {

const char* framing_name(Framing framing) {
  switch (framing) {
    case Framing::kSilo:
      return "whole silo";
    case Framing::kAperture:
      return "aperture";
    case Framing::kFree:
      return "free";
  }
  return "";
}

const render::Camera& ViewControl::update(const Frame& frame, render::Viewport viewport,
                                          const render::Style& style) {
  switch (framing_) {
    case Framing::kSilo:
      camera_ = render::silo_camera(frame, viewport, style);
      break;
    case Framing::kAperture:
      camera_ = render::aperture_camera(frame, viewport, style);
      break;
    case Framing::kFree:
      // Keep the world point at the centre and the scale; only the viewport follows the window.
      camera_.viewport = viewport;
      break;
  }
  has_camera_ = true;
  return camera_;
}

void ViewControl::zoom(render::Point pixel, double notches) {
  if (!has_camera_ || notches == 0) return;
  const double factor = std::pow(kZoomPerNotch, notches);
  const double target = std::clamp(camera_.scale * factor, kMinScale, kMaxScale);
  camera_.zoom_at(pixel, target / camera_.scale);
  framing_ = Framing::kFree;
}

void ViewControl::pan(float dx, float dy) {
  if (!has_camera_ || (dx == 0 && dy == 0)) return;
  camera_.pan(dx, dy);
  framing_ = Framing::kFree;
}

}  // namespace clogbox::viewer

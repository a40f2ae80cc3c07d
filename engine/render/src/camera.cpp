// The two framings of a snapshot. Margins that hold text are in pixels (text does not scale with
// the silo); margins that hold geometry (the walls) are in d.
#include "clogbox/render/camera.h"

#include <algorithm>
#include <cmath>

namespace clogbox::render {
namespace {

constexpr float kMarginPx = 8;  // breathing room around the silo in the whole-silo view

}  // namespace

Point Camera::to_pixels(double x, double y) const {
  return {static_cast<float>(viewport.x + viewport.width / 2 + (x - centre_x) * scale),
          static_cast<float>(viewport.y + viewport.height / 2 - (y - centre_y) * scale)};
}

Vec2 Camera::to_world(Point p) const {
  return {centre_x + (p.x - viewport.x - viewport.width / 2) / scale,
          centre_y - (p.y - viewport.y - viewport.height / 2) / scale};
}

void Camera::zoom_at(Point pixel, double factor) {
  if (!(factor > 0)) return;
  const Vec2 w = to_world(pixel);
  scale *= factor;
  // Keep w under the same pixel: solve to_pixels(w) == pixel for the centre.
  centre_x = w.x - (pixel.x - viewport.x - viewport.width / 2) / scale;
  centre_y = w.y + (pixel.y - viewport.y - viewport.height / 2) / scale;
}

void Camera::pan(float dx, float dy) {
  centre_x -= dx / scale;
  centre_y += dy / scale;
}

std::optional<View> parse_view(std::string_view name) {
  if (name == "silo") return View::kSilo;
  if (name == "aperture") return View::kAperture;
  return std::nullopt;
}

const char* view_name(View view) { return view == View::kSilo ? "silo" : "aperture"; }

// Both framings hold the box's rest position (base at y = 0): a camera that followed the box
// during a tap would hold it still on screen and hide the tap, in the viewer and in a headless
// snapshot alike. The scale does not follow the lift either (a tap lifts the box by a fraction of
// d, inside the margins), so the picture does not breathe with each tap.
Camera silo_camera(const Frame& frame, Viewport viewport, const Style& style) {
  const double t = style.wall_thickness;
  const double base = std::min(0.0, frame.base_offset);
  double top = std::max(frame.wall_top, frame.height);
  const double r = frame.geometry.circumradius;
  for (const GrainState& g : frame.grains) top = std::max(top, g.y + r);
  const double world_w = frame.width + 2 * t;
  const double world_h = top - (base - t);
  const double avail_w = std::max(1.0f, viewport.width - 2 * kMarginPx);
  const double avail_h = std::max(1.0f, viewport.height - 2 * kMarginPx - style.annotation_px);
  Camera cam;
  cam.viewport = viewport;
  cam.scale = std::min(avail_w / world_w, avail_h / world_h);
  cam.centre_x = frame.width / 2;
  // Bottom of the walls sits annotation_px + margin above the viewport's bottom edge.
  const double bottom = (base - t) - (style.annotation_px + kMarginPx) / cam.scale;
  cam.centre_y = bottom + cam.visible_height() / 2;
  return cam;
}

Camera aperture_camera(const Frame& frame, Viewport viewport, const Style& style,
                       double window_width) {
  const double t = style.wall_thickness;
  const double base = std::min(0.0, frame.base_offset);
  const double r = frame.geometry.circumradius;
  double width = window_width > 0 ? window_width : frame.aperture + 10;
  width = std::min(width, frame.width + 2 * t);
  // Height above the base that must be visible: the arch and 3 d of grains above it, and at
  // least as much as the aperture is wide.
  double needed = std::max(frame.aperture, 3.0) + 3;
  for (const GrainState& g : frame.grains) {
    const bool in_arch =
        g.in_arch || std::find(frame.arch.begin(), frame.arch.end(), g.id) != frame.arch.end();
    if (in_arch) needed = std::max(needed, g.y + r - base + 3);
  }
  Camera cam;
  cam.viewport = viewport;
  const double by_width = viewport.width / width;
  const double by_height = (viewport.height - style.annotation_px) / (t + needed);
  cam.scale = std::max(1e-6, std::min(by_width, by_height));
  cam.centre_x = frame.width / 2;
  const double bottom = (base - t) - style.annotation_px / cam.scale;
  cam.centre_y = bottom + cam.visible_height() / 2;
  return cam;
}

Camera make_camera(View view, const Frame& frame, Viewport viewport, const Style& style) {
  return view == View::kSilo ? silo_camera(frame, viewport, style)
                             : aperture_camera(frame, viewport, style);
}

}  // namespace clogbox::render

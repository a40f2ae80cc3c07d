// Where the silo appears in the picture: a viewport (pixels, top-left origin, y down) and a
// world-to-pixel mapping (d, y up). The two framings of the snapshots (the whole silo; the region
// close to the aperture, as in the paper's Figure 1) and zoom/pan for the viewer.
#pragma once

#include <optional>
#include <string_view>

#include "clogbox/frame.h"
#include "clogbox/render/draw_list.h"
#include "clogbox/render/style.h"

namespace clogbox::render {

struct Viewport {
  float x = 0, y = 0, width = 0, height = 0;  // pixels, top-left corner and size
};

struct Camera {
  Viewport viewport;
  double centre_x = 0, centre_y = 0;  // world point (d) at the viewport's centre
  double scale = 10;                  // pixels per d

  Point to_pixels(double x, double y) const;
  Vec2 to_world(Point pixel) const;
  double visible_width() const { return viewport.width / scale; }    // in d
  double visible_height() const { return viewport.height / scale; }  // in d
  // Zoom by `factor` (> 1 zooms in) keeping the world point under `pixel` where it is.
  void zoom_at(Point pixel, double factor);
  // Move the picture by (dx, dy) pixels (drag).
  void pan(float dx, float dy);
};

enum class View { kSilo, kAperture };
std::optional<View> parse_view(std::string_view name);
const char* view_name(View view);

// The whole silo with its walls, and the annotation strip below the base.
Camera silo_camera(const Frame& frame, Viewport viewport, const Style& style);

// The region close to the aperture: `window_width` d wide (0: D + 10 d, at most the silo and its
// walls) centred on the aperture, from just below the base up; zoomed out when needed so that the
// arch and 3 d of grains above it stay in view.
Camera aperture_camera(const Frame& frame, Viewport viewport, const Style& style,
                       double window_width = 0);

Camera make_camera(View view, const Frame& frame, Viewport viewport, const Style& style);

}  // namespace clogbox::render

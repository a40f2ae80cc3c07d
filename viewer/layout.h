// Where the panels and the silo view go in the window: parameters and controls on the left,
// status and statistics on the right, the silo in between. In ImGui units; pure, unit-tested.
#pragma once

namespace clogbox::viewer {

struct Rect {
  float x = 0, y = 0, w = 0, h = 0;
};

struct Layout {
  Rect left, right, scene;
};

// `ui_scale` multiplies the panels' nominal widths (HiDPI). The scene keeps at least a third of
// the width: on a narrow window the panels shrink, they never cover the silo.
Layout layout_window(float width, float height, float ui_scale);

inline constexpr float kLeftPanelWidth = 380, kRightPanelWidth = 480;

}  // namespace clogbox::viewer

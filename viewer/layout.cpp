#include "layout.h"

#include <algorithm>

namespace clogbox::viewer {

Layout layout_window(float width, float height, float ui_scale) {
  width = std::max(width, 1.0f);
  height = std::max(height, 1.0f);
  float left = kLeftPanelWidth * ui_scale, right = kRightPanelWidth * ui_scale;
  const float panels_max = width * 2 / 3;
  if (left + right > panels_max) {
    const float shrink = panels_max / (left + right);
    left *= shrink;
    right *= shrink;
  }
  Layout l;
  l.left = {0, 0, left, height};
  l.right = {width - right, 0, right, height};
  l.scene = {left, 0, width - left - right, height};
  return l;
}

}  // namespace clogbox::viewer

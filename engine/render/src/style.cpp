// Names of the colour modes, as the command line and the viewer spell them.
#include "clogbox/render/style.h"

#include <algorithm>

namespace clogbox::render {

std::optional<ColorMode> parse_color_mode(std::string_view name) {
  if (name == "plain") return ColorMode::kPlain;
  if (name == "speed") return ColorMode::kSpeed;
  if (name == "contacts") return ColorMode::kContacts;
  return std::nullopt;
}

Style default_style(int width, int height) {
  Style s;
  s.font_px = std::max(20.0f, static_cast<float>(std::min(width, height)) / 45.0f);
  s.annotation_px = s.font_px * 2.4f;
  return s;
}

const char* color_mode_name(ColorMode mode) {
  switch (mode) {
    case ColorMode::kPlain:
      return "plain";
    case ColorMode::kSpeed:
      return "speed";
    case ColorMode::kContacts:
      return "contacts";
  }
  return "plain";
}

}  // namespace clogbox::render

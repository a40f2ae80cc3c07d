// Names of the colour modes, as the command line and the viewer spell them.
#include "clogbox/render/style.h"

namespace clogbox::render {

std::optional<ColorMode> parse_color_mode(std::string_view name) {
  if (name == "plain") return ColorMode::kPlain;
  if (name == "speed") return ColorMode::kSpeed;
  if (name == "contacts") return ColorMode::kContacts;
  return std::nullopt;
}

const char* color_mode_name(ColorMode mode) {
  switch (mode) {
    case ColorMode::kPlain: return "plain";
    case ColorMode::kSpeed: return "speed";
    case ColorMode::kContacts: return "contacts";
  }
  return "plain";
}

}  // namespace clogbox::render

// How a silo snapshot looks: colours, line widths, what is annotated. Plain data; the defaults are
// the publication look (white background, light grains with thin dark outlines, red arch).
#pragma once

#include <optional>
#include <string>
#include <string_view>

#include "clogbox/render/draw_list.h"

namespace clogbox::render {

// What the grains' fill colour shows.
enum class ColorMode {
  kPlain,     // one colour (the arch's grains in their own colour)
  kSpeed,     // |v| on a perceptual scale from 0 to speed_max
  kContacts,  // number of contacts, one colour per count (6 and more share the last)
};
std::optional<ColorMode> parse_color_mode(std::string_view name);
const char* color_mode_name(ColorMode mode);

struct Style {
  ColorMode color = ColorMode::kPlain;
  Color background{1, 1, 1, 1};
  Color grain{0.72f, 0.80f, 0.90f, 1};  // light steel blue
  Color arch{0.86f, 0.18f, 0.14f, 1};   // red, distinct from every colour-mode palette's ends
  // While discharging, the arch the last check found (Frame::live_arch), which may still break:
  // the arch's red, paler, so it reads as an arch but not yet as the clog's.
  Color transient_arch{0.96f, 0.64f, 0.60f, 1};
  // Unclog protocol, after a clog: the grains the next perturbation removes (line of sight to the
  // aperture). A thick ring, so an arch grain that is also in line of sight keeps its red fill;
  // grains outside the arch are filled pale yellow too, to read at a glance in a whole-silo view.
  Color line_of_sight{1.00f, 0.62f, 0.00f, 1};       // strong orange ring
  Color line_of_sight_fill{1.00f, 0.93f, 0.35f, 1};  // yellow fill (not arch)
  bool highlight_line_of_sight = true;
  Color outline{0.10f, 0.10f, 0.12f, 1};
  Color wall{0.25f, 0.25f, 0.28f, 1};
  Color text{0, 0, 0, 1};
  bool highlight_arch = true;  // arch grains in `arch` whatever the colour mode
  // Grain outline width in pixels of the final image; capped at 8% of a grain's diameter so a
  // whole-silo view does not turn black.
  float outline_px = 1.3f;
  double wall_thickness = 0.5;  // d, drawn outside the silo
  bool scale_bar = true;        // a bar of a round number of d, labelled
  bool aperture_label = true;   // "D = 3.5 d"
  bool legend = true;           // colour scale for the speed and contacts modes
  double speed_max = 0;         // top of the speed scale in d/s; 0 = the fastest grain of the frame
  float font_px = 20;           // annotation text height
  float annotation_px = 48;     // strip kept below the base for the scale bar and labels
  std::string label;            // drawn at the viewport's top-left when not empty
  // Tap protocol: Config.taps, for the "tap k of K" annotation (a Frame only counts the taps
  // done); 0 leaves out "of K".
  int taps_planned = 0;
};

// The default look for a picture of width x height pixels: annotation text grows with big
// pictures (1/45 of the smaller side, at least 20 px) so it stays legible when printed small.
Style default_style(int width, int height);

}  // namespace clogbox::render

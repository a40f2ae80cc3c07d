#include "reproduce_flags.h"

#include "clogbox/batch.h"
#include "cmd_snapshot.h"
#include "commands.h"

namespace clogbox::cli {

void FigureFlags::add_to(CLI::App& app) {
  app.add_option("--figure2-aperture", figure2_aperture,
                 "D of Figure 2, in d (the sweep's nearest D) [default: the preset's, 3.5]")
      ->check(CLI::PositiveNumber);
  app.add_option("--montage-aperture", montage_aperture,
                 "D of the Figure 1 montage, in d (the sweep's nearest D) [default: the preset's]")
      ->check(CLI::PositiveNumber);
  app.add_option("--montage-shapes", montage_shapes,
                 "the montage's shapes, left to right [default: triangle,square,pentagon]")
      ->type_name("LIST");
  app.add_option("--N", ns, "the N of Figure 3's panels and the J_N columns [default: 15,50]")
      ->delimiter(',')
      ->type_name("LIST");
  app.add_option("--figure2-size", figure2_size, "Figure 2 in pixels [default: 1200x900]")
      ->type_name("WxH");
  app.add_option("--figure3-size", figure3_size, "Figure 3 in pixels [default: 2000x900]")
      ->type_name("WxH");
  app.add_option("--montage-size", montage_size,
                 "the Figure 1 montage in pixels [default: 1800x800]")
      ->type_name("WxH");
  app.add_option("--supersample", supersample,
                 "anti-aliasing: N x N samples per pixel [default: 3]")
      ->check(CLI::Range(1, 4));
  app.add_option("--format", format,
                 "the figures' format: png (drawn off-screen through GL) or svg (vector, the "
                 "same drawing) [default: png]")
      ->check(CLI::IsMember({"png", "svg"}));
}

void FigureFlags::apply(FigureSizes& sizes) const {
  const auto set = [](const std::string& text, const char* flag, int& w, int& h) {
    if (text.empty()) return;
    const ImageSize size = parse_image_size(text, flag);
    w = size.width;
    h = size.height;
  };
  set(figure2_size, "--figure2-size", sizes.figure2_width, sizes.figure2_height);
  set(figure3_size, "--figure3-size", sizes.figure3_width, sizes.figure3_height);
  set(montage_size, "--montage-size", sizes.montage_width, sizes.montage_height);
  if (supersample > 0) sizes.supersample = supersample;
  sizes.svg = format == "svg";
}

void FigureFlags::apply(FigureSettings& settings) const {
  if (figure2_aperture > 0) settings.figure2_aperture = figure2_aperture;
  if (montage_aperture > 0) settings.montage_aperture = montage_aperture;
  if (!montage_shapes.empty()) {
    try {
      (void)parse_shape_list(montage_shapes);
    } catch (const std::invalid_argument& e) {
      throw UsageError(std::string("--montage-shapes: ") + e.what());
    }
    settings.montage_shapes = montage_shapes;
  }
  if (!ns.empty()) {
    for (int n : ns)
      if (n < 1) throw UsageError("--N: " + std::to_string(n) + "; allowed: integers >= 1");
    settings.ns = ns;
  }
}

}  // namespace clogbox::cli

// `clogbox figure1`: the paper's Figure 1, snapshots after a clog for three shapes side by side
// ("(a) triangles, (b) squares, (c) pentagons"), only the region close to the aperture. For every
// shape the runs of the batch seeds (derive_run_seed(--seed, shape, R), R = 0, 1, ...) are tried in
// order until one clogs, so a panel is exactly what `clogbox snapshot --run-index R` shows.
#include <cstdio>
#include <future>
#include <memory>
#include <vector>

#include "clogbox/batch.h"
#include "clogbox/number_format.h"
#include "clogbox/render/panels.h"
#include "clogbox/simulation.h"
#include "cmd_snapshot.h"
#include "commands.h"
#include "gl_flag.h"

namespace clogbox::cli {
namespace {

struct Figure1Options {
  ConfigOptions config;
  std::string out;
  std::string shapes = "triangle,square,pentagon";
  std::string size = "1800x760";
  std::string color = "plain";
  std::string format;
  int tries = 20;
  int supersample = 3;
};

struct FoundClog {
  Frame frame;
  int64_t run = -1;  // -1: no clog in the tries
};

FoundClog find_clog(const Config& config, int tries) {
  for (int64_t run = 0; run < tries; ++run) {
    const uint64_t seed = derive_run_seed(config.seed, config.shape, run);
    const Packing packing = settle_packing(config, seed);
    Frame frame = replay_final_frame(config, packing, seed);
    if (frame.phase == Phase::kClogged) return {std::move(frame), run};
  }
  return {};
}

std::string plural(Shape shape) { return shape_name(shape) + "s"; }

void figure1_command(const Figure1Options& o) {
  const Config base = resolve_config(o.config);
  std::vector<Shape> shapes;
  try {
    shapes = parse_shape_list(o.shapes);
  } catch (const std::invalid_argument& e) {
    throw UsageError(std::string("--shapes: ") + e.what());
  }
  if (shapes.empty()) throw UsageError("--shapes: give at least one shape");
  const ImageSize size = parse_image_size(o.size, "--size");
  const PictureFormat format = picture_format(o.format, o.out, "--out");
  check_output_path(o.out, "--out");
  for (Shape shape : shapes) {
    Config c = base;
    c.shape = shape;
    check_config(c, shape_name(shape));
  }
  if (format == PictureFormat::kPng) start_gl();  // an SVG needs no GL

  // One world per shape, in parallel (independent silos).
  std::vector<std::future<FoundClog>> jobs;
  for (Shape shape : shapes) {
    Config c = base;
    c.shape = shape;
    jobs.push_back(std::async(std::launch::async, find_clog, c, o.tries));
  }
  std::vector<render::Panel> panels;
  for (size_t i = 0; i < shapes.size(); ++i) {
    FoundClog found = jobs[i].get();
    if (found.run < 0) {
      throw std::runtime_error(
          "no clog of " + plural(shapes[i]) + " at D = " + format_double(base.aperture) + " in " +
          std::to_string(o.tries) + " runs; try a smaller --aperture or more --tries");
    }
    std::printf("(%c) %s: run %lld, s = %d, arch of %zu grains\n", static_cast<char>('a' + i),
                plural(shapes[i]).c_str(), static_cast<long long>(found.run), found.frame.passed,
                found.frame.arch.size());
    panels.push_back({std::move(found.frame),
                      render::panel_letter(static_cast<int>(i)) + " " + plural(shapes[i])});
  }
  render::Style style;
  style.color = *render::parse_color_mode(o.color);
  const render::DrawList list = render::build_panels(panels, size.width, size.height, style);
  write_picture(list, size.width, size.height, o.supersample, format, o.out, "--out");
  std::printf("%s: %zu panels, D = %g d\n", o.out.c_str(), panels.size(), base.aperture);
}

}  // namespace

void add_figure1_command(CLI::App& app) {
  auto o = std::make_shared<Figure1Options>();
  CLI::App* sub = app.add_subcommand(
      "figure1",
      "The paper's Figure 1: one clog per shape, side by side and labelled, the region close to "
      "the aperture (D from --aperture). Drawn off-screen: no display needed.");
  sub->add_option("--out", o->out, "the picture to write (atomically): FILE.png or FILE.svg")
      ->type_name("FILE")
      ->required();
  sub->add_option("--shapes", o->shapes, "the panels' shapes, left to right")
      ->type_name("LIST")
      ->capture_default_str();
  sub->add_option("--size", o->size, "picture size in pixels")
      ->type_name("WxH")
      ->capture_default_str();
  sub->add_option("--color", o->color, "grain colours: plain, speed or contacts")
      ->check(CLI::IsMember({"plain", "speed", "contacts"}))
      ->capture_default_str();
  sub->add_option("--tries", o->tries, "runs tried per shape to find a clog")
      ->check(CLI::Range(1, 100000))
      ->capture_default_str();
  sub->add_option("--supersample", o->supersample, "anti-aliasing: N x N samples per pixel")
      ->check(CLI::Range(1, 4))
      ->capture_default_str();
  add_format_flag(*sub, o->format);
  add_gl_flag(*sub);
  add_config_flags(*sub, o->config);
  sub->callback([o] { figure1_command(*o); });
}

}  // namespace clogbox::cli

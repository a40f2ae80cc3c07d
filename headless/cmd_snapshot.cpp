// `clogbox snapshot`: one avalanche to its end, then the PNG of the final state (clogged with its
// arch, or discharged), drawn off-screen. Also `batch --snapshots K`: the PNGs of the first K
// clogs of every (shape, D), beside the journal.
#include "cmd_snapshot.h"

#include <charconv>
#include <cstdio>
#include <filesystem>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <set>

#include "batch_plugin.h"
#include "clogbox/batch.h"
#include "clogbox/config_io.h"
#include "clogbox/render/camera.h"
#include "clogbox/render/scene.h"
#include "clogbox/render/svg.h"
#include "clogbox/simulation.h"
#include "commands.h"
#include "gl_flag.h"
#include "offscreen/offscreen_render.h"
#include "replay_from.h"

namespace clogbox::cli {

namespace fs = std::filesystem;

namespace {
// 1 to 5 decimal digits, nothing else: the whole of `digits`.
bool parse_dimension(std::string_view digits, int& value) {
  if (digits.empty() || digits.size() > 5) return false;
  const auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), value);
  return ec == std::errc{} && end == digits.data() + digits.size() && digits.front() != '+' &&
         digits.front() != '-';
}
}  // namespace

// "WxH" (or "WXH"), digits only. Parsed by hand: std::regex trips GCC 12's -Wmaybe-uninitialized
// inside libstdc++ under -O2 with the sanitizers.
ImageSize parse_image_size(std::string_view text, const std::string& flag) {
  const size_t x = text.find_first_of("xX");
  int w = 0, h = 0;
  if (x != std::string_view::npos && parse_dimension(text.substr(0, x), w) &&
      parse_dimension(text.substr(x + 1), h) && w >= 16 && h >= 16 && w <= 16384 && h <= 16384)
    return {w, h};
  throw UsageError(flag +
                   ": expected WxH in pixels, each from 16 to 16384 (e.g. 1600x1200), got '" +
                   std::string(text) + "'");
}

void check_output_path(const std::string& path, const std::string& flag) {
  if (auto error = check_output_file(path)) throw UsageError(flag + " " + *error);
}

void write_image(const render::Image& image, const std::string& path, const std::string& flag) {
  try {
    render::write_png(image, path);
  } catch (const std::runtime_error& e) {
    throw UsageError(flag + ": " + e.what());
  }
}

std::string snapshot_file_name(Shape shape, double aperture, int64_t run) {
  char buf[128];
  std::snprintf(buf, sizeof buf, "snapshot_%s_D%g_run%06lld.png", shape_name(shape).c_str(),
                aperture, static_cast<long long>(run));
  return buf;
}

PictureFormat picture_format(const std::string& format, const std::string& path,
                             const std::string& flag) {
  const std::string ext = fs::path(path).extension().string();
  const bool svg_ext = ext == ".svg" || ext == ".SVG", png_ext = ext == ".png" || ext == ".PNG";
  if (format.empty()) return svg_ext ? PictureFormat::kSvg : PictureFormat::kPng;
  const PictureFormat f = format == "svg" ? PictureFormat::kSvg : PictureFormat::kPng;
  if ((f == PictureFormat::kSvg && png_ext) || (f == PictureFormat::kPng && svg_ext))
    throw UsageError("--format " + format + ": " + flag + " " + path + " has the extension " + ext +
                     "; give a ." + format + " file or leave --format out");
  return f;
}

const char* picture_extension(PictureFormat format) {
  return format == PictureFormat::kSvg ? "svg" : "png";
}

void add_format_flag(CLI::App& app, std::string& format) {
  app.add_option("--format", format,
                 "picture format: png (drawn off-screen through GL) or svg (vector, no GL) "
                 "[default: from the file's extension, else png]")
      ->check(CLI::IsMember({"png", "svg"}));
}

void write_picture(const render::DrawList& list, int width, int height, int supersample,
                   PictureFormat format, const std::string& path, const std::string& flag) {
  if (format == PictureFormat::kPng) {
    write_image(offscreen::render_offscreen(list, width, height, supersample), path, flag);
    return;
  }
  try {
    render::write_svg(list, width, height, path);
  } catch (const std::runtime_error& e) {
    throw UsageError(flag + ": " + e.what());
  }
}

render::View LookOptions::parsed_view() const { return *render::parse_view(view); }

ImageSize LookOptions::parsed_size(const std::string& flag) const {
  if (!size.empty()) return parse_image_size(size, flag);
  return parsed_view() == render::View::kSilo ? ImageSize{480, 1600} : ImageSize{1600, 1200};
}

render::Style LookOptions::style(ImageSize size) const {
  render::Style s = render::default_style(size.width, size.height);
  s.color = *render::parse_color_mode(color);
  s.label = label;
  return s;
}

render::Camera LookOptions::camera(const Frame& frame, ImageSize size,
                                   const render::Style& s) const {
  const render::Viewport vp{0, 0, static_cast<float>(size.width), static_cast<float>(size.height)};
  if (parsed_view() == render::View::kAperture && window > 0)
    return render::aperture_camera(frame, vp, s, window);
  return render::make_camera(parsed_view(), frame, vp, s);
}

ImageSize LookOptions::scene(const Frame& frame, const std::string& size_flag,
                             render::DrawList& list) const {
  const ImageSize sz = parsed_size(size_flag);
  const render::Style s = style(sz);
  render::build_scene(frame, camera(frame, sz, s), s, list);
  return sz;
}

render::Image LookOptions::draw(const Frame& frame, const std::string& size_flag) const {
  render::DrawList list;
  const ImageSize sz = scene(frame, size_flag, list);
  return offscreen::render_offscreen(list, sz.width, sz.height, supersample);
}

void add_look_flags(CLI::App& app, LookOptions& o, const std::string& prefix,
                    const std::string& default_sizes) {
  app.add_option("--" + prefix + "size", o.size,
                 "picture size in pixels [default: " + default_sizes + "]")
      ->type_name("WxH");
  app.add_option("--" + prefix + "view", o.view,
                 "framing: the region close to the aperture (as in the paper's Figure 1) or the "
                 "whole silo")
      ->check(CLI::IsMember({"aperture", "silo"}))
      ->capture_default_str();
  app.add_option("--" + prefix + "color", o.color,
                 "grain colours: plain, by speed, or by number of contacts (the arch is red)")
      ->check(CLI::IsMember({"plain", "speed", "contacts"}))
      ->capture_default_str();
  app.add_option("--" + prefix + "window", o.window,
                 "width in d of the aperture view [default: D + 10]")
      ->type_name("W")
      ->check(CLI::PositiveNumber);
  app.add_option("--" + prefix + "supersample", o.supersample,
                 "anti-aliasing: N x N samples per pixel")
      ->check(CLI::Range(1, 4))
      ->capture_default_str();
}

namespace {

struct SnapshotOptions {
  ConfigOptions config;
  LookOptions look;
  std::string png, out, format;
  int64_t run_index = -1;
  FromOptions from;
};

void snapshot_command(const SnapshotOptions& o) {
  if (o.png.empty() == o.out.empty())
    throw UsageError(
        "snapshot: give the picture's file with --out FILE (.png or .svg) or --png FILE");
  const std::string flag = o.out.empty() ? "--png" : "--out";
  const std::string path = o.out.empty() ? o.png : o.out;
  const PictureFormat format = picture_format(o.format, path, flag);
  if (flag == "--png" && format == PictureFormat::kSvg)
    throw UsageError("--format svg: --png writes a PNG; give --out FILE.svg");
  std::optional<ReplayTarget> target;
  if (!o.from.dir.empty()) target = resolve_from(o.from, o.config);
  const Config config = target ? target->config : resolve_config(o.config);
  o.look.parsed_size("--size");  // every usage error before the simulation
  check_output_path(path, flag);
  if (format == PictureFormat::kPng) start_gl();
  const uint64_t seed = target             ? target->seed
                        : o.run_index >= 0 ? derive_run_seed(config.seed, config.shape, o.run_index)
                                           : config.seed;
  const Replayed replayed = replay_avalanche(config, seed, target ? target->avalanche : 0);
  const Frame& frame = replayed.final_frame;
  render::DrawList list;
  const ImageSize size = o.look.scene(frame, "--size", list);
  write_picture(list, size.width, size.height, o.look.supersample, format, path, flag);
  std::printf("%s: %s, D = %g d, seed %llu: %s, s = %d, arch of %zu grains\n", path.c_str(),
              shape_name(config.shape).c_str(), config.aperture,
              static_cast<unsigned long long>(seed), phase_name(frame.phase), frame.passed,
              frame.arch.size());
  if (target && !report_replay(*target, replayed.result, stdout)) throw ExitStatus{1};
}

// `batch --snapshots K`. The first K clogs are those with the K lowest run indices: runs finish
// in any order on the worker threads, so a clog is drawn when it is among the K lowest seen so
// far, and the file of a clog pushed out by a lower one is removed again. Files already in DIR
// (from an earlier session, with --resume) count as seen.
class SnapshotBatchPlugin final : public BatchPlugin {
 public:
  void add_flags(CLI::App& batch) override {
    batch
        .add_option("--snapshots", k_,
                    "write PNGs of the first K clogs of every (shape, D) into DIR, named "
                    "snapshot_<shape>_D<D>_run<R>.png")
        ->type_name("K")
        ->check(CLI::NonNegativeNumber);
    add_look_flags(batch, look_, "snapshot-");
    add_gl_flag(batch);
  }
  void check(const BatchStartInfo&) override {
    if (k_ <= 0) return;
    look_.parsed_size("--snapshot-size");
    start_gl();  // before the first run, so metadata.json names the backend
  }
  void start(const BatchStartInfo& info) override {
    dir_ = info.out_dir;
    if (k_ <= 0) return;
    for (Shape shape : info.sweep.shapes)
      for (double d : info.sweep.apertures)
        for (int64_t run = 0; run < info.sweep.runs; ++run)
          if (fs::exists(path(shape, d, run))) chosen_[{shape, d}].insert(run);
  }
  void on_run(const FinishedRun& run) override {
    if (k_ <= 0 || run.result.outcome != Outcome::kClogged) return;
    const std::pair<Shape, double> group{run.key.shape, run.key.aperture};
    {
      std::lock_guard<std::mutex> lock(mutex_);
      std::set<int64_t>& runs = chosen_[group];
      if (runs.count(run.key.run)) return;  // drawn by an earlier session
      if (static_cast<int>(runs.size()) >= k_ && *runs.rbegin() < run.key.run) return;
      runs.insert(run.key.run);
      if (static_cast<int>(runs.size()) > k_) {
        const int64_t displaced = *runs.rbegin();
        runs.erase(displaced);
        std::remove(path(group.first, group.second, displaced).c_str());
      }
    }
    const Frame frame = replay_final_frame(run.config, run.packing, run.result.seed);
    const std::string file = path(group.first, group.second, run.key.run);
    write_image(look_.draw(frame, "--snapshot-size"), file, "--snapshots");
    std::lock_guard<std::mutex> lock(mutex_);
    if (!chosen_[group].count(run.key.run)) std::remove(file.c_str());  // displaced meanwhile
  }

 private:
  std::string path(Shape shape, double d, int64_t run) const {
    return (fs::path(dir_) / snapshot_file_name(shape, d, run)).string();
  }
  int k_ = 0;
  LookOptions look_;
  std::string dir_;
  std::mutex mutex_;
  std::map<std::pair<Shape, double>, std::set<int64_t>> chosen_;
};

}  // namespace

void add_snapshot_command(CLI::App& app) {
  auto o = std::make_shared<SnapshotOptions>();
  CLI::App* sub = app.add_subcommand(
      "snapshot",
      "Run one avalanche to its end and write a picture of the final state (clogged, with its "
      "arch in red, or discharged): a PNG drawn off-screen (no display needed) or an SVG.");
  sub->add_option("--out", o->out, "the picture to write (atomically): FILE.png or FILE.svg")
      ->type_name("FILE");
  sub->add_option("--png", o->png, "the PNG file to write (atomically); same as --out FILE.png")
      ->type_name("FILE");
  add_format_flag(*sub, o->format);
  add_look_flags(*sub, o->look, "");
  add_gl_flag(*sub);
  sub->add_option("--label", o->look.label, "text in the picture's top-left corner");
  sub->add_option("--run-index", o->run_index,
                  "use the seed a batch gives run R: derive_run_seed(--seed, --shape, R)")
      ->type_name("R")
      ->check(integer_in(0, INT64_MAX));
  add_from_flags(*sub, o->from);
  add_config_flags(*sub, o->config);
  sub->callback([o] { snapshot_command(*o); });
}

std::shared_ptr<BatchPlugin> make_snapshot_batch_plugin() {
  return std::make_shared<SnapshotBatchPlugin>();
}

}  // namespace clogbox::cli

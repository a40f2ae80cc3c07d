// `clogbox movie`: the discharge of one avalanche, from the opening to the clog, as a film drawn
// off-screen with the shared scene code. The avalanche is simulated first, keeping the frame of
// every film instant (time k * speed / fps after the opening); only when it has ended is the arch
// known, so it is highlighted from the last passage on (from then on nothing passes: it holds).
// Then the frames are drawn and piped to the encoder (movie_encoder.h), with a progress bar.
#include <cmath>
#include <cstdio>
#include <memory>
#include <optional>
#include <unordered_set>

#include "clogbox/batch.h"
#include "clogbox/number_format.h"
#include "clogbox/render/scene.h"
#include "cmd_snapshot.h"
#include "commands.h"
#include "gl_flag.h"
#include "movie_encoder.h"
#include "offscreen/offscreen_render.h"
#include "progress.h"
#include "replay_from.h"

namespace clogbox::cli {
namespace {

struct MovieOptions {
  ConfigOptions config;
  LookOptions look;
  FromOptions from;
  std::string out, format;
  int fps = 30;
  double speed = 1;
  int64_t run_index = -1;
  bool quiet = false;
};

struct Film {
  std::vector<Frame> frames;
  Replayed replayed;
  double duration = 0;  // simulated seconds from the opening to the end
};

// The frames at t_k = k * speed / fps; the last one is the final state, at the slot of the last
// instant before the end, so the film has ceil(duration * fps / speed) frames (at least 1).
Film simulate(const Config& config, uint64_t seed, int avalanche, int fps, double speed) {
  Film film;
  const double frame_dt = speed / fps;
  double elapsed = 0;
  film.replayed = replay_avalanche(config, seed, avalanche, [&](const Simulation& sim, double t) {
    elapsed = t;
    if (phase_is_final(sim.phase())) return;
    if (t + 1e-12 >= static_cast<double>(film.frames.size()) * frame_dt) {
      film.frames.push_back(sim.frame());
      film.frames.back().time = t;
    }
  });
  film.duration = elapsed;
  const size_t count =
      std::max<size_t>(1, static_cast<size_t>(std::ceil(elapsed / frame_dt - 1e-9)));
  if (film.frames.size() > count - 1) film.frames.resize(count - 1);
  film.frames.push_back(film.replayed.final_frame);
  film.frames.back().time = elapsed;
  return film;
}

std::string caption(const Config& config, const Frame& f, bool arch_holds, size_t arch_size) {
  char buf[160];
  std::snprintf(buf, sizeof buf, "%ss, D = %s d\nt = %.2f s, %d grain%s passed",
                shape_name(config.shape).c_str(), format_double(config.aperture).c_str(), f.time,
                f.passed, f.passed == 1 ? "" : "s");
  std::string text = buf;
  if (arch_holds) text += "\narch of " + std::to_string(arch_size) + " grains holds";
  return text;
}

void movie_command(MovieOptions o) {
  if (o.out.empty()) throw UsageError("--out: give the movie's file (FILE.mp4, FILE.gif or DIR)");
  if (!std::isfinite(o.speed) || o.speed <= 0)
    throw UsageError("--speed " + format_double(o.speed) + ": must be a positive number");
  const MovieFormat format = movie_format(o.format, o.out);
  // 1152 x 648 (16:9) at 2 x 2 supersampling is one tile of the off-screen buffer (2400 x 1800):
  // 1280 x 720 would need two passes per frame.
  if (o.look.size.empty())
    o.look.size = o.look.parsed_view() == render::View::kSilo ? "480x1440" : "1152x648";
  const ImageSize size = o.look.parsed_size("--size");
  if (format == MovieFormat::kMp4 && (size.width % 2 || size.height % 2))
    throw UsageError("--size " + o.look.size + ": H.264 in yuv420p needs an even width and height");
  std::optional<ReplayTarget> target;
  Config config;
  uint64_t seed = 0;
  if (!o.from.dir.empty()) {
    target = resolve_from(o.from, o.config);
    config = target->config;
    seed = target->seed;
  } else {
    config = resolve_config(o.config);
    seed = o.run_index >= 0 ? derive_run_seed(config.seed, config.shape, o.run_index) : config.seed;
  }
  check_movie_output(format, o.out);
  require_ffmpeg(format);  // before the simulation, so a missing ffmpeg costs nothing
  start_gl();

  if (!o.quiet) std::fprintf(stderr, "clogbox movie: simulating the avalanche\n");
  Film film = simulate(config, seed, target ? target->avalanche : 0, o.fps, o.speed);
  const RunResult& result = film.replayed.result;
  const std::unordered_set<int> arch(result.arch.grains.begin(), result.arch.grains.end());
  const bool clogged = result.outcome == Outcome::kClogged;

  // One camera for the whole film, framed on the final state (the aperture view keeps the arch
  // in view): a camera per frame would jump as the pile moves.
  const render::Camera camera = o.look.camera(film.frames.back(), size, o.look.style(size));
  MovieWriter writer(format, o.out, size.width, size.height, o.fps);
  Progress progress(0, static_cast<int64_t>(film.frames.size()), o.quiet, stderr, "clogbox movie",
                    "frames");
  for (Frame& f : film.frames) {
    // The arch is highlighted from the last passage on: from then on it holds.
    const bool holds = clogged && f.time + 1e-9 >= result.flow_time_s;
    if (holds) {  // the live arch, if any, is the final one now: drawn as the arch
      f.live_arch.clear();
      f.arch = result.arch.grains;
      for (GrainState& g : f.grains) g.in_arch = arch.count(g.id) > 0;
    }
    render::Style style = o.look.style(size);
    style.label = caption(config, f, holds, result.arch.grains.size());
    render::DrawList list;
    render::build_scene(f, camera, style, list);
    writer.add(offscreen::render_offscreen(list, size.width, size.height, o.look.supersample));
    f = Frame{};  // drawn: its memory is not needed any more
    progress.tick();
  }
  writer.finish();
  progress.finish();
  std::printf("%s: %d frames at %d fps (%s), %s simulated s at %s s per s of film; %s, s = %d%s\n",
              o.out.c_str(), writer.frames(), o.fps, movie_format_name(format),
              format_double(std::round(film.duration * 1000) / 1000).c_str(),
              format_double(o.speed).c_str(), outcome_name(result.outcome), result.s,
              clogged
                  ? (", arch of " + std::to_string(result.arch.grains.size()) + " grains").c_str()
                  : "");
  if (target && !report_replay(*target, result, stdout)) throw ExitStatus{1};
}

}  // namespace

void add_movie_command(CLI::App& app) {
  auto o = std::make_shared<MovieOptions>();
  CLI::App* sub = app.add_subcommand(
      "movie",
      "Film one avalanche from the opening to the clog (arch highlighted once it holds, a caption "
      "with shape, D, time and grains passed), drawn off-screen; H.264 MP4 through the ffmpeg "
      "program, a GIF, or PNG frames.");
  sub->add_option("--out", o->out,
                  "FILE.mp4 (H.264), FILE.gif, or a new directory of PNG frames; written under a "
                  "temporary name and renamed when complete")
      ->type_name("PATH");
  sub->add_option("--format", o->format, "mp4, gif or png-frames [default: from --out's name]")
      ->check(CLI::IsMember({"mp4", "gif", "png-frames"}));
  sub->add_option("--fps", o->fps, "frames per second of film")
      ->check(integer_in(1, 240))
      ->capture_default_str();
  sub->add_option("--speed", o->speed, "simulated seconds per second of film")
      ->check(real_in(1e-3, 1e3))
      ->capture_default_str();
  sub->add_option("--run-index", o->run_index,
                  "use the seed a batch gives run R: derive_run_seed(--seed, --shape, R)")
      ->type_name("R")
      ->check(integer_in(0, INT64_MAX));
  sub->add_flag("--quiet", o->quiet, "no progress on stderr");
  o->look.supersample = 2;  // a film is watched moving: 2 x 2 is smooth, and quicker than 3 x 3
  add_look_flags(*sub, o->look, "", "1152x648 for the aperture view, 480x1440 for the silo");
  add_from_flags(*sub, o->from);
  add_gl_flag(*sub);
  add_config_flags(*sub, o->config);
  sub->callback([o] { movie_command(*o); });
}

}  // namespace clogbox::cli

#include "options.h"

#include <CLI/CLI.hpp>
#include <cmath>
#include <map>
#include <utility>

#include "clogbox/config_io.h"
#include "clogbox/flags/config_flags.h"
#include "replay_table.h"

namespace clogbox::viewer {

namespace {

using flags::integer_in;
using flags::real_in;

const std::map<std::string, ShotWhen> kShotWhen = {{"settling", ShotWhen::kSettling},
                                                   {"settled", ShotWhen::kSettled},
                                                   {"tapping", ShotWhen::kTapping},
                                                   {"discharging", ShotWhen::kDischarging},
                                                   {"end", ShotWhen::kEnd}};

ParseResult usage_error(const std::string& message) {
  return {true, 2, "clogbox-viewer: error: " + escape_control(message)};  // one line
}

ParseResult parse_options_or_throw(int argc, const char* const* argv, ViewerOptions& options);

// --replay DIR [--shape S --aperture D --run K --avalanche A]: the configuration is the
// directory's, so only --shape and --aperture may join it (they choose the run).
ParseResult resolve_replay_options(
    ReplayRequest request, const std::string& config_file,
    const std::vector<std::pair<std::string, std::string>>& overrides, ViewerOptions& options) {
  if (!config_file.empty())
    return usage_error("--config: with --replay the configuration is " + request.dir +
                       "/batch.json's; leave it out");
  for (const auto& [name, text] : overrides) {
    if (auto error = check_config_text(name, text)) return usage_error("--" + name + ": " + *error);
    if (name == "shape")
      request.shape = parse_shape(text);
    else if (name == "aperture")
      request.aperture = std::stod(text);
    else
      return usage_error("--" + name + ": with --replay the configuration is " + request.dir +
                         "/batch.json's; only --shape and --aperture choose the run");
  }
  try {
    const ReplayChoice choice = resolve_replay(request);
    options.replay = choice.directory;
    options.replay_record = choice.record;
    options.config =
        replay_target(*choice.directory, choice.directory->records[choice.record]).config;
  } catch (const ReplayError& e) {
    return usage_error(e.what());
  }
  return {};
}

}  // namespace

ParseResult parse_options(int argc, const char* const* argv, ViewerOptions& options) {
  // Nothing the command line holds may end the program with an exception: a value CLI11 or the
  // JSON reader trips over is still one line and exit code 2.
  try {
    return parse_options_or_throw(argc, argv, options);
  } catch (const std::exception& e) {
    return usage_error(e.what());
  }
}

namespace {

// How the window starts, what it saves and when it exits (the automated checks).
void add_session_flags(CLI::App& app, ViewerOptions& options, std::string& shot_when,
                       std::string& colour) {
  app.add_flag("--auto-open", options.auto_open, "open the aperture as soon as the silo settles");
  app.add_flag("--auto", options.auto_mode,
               "start in Auto: refill, settle, open, clog, record, repeat");
  app.add_flag("--advanced", options.advanced_open,
               "start with the advanced settings (time step, solver, the modelling knobs) open");
  app.add_option("--screenshot", options.screenshot, "save the whole window as PNG")
      ->type_name("FILE");
  app.add_option("--save-view", options.save_view,
                 "with --screenshot: also save the silo view alone, as the S key does")
      ->type_name("FILE");
  app.add_option("--screenshot-when", shot_when,
                 "settling, settled, tapping (tap protocol), discharging or end")
      ->check(CLI::IsMember({"settling", "settled", "tapping", "discharging", "end"}));
  app.add_option(
         "--screenshot-runs", options.screenshot_runs,
         "--screenshot-when end and --exit-after-clog wait for this many recorded runs (Auto)")
      ->check(integer_in(1, 1000000));
  app.add_flag("--exit-after-clog", options.exit_after_clog,
               "exit once the run has a verdict (after --screenshot); 0 if it clogged");
  app.add_flag("--exit-after-screenshot", options.exit_after_screenshot,
               "exit 0 once --screenshot is saved");
  app.add_flag("--zoom-aperture", options.zoom_aperture, "start with the camera on the aperture");
  app.add_option("--colour,--color", colour, "grain colouring: arch, speed or contacts")
      ->check(CLI::IsMember({"arch", "speed", "contacts"}));
  app.add_option("--window-width", options.window_width, "window width, screen pixels")
      ->check(integer_in(200, 10000));
  app.add_option("--window-height", options.window_height, "window height, screen pixels")
      ->check(integer_in(200, 10000));
  app.add_option("--timeout", options.timeout,
                 "give up (exit 1) after this many wall-clock seconds; 0 = never")
      ->check(real_in(0, HUGE_VAL));
  app.add_flag("--profile", options.profile,
               "print UI frame rate, drawing and simulation timings once a second");
  app.add_flag("--paused", options.start_paused, "start paused (the fill is placed, not stepped)");
}

void add_replay_flags(CLI::App& app, ReplayRequest& replay, ViewerOptions& options) {
  app.add_option("--replay", replay.dir,
                 "open a batch or reproduce directory (batch.json, runs.csv): its runs in a table, "
                 "the chosen one replayed from its seed and checked against its journal line")
      ->type_name("DIR")
      ->group("Replay");
  app.add_option("--run", replay.run, "with --replay: the run index K to replay first")
      ->type_name("K")
      ->check(integer_in(0, INT64_MAX))
      ->group("Replay");
  app.add_option("--avalanche", replay.avalanche,
                 "with --replay, under --protocol unclog: the avalanche of the run's fill")
      ->type_name("A")
      ->check(integer_in(0, 1000000))
      ->group("Replay");
  app.add_flag("--exit-after-replay", options.exit_after_replay,
               "print the replay's verdict as one line and exit: 0 if exact, 1 if not")
      ->group("Replay");
}

ParseResult parse_options_or_throw(int argc, const char* const* argv, ViewerOptions& options) {
  CLI::App app{"clogbox-viewer: watch grains clog a 2D silo (Box2D), one avalanche at a time"};
  app.set_version_flag("--version", CLOGBOX_VERSION);
  // As in clogbox: a flag given twice takes its last value.
  app.option_defaults()->multi_option_policy(CLI::MultiOptionPolicy::TakeLast);

  // The configuration flags are clogbox's own (clogbox_flags): the engine's field table, so they
  // match clogbox's flags and config-file keys, with the same parsing and error wording.
  flags::ConfigOptions config_options;
  flags::add_config_flags(app, config_options);
  const std::string& config_file = config_options.config_file;
  const auto& overrides = config_options.overrides;

  std::string shot_when = "end";
  std::string colour = options.colour;
  add_session_flags(app, options, shot_when, colour);
  ReplayRequest replay;
  add_replay_flags(app, replay, options);

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp&) {
    return {true, 0, app.help()};
  } catch (const CLI::CallForVersion&) {
    return {true, 0, std::string("clogbox-viewer ") + CLOGBOX_VERSION};
  } catch (const CLI::ParseError& e) {
    return usage_error(e.what());
  }
  options.screenshot_when = kShotWhen.at(shot_when);
  options.colour = colour;
  // Checked now, as clogbox checks its output paths: a typo is not found after the whole run.
  for (const auto& [flag, path] :
       {std::pair<const char*, const std::string&>{"--screenshot", options.screenshot},
        {"--save-view", options.save_view}})
    if (!path.empty())
      if (auto error = check_output_file(path)) return usage_error(flag + (" " + *error));

  if (!replay.dir.empty()) return resolve_replay_options(replay, config_file, overrides, options);
  if (options.exit_after_replay || replay.run >= 0 || replay.avalanche > 0)
    return usage_error("--run, --avalanche and --exit-after-replay need --replay DIR");

  try {
    const flags::ResolvedConfig resolved = flags::resolve_config_options(config_options);
    if (!resolved.error.empty())
      return usage_error(resolved.error);  // one line, as clogbox says it
    options.config = resolved.config;
  } catch (const ConfigFileError& e) {
    return usage_error(e.what());
  }
  if (options.exit_after_clog && !options.auto_mode) options.auto_open = true;
  return {};
}

}  // namespace

}  // namespace clogbox::viewer

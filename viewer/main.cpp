// clogbox-viewer: a GLFW window with Dear ImGui panels around the silo. The simulation steps on
// its own thread (SimRunner); each UI frame draws the latest Frame snapshot with the render
// library, exactly as the headless snapshots are drawn.
#include <GLFW/glfw3.h>
#include <imgui.h>

#include <chrono>
#include <cstdio>
#include <iostream>
#include <thread>

#include "app.h"
#include "clogbox/config_io.h"
#include "clogbox/render/render.h"
#include "clogbox/render/scene.h"
#include "gl_callback.h"
#include "layout.h"
#include "options.h"
#include "panels.h"
#include "window.h"

using namespace clogbox;
using namespace clogbox::viewer;
using Clock = std::chrono::steady_clock;

namespace {

// Grants the simulation thread this frame's steps, according to the speed setting.
void pace_simulation(App& app, const Snapshot& snap, double frame_seconds) {
  if (!app.running) return;
  switch (app.speed_mode) {
    case SpeedMode::kMax:
      app.runner.set_unlimited(true);
      return;
    case SpeedMode::kStepsPerFrame:
      app.runner.set_unlimited(false);
      app.runner.grant(app.steps_per_frame, 2 * app.steps_per_frame);
      return;
    case SpeedMode::kRealTime: {
      app.runner.set_unlimited(false);
      app.step_debt += app.real_time_factor * frame_seconds / snap.running.dt();
      const auto steps = static_cast<int64_t>(app.step_debt);
      app.step_debt -= static_cast<double>(steps);
      // Never more than two frames' worth outstanding: a slow simulation falls behind real time
      // rather than queueing work the user would wait for after pressing Pause.
      app.runner.grant(steps, std::max<int64_t>(2, 2 * steps));
      return;
    }
  }
}

void handle_keys(App& app, const Snapshot& snap) {
  if (ImGui::GetIO().WantTextInput) return;  // typing a value is not a command
  if (ImGui::IsKeyPressed(GLFW_KEY_SPACE, false)) app.toggle_run();
  if (ImGui::IsKeyPressed(GLFW_KEY_O, false)) app.open_aperture();
  if (ImGui::IsKeyPressed(GLFW_KEY_P, false) && snap.status.can_perturb) app.perturb();
  if (ImGui::IsKeyPressed(GLFW_KEY_N, false)) app.new_fill();
  if (ImGui::IsKeyPressed(GLFW_KEY_S, false) && snap.has_frame) app.save_view_requested = true;
  if (ImGui::IsKeyPressed(GLFW_KEY_A, false)) app.toggle_auto(snap.status.auto_mode);
  if (ImGui::IsKeyPressed(GLFW_KEY_R, false)) app.view.show_silo();
  // --replay: the next / previous run of the table.
  if (ImGui::IsKeyPressed(GLFW_KEY_RIGHT_BRACKET, false) ||
      ImGui::IsKeyPressed(GLFW_KEY_PAGE_DOWN, false))
    app.replay_next(+1);
  if (ImGui::IsKeyPressed(GLFW_KEY_LEFT_BRACKET, false) ||
      ImGui::IsKeyPressed(GLFW_KEY_PAGE_UP, false))
    app.replay_next(-1);
}

// Wheel zoom and drag pan over the silo view (framebuffer pixels).
void handle_mouse(App& app, const Rect& scene, float fb_scale, bool& dragging) {
  const ImGuiIO& io = ImGui::GetIO();
  const ImVec2 m = io.MousePos;
  const bool inside = m.x >= scene.x && m.x < scene.x + scene.w && m.y >= scene.y &&
                      m.y < scene.y + scene.h && !io.WantCaptureMouse;
  if (inside && io.MouseWheel != 0)
    app.view.zoom(render::Point{m.x * fb_scale, m.y * fb_scale}, io.MouseWheel);
  if (ImGui::IsMouseClicked(ImGuiMouseButton_Left)) dragging = inside;
  if (!ImGui::IsMouseDown(ImGuiMouseButton_Left)) dragging = false;
  if (dragging && (io.MouseDelta.x != 0 || io.MouseDelta.y != 0))
    app.view.pan(io.MouseDelta.x * fb_scale, io.MouseDelta.y * fb_scale);
}

bool shot_due(const ViewerOptions& o, const Snapshot& snap) {
  const Status& s = snap.status;
  if (!snap.has_frame || snap.filling) return false;
  switch (o.screenshot_when) {
    case ShotWhen::kSettling:
      return s.phase == Phase::kSettling && s.time >= 0.25;
    case ShotWhen::kSettled:
      return s.phase == Phase::kSettled;
    case ShotWhen::kTapping: {
      // Near the top of the half-sine, where the box is displaced the most.
      const Config& c = snap.running;
      const double k = c.tap_duration / 3.14159265358979;
      const double amplitude = c.tap_intensity * c.gravity_units() * k * k;
      return s.phase == Phase::kTapping && snap.frame.base_offset >= 0.5 * amplitude;
    }
    case ShotWhen::kDischarging:
      return s.phase == Phase::kDischarging && s.passed >= 3;
    case ShotWhen::kEnd:
      return phase_is_final(s.phase) && snap.total_runs >= o.screenshot_runs;
  }
  return false;
}

void begin_panel(const char* name, const Rect& r) {
  ImGui::SetNextWindowPos(ImVec2(r.x, r.y));
  ImGui::SetNextWindowSize(ImVec2(r.w, r.h));
  ImGui::Begin(name, nullptr,
               ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse |
                   ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoBringToFrontOnFocus);
}

std::string view_file_name(const Snapshot& snap) {
  char name[160];
  std::snprintf(name, sizeof name, "clogbox-%s-D%g-run%lld-%s.png",
                shape_name(snap.running.shape).c_str(), snap.running.aperture,
                static_cast<long long>(snap.status.run_index), phase_name(snap.status.phase));
  return name;
}

// --profile: where a UI frame's time goes, averaged over about a second.
struct Profile {
  int frames = 0;
  double scene = 0, draw = 0, ui = 0, busy = 0, swap = 0;
  Clock::time_point since = Clock::now();
  static double ms(Clock::time_point a, Clock::time_point b) {
    return std::chrono::duration<double, std::milli>(b - a).count();
  }
  void report(const Snapshot& snap) {
    const double elapsed = std::chrono::duration<double>(Clock::now() - since).count();
    if (elapsed < 1) return;
    std::printf(
        "profile: %.1f fps; per frame: scene %.2f ms, silo GL %.2f ms, ImGui %.2f ms, swap %.2f "
        "ms, "
        "busy %.2f ms; simulation %.0f steps/s, publish %.2f ms, %zu grains, %s\n",
        frames / elapsed, scene / frames, draw / frames, ui / frames, swap / frames, busy / frames,
        snap.steps_per_second, 1000 * snap.publish_seconds, snap.frame.grains.size(),
        snap.status.phase_text.c_str());
    std::fflush(stdout);
    *this = Profile{};
  }
};

// Saves the view alone, as the S key does: render_frame_to_image draws through the window's
// framebuffer (it is redrawn afterwards), supersampled like the headless snapshots.
void save_view_png(App& app, const Snapshot& snap, const render::Camera& camera,
                   const render::Style& style, const Window& window, render::GlRenderer& renderer) {
  app.save_view_requested = false;
  render::Camera image_camera = camera;
  image_camera.viewport = {0, 0, camera.viewport.width, camera.viewport.height};
  render::RenderOptions ro;
  ro.drawable_width = window.framebuffer_width();
  ro.drawable_height = window.framebuffer_height();
  ro.background = style.background;
  const std::string path = app.save_view_path.empty() ? view_file_name(snap) : app.save_view_path;
  app.save_view_path.clear();
  try {
    const render::Image image = render::render_frame_to_image(
        snap.frame, image_camera, style, static_cast<int>(camera.viewport.width),
        static_cast<int>(camera.viewport.height), renderer, ro);
    render::write_png(image, path);
    app.ui_message = "saved " + path;
  } catch (const std::exception& e) {
    app.ui_message = std::string("Save PNG failed: ") + e.what();
  }
}

void draw_panels(App& app, const Snapshot& snap, const Layout& layout, GlCallbacks& gl,
                 const Window& window) {
  begin_panel("silo: controls and parameters", layout.left);
  if (app.replay_table && ImGui::CollapsingHeader("replay", ImGuiTreeNodeFlags_DefaultOpen))
    draw_replay_panel(app);
  draw_controls_panel(app, snap);
  if (ImGui::CollapsingHeader("parameters", ImGuiTreeNodeFlags_DefaultOpen))
    draw_params_panel(app, snap);
  ImGui::End();
  begin_panel("status and statistics", layout.right);
  draw_status_panel(app, snap, gl, window.ui_scale());
  ImGui::End();
}

// The silo, through the same scene builder and GL backend as the headless snapshots.
render::DrawList build_silo_scene(App& app, const Snapshot& snap, const Layout& layout,
                                  const Window& window, render::GlRenderer& renderer) {
  const float fbs = window.framebuffer_scale();
  render::Style style = app.style;
  // Read only while tapping, a phase no other protocol enters.
  style.taps_planned = snap.running.taps;
  const float px = std::max(window.content_scale(), fbs);  // HiDPI: annotations stay readable
  style.font_px *= px;
  style.annotation_px *= px;
  style.outline_px *= px;
  const render::Viewport viewport{layout.scene.x * fbs, layout.scene.y * fbs, layout.scene.w * fbs,
                                  layout.scene.h * fbs};
  render::DrawList scene;
  if (!snap.has_frame) return scene;
  const render::Camera& camera = app.view.update(snap.frame, viewport, style);
  if (app.save_view_requested) save_view_png(app, snap, camera, style, window, renderer);
  render::build_scene(snap.frame, camera, style, scene);
  return scene;
}

// The command line's automated checks (--screenshot, --exit-after-*, --timeout): the exit code
// once one has decided, else -1.
struct AutomatedChecks {
  const ViewerOptions& options;
  Clock::time_point start = Clock::now();
  bool shot_taken = false, exit_after_shot = false;

  int after_frame(int64_t frame_index, App& app, const Snapshot& snap, Window& window) {
    // The whole window (panels included), once the moment has come.
    if (!options.screenshot.empty() && !shot_taken && frame_index >= 2 && shot_due(options, snap)) {
      render::write_png(window.read_back_buffer(), options.screenshot);
      shot_taken = true;
      std::cout << "screenshot: " << options.screenshot << " (" << snap.status.phase_text << ")\n";
      // --save-view: the S key's picture of the same moment, saved on the next frame.
      if (!options.save_view.empty()) {
        app.save_view_requested = true;
        app.save_view_path = options.save_view;
      }
      exit_after_shot = options.exit_after_screenshot;
    }
    const bool view_pending = app.save_view_requested;
    const bool shot_done = options.screenshot.empty() || shot_taken;
    int exit_code = -1;
    if (exit_after_shot && !view_pending) exit_code = 0;
    if (options.exit_after_clog && !view_pending && phase_is_final(snap.status.phase) &&
        snap.total_runs >= options.screenshot_runs && shot_done) {
      std::cout << "verdict: " << snap.status.verdict << '\n';
      exit_code = snap.status.phase == Phase::kClogged ? 0 : 1;
    }
    if (options.exit_after_replay && !view_pending && snap.status.replay_exact >= 0 && shot_done) {
      std::cout << snap.status.replay_text << '\n';
      exit_code = snap.status.replay_exact ? 0 : 1;
    }
    if (options.timeout > 0 &&
        std::chrono::duration<double>(Clock::now() - start).count() > options.timeout) {
      std::cerr << "clogbox-viewer: --timeout " << options.timeout << " s reached while "
                << snap.status.phase_text << '\n';
      if (!options.screenshot.empty() && !shot_taken)
        render::write_png(window.read_back_buffer(), options.screenshot);
      exit_code = 1;
    }
    return exit_code;
  }
};

void start_app(App& app, const ViewerOptions& options) {
  app.style.color = render::parse_color_mode(options.colour).value_or(render::ColorMode::kPlain);
  if (options.zoom_aperture) app.view.show_aperture();
  app.runner.set_auto_hold(app.auto_hold);
  app.set_open_when_settled(options.auto_open);
  if (options.replay)
    app.replay(options.replay_record);
  else if (options.auto_mode)
    app.toggle_auto(false);
  else
    app.new_fill();
  if (options.start_paused) app.toggle_run();
}

int run(const ViewerOptions& options) {
  Window window(options.window_width, options.window_height, "clogbox-viewer");
  render::GlRenderer renderer;
  GlCallbacks gl(renderer);
  App app(options);
  start_app(app, options);

  AutomatedChecks checks{options};
  auto last_frame = checks.start;
  bool dragging = false;
  Profile profile;
  int exit_code = -1;
  for (int64_t frame_index = 0; !window.should_close() && exit_code < 0; ++frame_index) {
    const auto frame_start = Clock::now();
    const double frame_seconds = std::chrono::duration<double>(frame_start - last_frame).count();
    last_frame = frame_start;

    window.begin_frame();
    const std::shared_ptr<const Snapshot> snap = app.runner.latest();
    pace_simulation(app, *snap, std::min(frame_seconds, 0.1));
    handle_keys(app, *snap);

    const float fbs = window.framebuffer_scale();
    const ImVec2 display = ImGui::GetIO().DisplaySize;
    const Layout layout = layout_window(display.x, display.y, window.ui_scale());
    handle_mouse(app, layout.scene, fbs, dragging);
    gl.begin_frame(window.framebuffer_width(), window.framebuffer_height(), fbs);
    draw_panels(app, *snap, layout, gl, window);

    const auto t_scene = Clock::now();
    const render::DrawList scene = build_silo_scene(app, *snap, layout, window, renderer);
    const auto t_draw = Clock::now();
    window.clear(0.12f, 0.12f, 0.13f);
    render::GlTarget target;
    target.framebuffer_width = window.framebuffer_width();
    target.framebuffer_height = window.framebuffer_height();
    target.clear = false;
    renderer.draw(scene, target);
    const auto t_ui = Clock::now();
    window.render_ui();
    if (options.profile) {
      const auto t_end = Clock::now();
      ++profile.frames;
      profile.scene += Profile::ms(t_scene, t_draw);
      profile.draw += Profile::ms(t_draw, t_ui);
      profile.ui += Profile::ms(t_ui, t_end);
    }
    exit_code = checks.after_frame(frame_index, app, *snap, window);
    const auto t_swap = Clock::now();
    window.swap();
    if (options.profile) {
      const auto t_end = Clock::now();
      profile.swap += Profile::ms(t_swap, t_end);
      profile.busy += Profile::ms(frame_start, t_end);
      profile.report(*snap);
    }
    // Xvfb and some drivers ignore the swap interval: cap the loop at ~60 fps so the UI does not
    // take the core the simulation thread needs.
    const auto next = frame_start + std::chrono::microseconds(16667);
    if (Clock::now() < next) std::this_thread::sleep_until(next);
  }
  renderer.release();
  return exit_code < 0 ? 0 : exit_code;
}

}  // namespace

int main(int argc, char** argv) {
  ViewerOptions options;
  const ParseResult parsed = parse_options(argc, argv, options);
  if (parsed.exit) {
    (parsed.code == 0 ? std::cout : std::cerr) << parsed.message << '\n';
    return parsed.code;
  }
  try {
    return run(options);
  } catch (const std::exception& e) {
    // One line whatever the cause says (a GLFW or driver message may hold newlines).
    std::cerr << "clogbox-viewer: failed: " << escape_control(e.what()) << '\n';
    return 1;
  } catch (...) {  // the last guard: nothing ends the viewer with an uncaught exception
    std::cerr << "clogbox-viewer: failed: an unexpected error\n";
    return 1;
  }
}

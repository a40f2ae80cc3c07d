// The ImGui panels. Each draws into the current ImGui window and turns clicks into App commands;
// none of them touches the simulation directly (it lives on the SimRunner's thread).
#pragma once

#include <imgui.h>

#include "app.h"
#include "gl_callback.h"
#include "sim_runner.h"

namespace clogbox::viewer {

// New fill, Open, Run/Pause, Step, Reset, Auto, speed, view and colouring, Save PNG.
void draw_controls_panel(App& app, const Snapshot& snap);
// Every parameter, validated as it is typed; invalid values in red with the reason.
void draw_params_panel(App& app, const Snapshot& snap);
// Phase, clock, flow and verdict; then the avalanches recorded at this (shape, D) with the
// shared plots of n_s and J_N.
// `ui_scale`: the window's UI scale (HiDPI), for the plots' text.
void draw_status_panel(App& app, const Snapshot& snap, GlCallbacks& gl, float ui_scale);

// --replay: the directory's runs (sortable by a header click, filtered by words); a row replays.
void draw_replay_panel(App& app);

// The red of invalid values and of the arch (the snapshots' arch colour).
ImVec4 error_colour();
ImVec4 arch_colour(const App& app);

}  // namespace clogbox::viewer

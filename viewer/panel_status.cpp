#include <imgui.h>

#include <algorithm>
#include <string>

#include "clogbox/protocol.h"
#include "clogbox/render/plot.h"
#include "panels.h"
#include "stats_plots.h"

namespace clogbox::viewer {

ImVec4 arch_colour(const App& app) {
  const auto& a = app.style.arch;
  return ImVec4(a.r, a.g, a.b, a.a);
}

namespace {

// Reserves a w x h rectangle in the window and queues `plot` into it (shared plot layout).
// Laid out at the nominal (unscaled) size and magnified by `ui`, so its text grows with HiDPI
// like the panels' own.
void plot_here(GlCallbacks& gl, const render::Plot& plot, float w, float h, float ui) {
  const ImVec2 p = ImGui::GetCursorScreenPos();
  ImGui::Dummy(ImVec2(w, h));
  if (!ImGui::IsItemVisible()) return;
  const render::PixelRect area{p.x / ui, p.y / ui, (p.x + w) / ui, (p.y + h) / ui};
  render::DrawList list;
  render::layout_plot_into(
      plot, area, render::default_plot_style(static_cast<int>(w / ui), static_cast<int>(h / ui)),
      list);
  gl.add(ImGui::GetWindowDrawList(), std::move(list), ui);
}

// What the protocol says it is doing, in its own words; the line about the grains the next
// perturbation removes in their colour, with the key that does it.
void protocol_lines(const App& app, const Status& s) {
  if (!s.has_silo) return;
  ImGui::PushTextWrapPos(0);
  for (const ProtocolNote& note : s.protocol_notes) {
    if (!note.line_of_sight) {
      ImGui::TextUnformatted(note.text.c_str());
      continue;
    }
    const auto& c = app.style.line_of_sight;
    const std::string how =
        s.can_perturb ? (s.auto_mode ? ": P perturbs (Auto does after the hold)" : ": P perturbs")
                      : "";
    ImGui::TextColored(ImVec4(c.r, c.g, c.b, c.a), "%s%s", note.text.c_str(), how.c_str());
  }
  ImGui::PopTextWrapPos();
}

void status_section(App& app, const Snapshot& snap) {
  const Status& s = snap.status;
  const char* label = snap.filling ? "filling" : s.phase_text.c_str();
  ImGui::Text("phase: %s%s", label, s.auto_mode ? "   [Auto]" : "");
  if (s.has_silo) {
    ImGui::Text("run #%lld, seed %llu", static_cast<long long>(s.run_index),
                static_cast<unsigned long long>(s.seed));
    const bool opened = s.phase == Phase::kDischarging || s.phase == Phase::kClogged ||
                        s.phase == Phase::kDischarged || s.phase == Phase::kTimedOut;
    ImGui::TextWrapped("simulated time: %.3f s %s (step %lld)", s.time,
                       !opened           ? "since the fill"
                       : s.avalanche > 0 ? "since the perturbation"
                                         : "since opening",
                       static_cast<long long>(s.step_count));
    ImGui::Text("grains passed: %d of %d (%d in the silo)", s.passed, s.total, s.in_silo);
    if (opened) {
      const float frac =
          s.clog_timeout > 0
              ? std::clamp(static_cast<float>(s.since_last_pass / s.clog_timeout), 0.0f, 1.0f)
              : 0;
      char overlay[64];
      std::snprintf(overlay, sizeof overlay, "%.2f / %.2f s", s.since_last_pass, s.clog_timeout);
      ImGui::TextUnformatted("since the last grain:");
      ImGui::SameLine();
      ImGui::ProgressBar(frac, ImVec2(-1, 0), overlay);
      ImGui::TextWrapped("flow rate: %.1f grains/s (last %.0f s: %.1f)", s.flow_rate,
                         Session::kFlowWindow, s.recent_flow_rate);
      ImGui::TextWrapped("%s", s.transient_text.c_str());
    }
  }
  protocol_lines(app, s);
  if (!s.replay_run.empty()) {
    ImGui::PushTextWrapPos(0);
    if (s.replay_exact < 0)
      ImGui::Text("replaying %s (journal: s = %d)", s.replay_run.c_str(),
                  app.replay_record && app.replay_table
                      ? app.replay_table->directory().records[*app.replay_record].s
                      : 0);
    else
      ImGui::TextColored(
          s.replay_exact ? ImVec4(kReplayExactColor.r, kReplayExactColor.g, kReplayExactColor.b, 1)
                         : error_colour(),
          "%s", s.replay_text.c_str());
    ImGui::PopTextWrapPos();
  }
  if (!s.verdict.empty()) {
    ImGui::PushTextWrapPos(0);
    ImGui::TextColored(arch_colour(app), "%s", s.verdict.c_str());
    ImGui::PopTextWrapPos();
  } else if (!s.last_verdict.empty()) {
    ImGui::TextDisabled("last: %s", s.last_verdict.c_str());
  }
  const std::string& msg = !app.ui_message.empty() ? app.ui_message : snap.message;
  if (!msg.empty()) {
    ImGui::PushTextWrapPos(0);
    ImGui::TextColored(ImVec4(1.0f, 0.7f, 0.3f, 1), "%s", msg.c_str());
    ImGui::PopTextWrapPos();
  }
}

void stats_section(const Snapshot& snap, GlCallbacks& gl, float ui) {
  const GroupStats* g = snap.stats.get();
  const Config& c = snap.running;
  if (!g) {
    ImGui::TextDisabled("no avalanche recorded yet at %s, D = %g", shape_name(c.shape).c_str(),
                        c.aperture);
    ImGui::TextDisabled("Auto records one after another; finished runs opened after settling");
    ImGui::TextDisabled("count too.");
    return;
  }
  ImGui::TextWrapped("%s: %lld runs, %lld clogs, %lld censored, %lld unsettled", g->label.c_str(),
                     static_cast<long long>(g->runs), static_cast<long long>(g->clogs),
                     static_cast<long long>(g->censored), static_cast<long long>(g->unsettled));
  ImGui::TextWrapped("mean s = %.1f, mean arch = %.2f grains, latest s = %d", g->mean_s,
                     g->mean_arch, g->last_s);
  if (protocol_info(c.protocol).avalanche_sequence)
    ImGui::TextWrapped(
        "%s: the first avalanche of each fill (%lld so far) starts from a fresh packing, "
        "not a perturbed clog; left out of n_s and J_N, as the batch statistics do",
        protocol_name(c.protocol).c_str(), static_cast<long long>(g->dropped_first_of_fill));
  if (g->samples.empty()) return;
  const float w = ImGui::GetContentRegionAvail().x;
  const float h = std::max(120.0f, std::min(w * 0.72f, (ImGui::GetContentRegionAvail().y - 8) / 2));
  plot_here(gl, histogram_plot(*g), w, h, ui);
  plot_here(gl, jamming_plot(*g), w, h, ui);
}

}  // namespace

void draw_status_panel(App& app, const Snapshot& snap, GlCallbacks& gl, float ui_scale) {
  if (ImGui::CollapsingHeader("status", ImGuiTreeNodeFlags_DefaultOpen)) status_section(app, snap);
  if (ImGui::CollapsingHeader("avalanches at this (shape, D)", ImGuiTreeNodeFlags_DefaultOpen))
    stats_section(snap, gl, ui_scale);
}

}  // namespace clogbox::viewer

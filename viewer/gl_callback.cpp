#include "gl_callback.h"

#include <imgui.h>

namespace clogbox::viewer {

void GlCallbacks::begin_frame(int fb_w, int fb_h, float fb_scale) {
  items_.clear();
  target_.framebuffer_width = fb_w;
  target_.framebuffer_height = fb_h;
  target_.scale = fb_scale;  // draw-list units are ImGui units; the framebuffer may be denser
  target_.clear = false;
}

void GlCallbacks::add(ImDrawList* target, render::DrawList list, float ui_scale) {
  items_.push_back({this, std::move(list), ui_scale});
  target->AddCallback(&GlCallbacks::run, &items_.back());
  // The GL backend restores the state it changes, but ImGui's own state is cheap to set again.
  target->AddCallback(ImDrawCallback_ResetRenderState, nullptr);
}

void GlCallbacks::run(const ImDrawList*, const ImDrawCmd* cmd) {
  const auto* item = static_cast<const Item*>(cmd->UserCallbackData);
  render::GlTarget target = item->owner->target_;
  target.scale *= item->ui_scale;
  item->owner->renderer_.draw(item->list, target);
}

}  // namespace clogbox::viewer

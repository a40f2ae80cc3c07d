// --replay: the directory's runs as a sortable, filterable table; a click replays one.
#include <imgui.h>

#include <cstdio>

#include "panels.h"

namespace clogbox::viewer {

namespace {

void apply_sort(ReplayTable& table) {
  ImGuiTableSortSpecs* specs = ImGui::TableGetSortSpecs();
  if (!specs || !specs->SpecsDirty || specs->SpecsCount == 0) return;
  const ImGuiTableColumnSortSpecs& spec = specs->Specs[0];
  table.sort_by(static_cast<ReplayColumn>(spec.ColumnIndex),
                spec.SortDirection != ImGuiSortDirection_Descending);
  specs->SpecsDirty = false;
}

}  // namespace

void draw_replay_panel(App& app) {
  ReplayTable& table = *app.replay_table;
  ImGui::TextWrapped("%s: %zu runs; [ and ] (or Page Up / Down) go to the previous / next row",
                     table.directory().dir.c_str(), table.directory().records.size());
  char filter[128];
  std::snprintf(filter, sizeof filter, "%s", table.filter().c_str());
  ImGui::SetNextItemWidth(-1);
  if (ImGui::InputTextWithHint("##filter", "filter: words such as square clogged", filter,
                               sizeof filter))
    table.set_filter(filter);
  const ImGuiTableFlags flags = ImGuiTableFlags_Sortable | ImGuiTableFlags_RowBg |
                                ImGuiTableFlags_ScrollY | ImGuiTableFlags_BordersInnerV |
                                ImGuiTableFlags_SizingStretchProp;
  const float height = ImGui::GetTextLineHeightWithSpacing() * 8;
  if (!ImGui::BeginTable("runs", kReplayColumns, flags, ImVec2(0, height))) return;
  ImGui::TableSetupScrollFreeze(0, 1);
  for (int c = 0; c < kReplayColumns; ++c)
    ImGui::TableSetupColumn(replay_column_name(static_cast<ReplayColumn>(c)),
                            c == 0 ? ImGuiTableColumnFlags_DefaultSort : 0);
  ImGui::TableHeadersRow();
  apply_sort(table);
  std::optional<size_t> clicked;
  for (size_t record : table.rows()) {
    ImGui::TableNextRow();
    for (int c = 0; c < kReplayColumns; ++c) {
      ImGui::TableSetColumnIndex(c);
      const std::string text = table.cell(record, static_cast<ReplayColumn>(c));
      if (c == 0) {
        ImGui::PushID(static_cast<int>(record));
        if (ImGui::Selectable(text.c_str(), app.replay_record == record,
                              ImGuiSelectableFlags_SpanAllColumns))
          clicked = record;
        if (app.replay_record == record && app.scroll_to_replay) {
          ImGui::SetScrollHereY();
          app.scroll_to_replay = false;
        }
        ImGui::PopID();
      } else {
        ImGui::TextUnformatted(text.c_str());
      }
    }
  }
  ImGui::EndTable();
  if (clicked) app.replay(*clicked);
}

}  // namespace clogbox::viewer

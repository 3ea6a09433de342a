// The two bars: the status line along the bottom (Editor::status(), the
// play state and the scene time) and, while a file changed on disk waits to
// be taken in, the reload bar in the main menu bar.

#include <algorithm>
#include <cstdio>
#include <string>

#include <imgui.h>

#include "file_dialogs.hpp"
#include "layout.hpp"
#include "windows.hpp"

namespace mote::editor::ui {
namespace {

constexpr ImGuiWindowFlags kBarFlags = ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoMove |
                                       ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoFocusOnAppearing |
                                       ImGuiWindowFlags_NoBringToFrontOnFocus | ImGuiWindowFlags_NoNav;

}  // namespace

void status_bar(Context& c) {
    place_next_window(Pane::status_bar, true);
    ImGui::PushStyleVar(ImGuiStyleVar_WindowPadding, ImVec2{8.0f, 4.0f});
    ImGui::PushStyleVar(ImGuiStyleVar_WindowRounding, 0.0f);
    if (ImGui::Begin("##status_bar", nullptr, kBarFlags)) {
        const Editor& editor = c.editor;
        char right[128];
        const std::string_view play = to_string(editor.scene_play());
        std::snprintf(right, sizeof right, "%.*s   t %.2f s   %s", static_cast<int>(play.size()), play.data(),
                      editor.simulation().time(), editor.dirty() ? "unsaved changes" : "saved");
        ImGui::TextUnformatted(editor.status().c_str());
        if (ImGui::IsItemHovered() && !editor.status().empty()) ImGui::SetTooltip("%s", editor.status().c_str());
        const float width = ImGui::CalcTextSize(right).x;
        ImGui::SameLine(std::max(ImGui::GetWindowWidth() - width - 12.0f, ImGui::GetCursorPosX() + 20.0f));
        ImGui::TextDisabled("%s", right);
    }
    ImGui::End();
    ImGui::PopStyleVar(2);
}

void reload_bar(Context& c) {
    // Drawn at the end of the main menu bar, so that it is always in view
    // and never covers a window.
    Editor& editor = c.editor;
    if (editor.external_change().empty()) return;
    char text[512];
    std::snprintf(text, sizeof text, "%s changed on disk:", editor.external_change().c_str());
    const ImGuiStyle& style = ImGui::GetStyle();
    const float buttons = ImGui::CalcTextSize("Reload").x + ImGui::CalcTextSize("Keep mine").x +
                          4.0f * style.FramePadding.x + 3.0f * style.ItemSpacing.x;
    const float width = ImGui::CalcTextSize(text).x + buttons + 16.0f;
    ImGui::SameLine(std::max(ImGui::GetWindowWidth() - width, ImGui::GetCursorPosX() + 16.0f));
    const ImVec2 at = ImGui::GetCursorScreenPos();
    ImGui::GetWindowDrawList()->AddRectFilled(ImVec2{at.x - 8.0f, at.y - style.FramePadding.y},
                                              ImVec2{at.x + width, at.y + ImGui::GetFrameHeight()},
                                              IM_COL32(150, 105, 20, 255));
    ImGui::TextUnformatted(text);
    const bool playing = editor.scene_play() != ScenePlay::editing;
    ImGui::BeginDisabled(playing);
    if (ImGui::SmallButton("Reload")) {
        std::string error;
        if (!editor.reload(&error)) show_error("Cannot reload", error);
    }
    ImGui::EndDisabled();
    if (ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled)) {
        ImGui::SetTooltip(playing ? "stop first: stop puts the scene back as play found it"
                                  : "take the file as it is on disk (an undo step)");
    }
    if (ImGui::SmallButton("Keep mine")) editor.keep_mine();
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("keep what is open; saving will replace the file");
}

}  // namespace mote::editor::ui

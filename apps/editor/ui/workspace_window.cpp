// The "Emitter" window: the particle emitter workspace of thesis 5.3.3, its
// fields in tabs (Spawning, Status, Physics, Render) on the selected instance.

#include <string>

#include <imgui.h>

#include "layout.hpp"
#include "look_previews.hpp"
#include "windows.hpp"

namespace mote::editor::ui {
namespace {

/// A tab's fields scroll under the tabs, which stay in view.
void tab_contents(Context& c, InstanceUid uid, void (*tab)(Context&, InstanceUid)) {
    if (ImGui::BeginChild("##tab_contents")) {
        ImGui::PushItemWidth(ImGui::GetContentRegionAvail().x * 0.55f);
        tab(c, uid);
        ImGui::PopItemWidth();
    }
    ImGui::EndChild();
}

void tabs(Context& c, InstanceUid uid) {
    if (!ImGui::BeginTabBar("workspace_tabs")) return;
    constexpr const char* kTabs[] = {"Spawning", "Status", "Physics", "Render"};
    constexpr void (*kContents[])(Context&, InstanceUid) = {workspace_spawning, workspace_status, workspace_physics,
                                                            workspace_render};
    for (int k = 0; k < 4; ++k) {
        const ImGuiTabItemFlags flags = c.ui.workspace_tab == k ? ImGuiTabItemFlags_SetSelected : 0;
        if (ImGui::BeginTabItem(kTabs[k], nullptr, flags)) {
            tab_contents(c, uid, kContents[k]);
            ImGui::EndTabItem();
        }
    }
    c.ui.workspace_tab = -1;
    ImGui::EndTabBar();
}

}  // namespace

void workspace_window(Context& c) {
    if (!c.ui.windows.workspace) return;
    place_next_window(Pane::workspace, c.ui.reset_layout);
    const InstanceUid uid = c.editor.selected();
    const SceneEmitter* instance = c.editor.document().instance(uid);
    // The name in the title, the ID after ### so the window keeps its place.
    const std::string name = instance == nullptr      ? std::string{}
                             : instance->name.empty() ? std::string("(unnamed)")
                                                      : instance->name;
    const std::string title = (name.empty() ? std::string("Emitter") : "Emitter: " + name) + "###workspace";
    if (ImGui::Begin(title.c_str(), &c.ui.windows.workspace)) {
        if (instance == nullptr || instance->emitter == nullptr) {
            ImGui::TextDisabled("Select an instance in the Hierarchy to edit its emitter.");
        } else {
            if (c.previews != nullptr && ImGui::CollapsingHeader("Preview", ImGuiTreeNodeFlags_DefaultOpen)) {
                c.previews->emitter(c, uid, ImGui::GetFontSize() * 9.0f);
            }
            workspace_sub_emitters(c, uid);
            tabs(c, uid);
        }
    }
    ImGui::End();
}

}  // namespace mote::editor::ui

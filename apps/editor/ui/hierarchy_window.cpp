// The "Hierarchy" window: the scene's instances (select, rename in place,
// duplicate, delete, create from a preset) and the selected one's parent:
// its transform, velocity and scripted motion, which is what local space
// and inherited velocity react to; then the world colliders (collider_list.cpp).

#include <algorithm>
#include <cstdio>
#include <string>

#include <imgui.h>
#include <imgui_stdlib.h>

#include "field_widgets.hpp"
#include "file_dialogs.hpp"
#include "layout.hpp"
#include "windows.hpp"
#ifdef MOTE_EDITOR_PRESETS
#include "mote/presets/presets.hpp"
#endif

namespace mote::editor::ui {
namespace {

/// The instance whose name is being typed, if any.
struct Rename {
    InstanceUid uid = 0;
    std::string text;
    bool focus = false;
};
Rename renaming;

void start_rename(InstanceUid uid, const std::string& name) { renaming = {uid, name, true}; }

void preset_menu_items(Editor& editor) {
    std::string error;
#ifdef MOTE_EDITOR_PRESETS
    for (const presets::Preset& preset : presets::all()) {
        const std::string name(preset.name);
        if (ImGui::MenuItem(name.c_str(), std::string(presets::to_string(preset.kind)).c_str())) {
            if (editor.create_from_preset(name, &error) == 0) show_error("Cannot create " + name, error);
        }
        if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", std::string(preset.summary).c_str());
    }
    ImGui::Separator();
#endif
    if (ImGui::MenuItem("Default emitter")) editor.create("emitter", EmitterDesc{}, render::RenderDesc{});
}

/// One row of the list. Returns true when it changed the document (the
/// caller stops drawing rows: the list it was walking is gone).
bool instance_row(Editor& editor, std::size_t k) {
    const Document& doc = editor.document();
    const InstanceUid uid = doc.uids[k];
    // Copies: an edit below replaces the document these would point into.
    const std::string name = doc.file.scene.emitters[k].name;
    const std::string emitter_path = doc.file.scene.emitters[k].emitter_path;
    bool changed = false;
    ImGui::PushID(static_cast<int>(uid));
    if (renaming.uid == uid) {
        if (renaming.focus) {
            ImGui::SetKeyboardFocusHere();
            renaming.focus = false;
        }
        ImGui::SetNextItemWidth(-1.0f);
        const bool enter = ImGui::InputText("##rename", &renaming.text,
                                            ImGuiInputTextFlags_EnterReturnsTrue | ImGuiInputTextFlags_AutoSelectAll);
        // Enter or a click elsewhere renames; Escape keeps the name.
        const bool escape = ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Escape));
        if (enter || (ImGui::IsItemDeactivated() && !escape)) {
            editor.rename(uid, renaming.text);
            renaming = {};
            changed = true;
        } else if (ImGui::IsItemDeactivated()) {
            renaming = {};
        }
        ImGui::PopID();
        return changed;
    }
    const std::string shared = emitter_path.empty() ? std::string{} : "  (" + emitter_path + ")";
    const std::string label = (name.empty() ? std::string("(unnamed)") : name) + shared;
    if (ImGui::Selectable(label.c_str(), editor.selected() == uid, ImGuiSelectableFlags_AllowDoubleClick)) {
        editor.select(uid);
        if (ImGui::IsMouseDoubleClicked(ImGuiMouseButton_Left)) start_rename(uid, name);
    }
    if (ImGui::IsItemHovered() && !emitter_path.empty()) {
        ImGui::SetTooltip("its emitter is the file %s, shared by every instance naming it", emitter_path.c_str());
    }
    if (ImGui::BeginPopupContextItem("row")) {
        editor.select(uid);
        if (ImGui::MenuItem("Rename")) start_rename(uid, name);
        if (ImGui::MenuItem("Duplicate")) {
            editor.duplicate(uid);
            changed = true;
        }
        if (ImGui::MenuItem("Delete")) {
            editor.remove(uid);
            changed = true;
        }
        ImGui::Separator();
        if (ImGui::MenuItem("Frame", "F")) editor.frame_selection();
        ImGui::EndPopup();
    }
    ImGui::PopID();
    return changed;
}

void instance_list(Editor& editor) {
    if (ImGui::Button("Create")) ImGui::OpenPopup("create");
    if (ImGui::BeginPopup("create")) {
        preset_menu_items(editor);
        ImGui::EndPopup();
    }
    const InstanceUid selected = editor.selected();
    ImGui::SameLine();
    ImGui::BeginDisabled(selected == 0);
    if (ImGui::Button("Duplicate")) editor.duplicate(selected);
    ImGui::SameLine();
    if (ImGui::Button("Rename") && selected != 0) start_rename(selected, editor.document().instance(selected)->name);
    ImGui::SameLine();
    if (ImGui::Button("Delete")) editor.remove(selected);
    ImGui::EndDisabled();

    const float rows = static_cast<float>(std::clamp<std::size_t>(editor.document().size(), 3, 8));
    if (ImGui::BeginListBox("##instances", ImVec2{-1.0f, rows * ImGui::GetTextLineHeightWithSpacing() + 6.0f})) {
        for (std::size_t k = 0; k < editor.document().size(); ++k) {
            if (instance_row(editor, k)) break;
        }
        ImGui::EndListBox();
    }
    if (editor.document().size() == 0) hint("No instances: Create adds one from a preset.");
}

/// What the parent's placement means for the particles of its emitter.
void space_summary(const Editor& editor, InstanceUid uid, const SceneEmitter& instance) {
    if (instance.emitter == nullptr) return;
    const Space& space = instance.emitter->space;
    char text[256];
    std::snprintf(text, sizeof text, "%s%s",
                  space.space == SimulationSpace::local ? "Local space: particles follow this transform."
                                                        : "Global space: particles stay where they were spawned.",
                  space.inherit_velocity ? " New particles inherit the parent's velocity." : "");
    hint(text);
    if (space.inherit_velocity) {
        ImGui::TextDisabled("inherit factor %.2f", static_cast<double>(space.inherit_factor));
    }
    const EmitterId id = editor.simulation().id(uid);
    if (!id.is_null()) {
        const EmitterStats& stats = editor.simulation().world().stats(id);
        ImGui::TextDisabled("Parent at %.2f, %.2f, %.2f m", static_cast<double>(stats.parent_position.x),
                            static_cast<double>(stats.parent_position.y), static_cast<double>(stats.parent_position.z));
        ImGui::TextDisabled("moving at %.2f m/s", static_cast<double>(glm::length(stats.parent_velocity)));
    }
}

void placement(Editor& editor, InstanceUid uid) {
    const SceneEmitter* instance = editor.document().instance(uid);
    if (instance == nullptr) return;
    Transform transform = instance->transform;
    vec3 velocity = instance->velocity;
    ParentMotion motion = instance->motion;
    Form form(editor.problems(uid));
    section("Parent");
    ImGui::PushItemWidth(ImGui::GetContentRegionAvail().x * 0.68f);
    form.drag("Position", "transform.position", transform.position, {"m", "finite", "replaced by a motion when set"},
              0.02f);
    form.euler_degrees(
        "Orientation", "transform.orientation", transform.orientation,
        {"degrees", "x, then y, then z about the world axes", "turns local-space particles and the spawn shape"});
    motion_fields(form, motion, "a scripted parent motion on the scene clock");
    if (motion.type == ParentMotion::Type::none) {
        form.drag("Velocity", "velocity", velocity, {"m/s", "finite", "what inherited velocity adds"}, 0.02f);
    }
    ImGui::PopItemWidth();
    apply(editor, form, [&](const std::string& key) { editor.edit_placement(uid, transform, velocity, motion, key); });
    instance = editor.document().instance(uid);  // the edit replaced the document
    if (instance != nullptr) space_summary(editor, uid, *instance);
    other_problems(form, {"transform", "velocity", "motion", "emitter"});
}

}  // namespace

void hierarchy_window(Context& c) {
    if (!c.ui.windows.hierarchy) return;
    place_next_window(Pane::hierarchy, c.ui.reset_layout);
    if (ImGui::Begin("Hierarchy", &c.ui.windows.hierarchy)) {
        instance_list(c.editor);
        if (c.editor.selected() != 0) placement(c.editor, c.editor.selected());
        collider_section(c);
        force_field_section(c);
    }
    ImGui::End();
}

}  // namespace mote::editor::ui

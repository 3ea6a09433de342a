// The Hierarchy's "Force fields" section: the scene's world force fields by
// name (add one of a kind, delete), and the selected one's fields: name,
// kind with only its own numbers, volume, falloff, layer and transform.
// Every field has its tooltip and problem and every edit is an undo step
// (Editor::edit_force_field).

#include <algorithm>
#include <optional>
#include <string>

#include <imgui.h>

#include "field_widgets.hpp"
#include "windows.hpp"
#include "workspace_forces.hpp"

namespace mote::editor::ui {
namespace {

constexpr ForceFieldKind kKinds[] = {ForceFieldKind::directional, ForceFieldKind::vortex, ForceFieldKind::attractor,
                                     ForceFieldKind::turbulence, ForceFieldKind::drag};

// The selection is the panel's own: a field is not an object of the viewport's.
std::optional<std::size_t> selected;

void buttons(Editor& editor) {
    if (ImGui::Button("Add force field")) ImGui::OpenPopup("add_force_field");
    if (ImGui::BeginPopup("add_force_field")) {
        for (const ForceFieldKind kind : kKinds) {
            if (ImGui::MenuItem(std::string(to_string(kind)).c_str())) selected = editor.add_force_field(kind);
        }
        ImGui::EndPopup();
    }
    ImGui::SameLine();
    ImGui::BeginDisabled(!selected);
    if (ImGui::Button("Delete##force_field") && selected) {
        editor.remove_force_field(*selected);
        selected.reset();
    }
    ImGui::EndDisabled();
}

void rows(Editor& editor) {
    const std::vector<SceneForceField>& fields = editor.document().file.scene.force_fields;
    const float count = static_cast<float>(std::clamp<std::size_t>(fields.size(), 2, 8));
    if (!ImGui::BeginListBox("##force_fields", ImVec2{-1.0f, count * ImGui::GetTextLineHeightWithSpacing() + 6.0f})) {
        return;
    }
    for (std::size_t k = 0; k < fields.size(); ++k) {
        const SceneForceField& f = fields[k];
        const std::string label = (f.name.empty() ? std::string("(unnamed)") : f.name) + "  (" +
                                  std::string(to_string(f.field.kind)) + ", layer " + std::to_string(f.field.layer) +
                                  ")##" + std::to_string(k);
        if (ImGui::Selectable(label.c_str(), selected == k)) selected = k;
    }
    ImGui::EndListBox();
}

void fields(Editor& editor, std::size_t index) {
    SceneForceField draft = editor.document().file.scene.force_fields[index];
    Form form(editor.force_field_problems(index));
    ImGui::PushItemWidth(ImGui::GetContentRegionAvail().x * 0.62f);
    form.text("Name", "name", draft.name, {"", "at most 4096 bytes", "for people and tools; need not be unique"});
    force_field_fields(form, "", draft.field, true);
    form.drag("Position", "transform.position", draft.transform.position, {"m", "finite", "the field's origin"}, 0.02f);
    form.euler_degrees("Orientation", "transform.orientation", draft.transform.orientation,
                       {"degrees", "x, then y, then z about the world axes", "the field's frame"});
    ImGui::PopItemWidth();
    apply(editor, form, [&](const std::string& key) { editor.edit_force_field(index, draft, key); });
    other_problems(form, {""});
}

}  // namespace

void force_field_section(Context& c) {
    Editor& editor = c.editor;
    section("Force fields");
    if (selected && *selected >= editor.document().file.scene.force_fields.size()) selected.reset();  // undone
    buttons(editor);
    rows(editor);
    if (editor.document().file.scene.force_fields.empty()) {
        hint(
            "No world force fields: Add force field adds one. Emitters feel those whose layer is in their field mask.");
    }
    if (selected) fields(editor, *selected);
}

}  // namespace mote::editor::ui

// The Hierarchy's "Colliders" section: the scene's world colliders by name
// (add one of a shape, duplicate, delete), and the selected one's fields:
// name, shape with only its own dimensions, kinematic, material, layer,
// transform and scripted motion. Every field has its tooltip and problem and
// every edit is an undo step (Editor::edit_collider).

#include <algorithm>
#include <string>

#include <imgui.h>

#include "field_widgets.hpp"
#include "windows.hpp"

namespace mote::editor::ui {
namespace {

constexpr ColliderShape kShapes[] = {ColliderShape::plane, ColliderShape::sphere, ColliderShape::box,
                                     ColliderShape::capsule};

void collider_buttons(Editor& editor) {
    if (ImGui::Button("Add collider")) ImGui::OpenPopup("add_collider");
    if (ImGui::BeginPopup("add_collider")) {
        for (const ColliderShape shape : kShapes) {
            if (ImGui::MenuItem(std::string(to_string(shape)).c_str())) editor.add_collider(shape);
        }
        ImGui::EndPopup();
    }
    const std::optional<std::size_t> selected = editor.selected_collider();
    ImGui::SameLine();
    ImGui::BeginDisabled(!selected);
    if (ImGui::Button("Duplicate##collider") && selected) editor.duplicate_collider(*selected);
    ImGui::SameLine();
    if (ImGui::Button("Delete##collider") && selected) editor.remove_collider(*selected);
    ImGui::EndDisabled();
}

void collider_rows(Editor& editor) {
    const std::vector<SceneCollider>& colliders = editor.document().file.scene.colliders;
    const float rows = static_cast<float>(std::clamp<std::size_t>(colliders.size(), 2, 8));
    if (!ImGui::BeginListBox("##colliders", ImVec2{-1.0f, rows * ImGui::GetTextLineHeightWithSpacing() + 6.0f})) {
        return;
    }
    for (std::size_t k = 0; k < colliders.size(); ++k) {
        const SceneCollider& c = colliders[k];
        const std::string label = (c.name.empty() ? std::string("(unnamed)") : c.name) + "  (" +
                                  std::string(to_string(c.collider.shape)) +
                                  (c.collider.kinematic ? ", kinematic" : "") + ")##" + std::to_string(k);
        if (ImGui::Selectable(label.c_str(), editor.selected_collider() == k)) {
            editor.select_collider(k);
            break;  // the selection changed what is drawn below
        }
    }
    ImGui::EndListBox();
}

/// The shape's own dimensions; a shape without any here (one added since)
/// shows only the common fields.
void shape_fields(Form& form, ColliderDesc& d) {
    switch (d.shape) {
        case ColliderShape::plane: hint("An endless floor: the half-space below local y = 0."); break;
        case ColliderShape::sphere: form.drag("Radius", "radius", d.radius, {"m", "> 0"}, 0.01f, 0.0f, 1000.0f); break;
        case ColliderShape::box:
            form.drag("Half extents", "half_extents", d.half_extents, {"m", "each > 0"}, 0.01f, 0.0f, 1000.0f);
            break;
        case ColliderShape::capsule:
            form.drag("Radius", "radius", d.radius, {"m", "> 0"}, 0.01f, 0.0f, 1000.0f);
            form.drag("Half height", "half_height", d.half_height,
                      {"m", ">= 0", "half the segment's length, along local y"}, 0.01f, 0.0f, 1000.0f);
            break;
        default: break;
    }
}

void collider_fields(Editor& editor, std::size_t index) {
    SceneCollider draft = editor.document().file.scene.colliders[index];
    ColliderDesc& d = draft.collider;
    Form form(editor.collider_problems(index));
    ImGui::PushItemWidth(ImGui::GetContentRegionAvail().x * 0.62f);
    form.text("Name", "name", draft.name, {"", "at most 4096 bytes", "for people and tools; need not be unique"});
    form.combo("Shape", "shape", d.shape, {"plane", "sphere", "box", "capsule"},
               {"", "", "in the collider's own frame, placed by its transform"});
    shape_fields(form, d);
    form.checkbox("Kinematic", "kinematic", d.kinematic,
                  {"", "", "moves over each step, pushing and carrying particles; a static one jumps"});
    form.slider("Restitution", "restitution", d.restitution, {"", "0 .. 1", "normal speed kept after a bounce"}, 0.0f,
                1.0f);
    form.drag("Static friction", "static_friction", d.static_friction,
              {"", ">= 0", "Coulomb: sticks while tangential <= this x normal"}, 0.01f, 0.0f, 100.0f);
    form.drag("Dynamic friction", "dynamic_friction", d.dynamic_friction,
              {"", ">= 0, <= static friction", "Coulomb: while sliding"}, 0.01f, 0.0f, 100.0f);
    form.drag("Layer", "layer", d.layer, {"", "0 .. 31", "the bit of an emitter's layer mask that selects it"}, 0.1f, 0,
              31);
    form.drag("Position", "transform.position", draft.transform.position,
              {"m", "finite", "replaced by a motion when set"}, 0.02f);
    form.euler_degrees("Orientation", "transform.orientation", draft.transform.orientation,
                       {"degrees", "x, then y, then z about the world axes", "the shape's frame"});
    motion_fields(form, draft.motion, "a scripted motion on the scene clock; kinematic colliders only");
    ImGui::PopItemWidth();
    apply(editor, form, [&](const std::string& key) { editor.edit_collider(index, draft, key); });
    other_problems(form, {""});
}

}  // namespace

void collider_section(Context& c) {
    Editor& editor = c.editor;
    section("Colliders");
    collider_buttons(editor);
    collider_rows(editor);
    if (editor.document().file.scene.colliders.empty()) hint("No world colliders: Add collider adds one.");
    if (const std::optional<std::size_t> k = editor.selected_collider()) collider_fields(editor, *k);
}

}  // namespace mote::editor::ui

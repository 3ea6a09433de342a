// The Hierarchy's "Colliders" section: the scene's world colliders by name
// (add one of a shape, duplicate, delete), and the selected one's fields:
// name, shape with only its own dimensions, kinematic, material, layer,
// transform and scripted motion. Every field has its tooltip and problem and
// every edit is an undo step (Editor::edit_collider). A heightfield's and a
// mesh's geometry is made anew by the editor's geometry commands, which
// refuse what the shape's rules refuse and show why beside the field.

#include <algorithm>
#include <cstdio>
#include <functional>
#include <string>

#include <imgui.h>
#include <imgui_stdlib.h>

#include "field_widgets.hpp"
#include "windows.hpp"

namespace mote::editor::ui {
namespace {

constexpr ColliderShape kShapes[] = {ColliderShape::plane,   ColliderShape::sphere,      ColliderShape::box,
                                     ColliderShape::capsule, ColliderShape::heightfield, ColliderShape::mesh};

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

/// A geometry command chosen this frame, run after the form's own edit (it
/// makes a new document, which the form's draft must not overwrite).
using GeometryEdit = std::function<void()>;

std::string format(const char* pattern, double a, double b, double c = 0.0, double d = 0.0) {
    char text[160];
    std::snprintf(text, sizeof text, pattern, a, b, c, d);
    return text;
}

void heightfield_fields(Editor& editor, std::size_t index, Form& form, const HeightfieldShape& h, GeometryEdit& edit) {
    ImGui::Text("%u x %u samples", h.columns(), h.rows());
    ImGui::TextUnformatted(format("footprint %.2f x %.2f m", 2.0 * h.half_x(), 2.0 * h.half_z()).c_str());
    ImGui::TextUnformatted(format("heights %.3f .. %.3f m", h.min_height(), h.max_height()).c_str());
    float cell[2] = {h.cell_x(), h.cell_z()};
    const bool respaced = ImGui::DragFloat2("Cell size", cell, 0.002f, 0.001f, 100.0f, "%.3f");
    form.record("heightfield.cell_size", false, ImGui::IsItemDeactivatedAfterEdit(),
                {"m", "each > 0", "x, z: the samples' spacing; the heights stay as they are"});
    if (respaced)
        edit = [&editor, index, x = cell[0], z = cell[1]] {
            editor.set_heightfield_cell_size(index, x, z, "heightfield.cell_size");
        };
    static float factor = 1.0f;  // what the artist typed, kept between frames
    ImGui::DragFloat("Height scale", &factor, 0.01f, 0.0f, 0.0f, "x %.3f");
    form.record("heightfield.height_scale", false, false,
                {"", "finite", "every height times this, about local y = 0, when Scale heights is pressed"});
    if (ImGui::Button("Scale heights"))
        edit = [&editor, index, f = factor] { editor.scale_heightfield_heights(index, f); };
}

/// The mesh file's path as typed: the document's until the user types.
struct MeshPathDraft {
    std::size_t index = 0;
    std::string document_path;
    std::string typed;
};

void mesh_fields(Editor& editor, std::size_t index, Form& form, const SceneCollider& c, GeometryEdit& edit) {
    static MeshPathDraft draft;
    if (draft.index != index || draft.document_path != c.mesh_path) draft = {index, c.mesh_path, c.mesh_path};
    const bool entered =
        ImGui::InputTextWithHint("Mesh file", "roof.obj", &draft.typed, ImGuiInputTextFlags_EnterReturnsTrue);
    form.record("mesh", false, false,
                {"", "OBJ, PLY or another file assimp reads",
                 "relative to the scene file's folder; Enter reads it, Reload reads it again"});
    const bool reload = ImGui::Button("Reload##mesh");
    if (entered || reload) edit = [&editor, index, path = draft.typed] { editor.load_collider_mesh(index, path); };
    if (const auto& m = c.collider.mesh) {
        const Aabb& b = m->bounds();
        ImGui::Text("%zu triangles, %zu vertices", m->triangle_count(), m->vertices().size());
        ImGui::TextUnformatted(format("bounds %.3g %.3g %.3g", b.min.x, b.min.y, b.min.z).c_str());
        ImGui::SameLine();
        ImGui::TextUnformatted(format(".. %.3g %.3g %.3g m", b.max.x, b.max.y, b.max.z).c_str());
    }
}

/// The shape's own dimensions; a shape without any here (one added since)
/// shows only the common fields.
void shape_fields(Form& form, ColliderDesc& d) {
    switch (d.shape) {
        case ColliderShape::plane: hint("An endless floor: the half-space below local y = 0."); break;
        case ColliderShape::heightfield:
            hint("Terrain: the solid under the grid's surface, within its footprint.");
            break;
        case ColliderShape::mesh:
            hint("The file's triangles as a two-sided surface (a roof, a ramp, level geometry).");
            break;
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
    if (form.combo("Shape", "shape", d.shape, {"plane", "sphere", "box", "capsule", "heightfield", "mesh"},
                   {"", "", "in the collider's own frame, placed by its transform"}) &&
        d.shape == ColliderShape::heightfield && d.heightfield == nullptr) {
        d.heightfield = default_heightfield();  // a heightfield is valid from the start, as add_collider's
    }
    shape_fields(form, d);
    GeometryEdit geometry;
    if (d.shape == ColliderShape::heightfield && d.heightfield != nullptr) {
        heightfield_fields(editor, index, form, *d.heightfield, geometry);
    }
    if (d.shape == ColliderShape::mesh) mesh_fields(editor, index, form, draft, geometry);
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
    if (geometry) geometry();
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

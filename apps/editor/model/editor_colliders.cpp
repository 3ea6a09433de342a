// The editor's commands on the scene's world colliders (Editor, editor.hpp):
// add, duplicate, delete, rename and edit, each one undo step, by index in
// the scene's list. A collider has no uid: the list is short, its order is
// what the particles meet, and an index is stable under every edit here but
// a delete (which clears the selection it removes).

#include <algorithm>
#include <string>

#include "editor.hpp"

namespace mote::editor {
namespace {

/// "Edit floor restitution" for the key "restitution" of a collider named "floor".
std::string collider_edit_label(const SceneCollider& c, const std::string& merge_key) {
    std::string field = merge_key.empty() ? std::string("collider") : merge_key;
    std::replace(field.begin(), field.end(), '_', ' ');
    std::replace(field.begin(), field.end(), '.', ' ');
    return "Edit " + (c.name.empty() ? std::string("collider") : c.name) + " " + field;
}

}  // namespace

std::size_t Editor::add_collider(ColliderShape shape) {
    Document next = copy(document());
    SceneCollider c;
    c.collider.shape = shape;
    c.name = std::string(to_string(shape));
    if (shape == ColliderShape::heightfield) c.collider.heightfield = default_heightfield();
    next.file.scene.colliders.push_back(c);
    const std::size_t index = next.file.scene.colliders.size() - 1;
    commit("Add collider " + c.name, std::move(next));
    select_collider(index);
    return index;
}

std::optional<std::size_t> Editor::duplicate_collider(std::size_t index) {
    const std::vector<SceneCollider>& list = document().file.scene.colliders;
    if (index >= list.size()) return std::nullopt;
    Document next = copy(document());
    std::vector<SceneCollider>& colliders = next.file.scene.colliders;
    SceneCollider c = colliders[index];
    const std::string label = "Duplicate " + c.name;
    c.name += " copy";
    colliders.insert(colliders.begin() + static_cast<std::ptrdiff_t>(index) + 1, std::move(c));
    commit(label, std::move(next));
    select_collider(index + 1);
    return index + 1;
}

void Editor::remove_collider(std::size_t index) {
    if (index >= document().file.scene.colliders.size()) return;
    Document next = copy(document());
    std::vector<SceneCollider>& colliders = next.file.scene.colliders;
    const std::string label = "Delete " + colliders[index].name;
    colliders.erase(colliders.begin() + static_cast<std::ptrdiff_t>(index));
    if (selected_collider_ == index) selected_collider_.reset();
    if (selected_collider_ && *selected_collider_ > index) --*selected_collider_;  // it moved up
    commit(label, std::move(next));
}

void Editor::rename_collider(std::size_t index, const std::string& name) {
    const std::vector<SceneCollider>& list = document().file.scene.colliders;
    if (index >= list.size() || list[index].name == name) return;
    SceneCollider c = list[index];
    const std::string label = "Rename " + c.name + " to " + name;
    Document next = copy(document());
    next.file.scene.colliders[index].name = name;
    commit(label, std::move(next));
}

void Editor::edit_collider(std::size_t index, const SceneCollider& collider, const std::string& merge_key) {
    const std::vector<SceneCollider>& list = document().file.scene.colliders;
    if (index >= list.size() || list[index] == collider) return;
    const std::string label = collider_edit_label(list[index], merge_key);
    Document next = copy(document());
    next.file.scene.colliders[index] = collider;
    // Keyed by the collider too: a drag on one collider never merges with the same field of another.
    commit(label, std::move(next),
           merge_key.empty() ? merge_key : "colliders[" + std::to_string(index) + "]." + merge_key);
}

std::vector<Problem> Editor::collider_problems(std::size_t index) const {
    const std::vector<SceneCollider>& list = document().file.scene.colliders;
    if (index >= list.size()) return {};
    std::vector<Problem> problems = validate(list[index]);
    if (refused_geometry_index_ == index)
        problems.insert(problems.end(), refused_geometry_.begin(), refused_geometry_.end());
    return problems;
}

void Editor::select_collider(std::optional<std::size_t> index) {
    selected_collider_ = index && *index < document().file.scene.colliders.size() ? index : std::nullopt;
    refused_geometry_.clear();
    if (selected_collider_) selected_ = 0;
}

std::optional<std::size_t> Editor::find_collider(const std::string& name) const {
    const std::vector<SceneCollider>& list = document().file.scene.colliders;
    for (std::size_t k = 0; k < list.size(); ++k) {
        if (list[k].name == name) return k;
    }
    return std::nullopt;
}

}  // namespace mote::editor

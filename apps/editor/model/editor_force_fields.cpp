// The editor's commands on the scene's world force fields (Editor,
// editor.hpp): add, delete and edit, each one undo step, by index in the
// scene's list, as editor_colliders.cpp does for colliders.

#include <algorithm>
#include <string>

#include "editor.hpp"

namespace mote::editor {

std::size_t Editor::add_force_field(ForceFieldKind kind) {
    Document next = copy(document());
    SceneForceField f;
    f.field.kind = kind;
    f.name = std::string(to_string(kind));
    next.file.scene.force_fields.push_back(f);
    const std::size_t index = next.file.scene.force_fields.size() - 1;
    commit("Add force field " + f.name, std::move(next));
    return index;
}

void Editor::remove_force_field(std::size_t index) {
    if (index >= document().file.scene.force_fields.size()) return;
    Document next = copy(document());
    std::vector<SceneForceField>& fields = next.file.scene.force_fields;
    const std::string label = "Delete " + fields[index].name;
    fields.erase(fields.begin() + static_cast<std::ptrdiff_t>(index));
    commit(label, std::move(next));
}

void Editor::edit_force_field(std::size_t index, const SceneForceField& field, const std::string& merge_key) {
    const std::vector<SceneForceField>& list = document().file.scene.force_fields;
    if (index >= list.size() || list[index] == field) return;
    std::string what = merge_key.empty() ? std::string("force field") : merge_key;
    std::replace(what.begin(), what.end(), '_', ' ');
    std::replace(what.begin(), what.end(), '.', ' ');
    const std::string label =
        "Edit " + (list[index].name.empty() ? std::string("force field") : list[index].name) + " " + what;
    Document next = copy(document());
    next.file.scene.force_fields[index] = field;
    // Keyed by the field too: a drag on one never merges with the same field of another.
    commit(label, std::move(next),
           merge_key.empty() ? merge_key : "force_fields[" + std::to_string(index) + "]." + merge_key);
}

std::vector<Problem> Editor::force_field_problems(std::size_t index) const {
    const std::vector<SceneForceField>& list = document().file.scene.force_fields;
    return index < list.size() ? validate(list[index]) : std::vector<Problem>{};
}

}  // namespace mote::editor

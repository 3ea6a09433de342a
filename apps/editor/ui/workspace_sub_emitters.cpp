// The workspace's "Sub-emitters" section (mote/sub_emitter.hpp): the selected
// instance's links, each a child chosen by name among the scene's other
// emitters, its trigger, count, probability, inheritance and cap. Every
// field has its tooltip and problem; each change is one undo step.

#include <optional>
#include <string>
#include <vector>

#include <imgui.h>

#include "field_widgets.hpp"
#include "windows.hpp"

namespace mote::editor::ui {
namespace {

// The child by name: the scene's emitters other than this one (a link to
// itself is refused), the first of each name being the one a link reaches.
void child_field(Form& f, const std::string& path, std::string& child, const SceneDesc& scene, std::size_t self) {
    bool changed = false;
    ImGui::PushID(path.c_str());
    if (ImGui::BeginCombo("Child", child.empty() ? "(none)" : child.c_str())) {
        for (std::size_t k = 0; k < scene.emitters.size(); ++k) {
            const std::string& name = scene.emitters[k].name;
            if (k == self || scene_emitter_named(scene, name) != k) continue;  // itself, or a later namesake
            const bool selected = name == child;
            if (ImGui::Selectable(name.empty() ? "(unnamed)" : name.c_str(), selected) && !selected) {
                child = name;
                changed = true;
            }
        }
        ImGui::EndCombo();
    }
    ImGui::PopID();
    f.record(path, changed, changed,
             {"", "an emitter of the scene, not this one, no cycle",
              "the emitter whose particles this one's spawn (the first of that name)"});
}

void link_fields(Form& f, SceneSubEmitter& link, const std::string& at, const SceneDesc& scene, std::size_t self) {
    SubEmitterDesc& s = link.settings;
    child_field(f, at + ".emitter", link.emitter, scene, self);
    f.combo("Trigger", at + ".settings.trigger", s.trigger, {"birth", "death", "collision"},
            {"", "",
             "birth: each particle spawned; death: each that dies; collision: each collider hit or "
             "particle contact"});
    f.drag("Count min", at + ".settings.count_min", s.count_min,
           {"particles", "0 .. count max", "children per event: uniform in [min, max]"}, 1.0f, 0, kMaxSubEmitterCount);
    f.drag("Count max", at + ".settings.count_max", s.count_max, {"particles", "count min .. 10000"}, 1.0f, 0,
           kMaxSubEmitterCount);
    f.slider("Probability", at + ".settings.probability", s.probability,
             {"", "0 .. 1", "the chance an event spawns at all"}, 0.0f, 1.0f);
    f.drag("Inherit velocity", at + ".settings.inherit_velocity", s.inherit_velocity,
           {"", "finite", "fraction of the parent particle's velocity added to the children's own"}, 0.01f);
    f.checkbox("Inherit colour", at + ".settings.inherit_color", s.inherit_color,
               {"", "", "take the parent's colour tint (applied once particles carry colours)"});
    f.checkbox("Inherit size", at + ".settings.inherit_size", s.inherit_size,
               {"", "", "take the parent's size multiplier (applied once particles carry sizes)"});
    f.checkbox("Inherit rotation", at + ".settings.inherit_rotation", s.inherit_rotation,
               {"", "", "take the parent's rotation angle (applied once particles carry rotations)"});
    f.drag("Max per parent", at + ".settings.max_per_parent", s.max_per_parent,
           {"particles", ">= 0 (0: no limit)", "the most children one parent particle makes over its life"}, 1.0f);
}

}  // namespace

void workspace_sub_emitters(Context& c, InstanceUid uid) {
    Editor& editor = c.editor;
    const SceneEmitter* instance = editor.document().instance(uid);
    const std::optional<std::size_t> self = editor.document().index_of(uid);
    if (instance == nullptr || !self || !ImGui::CollapsingHeader("Sub-emitters")) return;
    const SceneDesc& scene = editor.document().file.scene;
    std::vector<SceneSubEmitter> links = instance->sub_emitters;
    Form form(editor.problems(uid));
    ImGui::PushItemWidth(ImGui::GetContentRegionAvail().x * 0.55f);
    std::optional<std::size_t> removed;
    for (std::size_t j = 0; j < links.size(); ++j) {
        const std::string at = "sub_emitters[" + std::to_string(j) + "]";
        ImGui::PushID(static_cast<int>(j));
        section(("Link " + std::to_string(j + 1)).c_str());
        link_fields(form, links[j], at, scene, *self);
        if (ImGui::SmallButton("Remove link")) removed = j;
        ImGui::PopID();
    }
    ImGui::PopItemWidth();
    const bool add = links.size() < kMaxSubEmitters && ImGui::Button("Add sub-emitter");
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("a link to another emitter of the scene (at most 8)");
    apply(editor, form, [&](const std::string& key) { editor.edit_sub_emitters(uid, links, key); });
    if (removed || add) {
        if (removed) links.erase(links.begin() + static_cast<std::ptrdiff_t>(*removed));
        if (add) links.push_back({});
        editor.edit_sub_emitters(uid, links);
        editor.seal();
    }
    if (links.empty())
        hint("Sub-emitters spawn another emitter's particles where this one's are born, die or collide.");
    other_problems(form, {"sub_emitters"});
}

}  // namespace mote::editor::ui

#include "script_commands.hpp"

#include <cmath>
#include <sstream>

#include "mote/io/angles.hpp"

namespace mote::editor {
namespace {

template <typename T>
bool read_all(std::istringstream& in, T& value) {
    in >> value;
    return !in.fail() && (in >> std::ws).eof();
}

bool read_vec3(std::istringstream& in, vec3& v) {
    in >> v.x >> v.y >> v.z;
    return !in.fail() && (in >> std::ws).eof();
}

bool read_bool(std::istringstream& in, bool& value) {
    std::string word;
    if (!read_all(in, word) || (word != "true" && word != "false")) return false;
    value = word == "true";
    return true;
}

bool read_shape(std::istringstream& in, ColliderShape& shape) {
    std::string word;
    if (!read_all(in, word)) return false;
    for (const ColliderShape s : {ColliderShape::plane, ColliderShape::sphere, ColliderShape::box,
                                  ColliderShape::capsule, ColliderShape::heightfield, ColliderShape::mesh}) {
        if (to_string(s) == word) {
            shape = s;
            return true;
        }
    }
    return false;
}

bool read_motion_type(std::istringstream& in, ParentMotion::Type& type) {
    std::string word;
    if (!read_all(in, word)) return false;
    constexpr const char* kNames[] = {"none", "circle", "line"};
    for (int k = 0; k < 3; ++k) {
        if (word == kNames[k]) {
            type = static_cast<ParentMotion::Type>(k);
            return true;
        }
    }
    return false;
}

bool read_degrees(std::istringstream& in, float& radians) {
    float degrees = 0.0f;
    if (!read_all(in, degrees)) return false;
    radians = io::radians_from_degrees(degrees);
    return true;
}

// Reads the value of `field` into `c`; false when the field is unknown (known
// = true with a value that did not read).
bool read_field(const std::string& field, std::istringstream& in, SceneCollider& c, bool& known) {
    known = true;
    ColliderDesc& d = c.collider;
    ParentMotion& m = c.motion;
    if (field == "name") return static_cast<bool>(std::getline(in >> std::ws, c.name));
    if (field == "shape") return read_shape(in, d.shape);
    if (field == "radius") return read_all(in, d.radius);
    if (field == "half_height") return read_all(in, d.half_height);
    if (field == "half_extents") return read_vec3(in, d.half_extents);
    if (field == "kinematic") return read_bool(in, d.kinematic);
    if (field == "restitution") return read_all(in, d.restitution);
    if (field == "static_friction") return read_all(in, d.static_friction);
    if (field == "dynamic_friction") return read_all(in, d.dynamic_friction);
    if (field == "layer") return read_all(in, d.layer);
    if (field == "position" || field == "transform.position") return read_vec3(in, c.transform.position);
    if (field == "orientation" || field == "transform.orientation") {
        vec3 degrees{0.0f};
        if (!read_vec3(in, degrees)) return false;
        c.transform.orientation = io::quat_from_euler_degrees(degrees);
        return true;
    }
    if (field == "motion" || field == "motion.type") return read_motion_type(in, m.type);
    if (field == "motion.center") return read_vec3(in, m.center);
    if (field == "motion.radius") return read_all(in, m.radius);
    if (field == "motion.angular_speed") return read_degrees(in, m.angular_speed);
    if (field == "motion.axis") return read_vec3(in, m.axis);
    if (field == "motion.phase") return read_degrees(in, m.phase);
    if (field == "motion.from") return read_vec3(in, m.from);
    if (field == "motion.to") return read_vec3(in, m.to);
    if (field == "motion.period") return read_all(in, m.period);
    if (field == "motion.ping_pong") return read_bool(in, m.ping_pong);
    known = false;
    return false;
}

std::string first_problem(const Editor& editor, std::size_t index, const std::string& prefix) {
    for (const Problem& p : editor.collider_problems(index)) {
        if (p.path.rfind(prefix, 0) == 0) return p.message();
    }
    return "refused";
}

// The geometry fields, which build a new shape through the editor rather
// than set a value: "heightfield.cell_size X Z", "heightfield.height_scale F",
// "mesh PATH". False with `handled` unset for any other field.
bool run_geometry_edit(Editor& editor, std::size_t index, const std::string& assignment, bool& handled,
                       std::string& error) {
    std::istringstream in(assignment);
    std::string field;
    in >> field;
    handled = field == "heightfield.cell_size" || field == "heightfield.height_scale" || field == "mesh";
    if (!handled) return false;
    const ColliderDesc& d = editor.document().file.scene.colliders[index].collider;
    if (field != "mesh" && d.heightfield == nullptr) {
        error = field + " needs a heightfield collider";
        return false;
    }
    const std::string unreadable = "the value of " + field + " does not read: \"" + assignment + "\"";
    if (field == "mesh") {
        std::string path;
        if (!std::getline(in >> std::ws, path) || path.empty()) {
            error = unreadable;
            return false;
        }
        return editor.load_collider_mesh(index, path, &error);
    }
    bool done = false;
    if (field == "heightfield.cell_size") {
        float x = 0.0f, z = 0.0f;
        in >> x >> z;
        if (in.fail() || !(in >> std::ws).eof()) {
            error = unreadable;
            return false;
        }
        done = editor.set_heightfield_cell_size(index, x, z);
    } else {
        float factor = 0.0f;
        if (!read_all(in, factor)) {
            error = unreadable;
            return false;
        }
        done = editor.scale_heightfield_heights(index, factor);
    }
    editor.seal();
    if (!done) error = first_problem(editor, index, field);
    return done;
}

std::optional<std::size_t> selected_or_fail(const Editor& editor, std::string& error) {
    if (!editor.selected_collider()) error = "no collider is selected (select_collider NAME or add_collider SHAPE)";
    return editor.selected_collider();
}

bool run_collider_command(Editor& editor, const ScriptCommand& command, std::string& error) {
    switch (command.kind) {
        case ScriptCommand::Kind::add_collider: {
            std::istringstream in(command.text);
            ColliderShape shape = ColliderShape::box;
            if (!read_shape(in, shape)) {
                error = "expects a shape: plane, sphere, box, capsule, heightfield or mesh";
                return false;
            }
            editor.add_collider(shape);
            return true;
        }
        case ScriptCommand::Kind::select_collider: {
            const std::optional<std::size_t> index = editor.find_collider(command.text);
            if (!index) error = "no collider is named \"" + command.text + "\"";
            editor.select_collider(index);
            return index.has_value();
        }
        case ScriptCommand::Kind::edit_collider: {
            const std::optional<std::size_t> index = selected_or_fail(editor, error);
            if (!index) return false;
            bool geometry = false;
            const bool edited = run_geometry_edit(editor, *index, command.text, geometry, error);
            if (geometry) return edited;
            SceneCollider draft = editor.document().file.scene.colliders[*index];
            std::string key;
            if (!set_collider_field(draft, command.text, key, error)) return false;
            editor.edit_collider(*index, draft, key);
            editor.seal();  // one command, one undo step
            return true;
        }
        case ScriptCommand::Kind::duplicate_collider:
        case ScriptCommand::Kind::delete_collider: {
            const std::optional<std::size_t> index = selected_or_fail(editor, error);
            if (!index) return false;
            if (command.kind == ScriptCommand::Kind::delete_collider) {
                editor.remove_collider(*index);
            } else {
                editor.duplicate_collider(*index);
            }
            return true;
        }
        default: return true;
    }
}

}  // namespace

bool set_collider_field(SceneCollider& collider, const std::string& assignment, std::string& key, std::string& error) {
    std::istringstream in(assignment);
    std::string field;
    in >> field;
    SceneCollider draft = collider;
    bool known = false;
    if (!read_field(field, in, draft, known)) {
        error = known ? "the value of " + field + " does not read: \"" + assignment + "\""
                      : "\"" + field + "\" is not a collider field";
        return false;
    }
    // A heightfield needs a grid to be valid: a new one starts flat, as add_collider's does.
    if (draft.collider.shape == ColliderShape::heightfield && draft.collider.heightfield == nullptr) {
        draft.collider.heightfield = default_heightfield();
    }
    key = field == "position" || field == "orientation" ? "transform." + field : field;
    collider = std::move(draft);
    return true;
}

bool run_command(Editor& editor, const ScriptCommand& command, std::string& error) {
    switch (command.kind) {
        case ScriptCommand::Kind::play: editor.play(); return true;
        case ScriptCommand::Kind::pause: editor.pause(); return true;
        case ScriptCommand::Kind::stop: editor.stop(); return true;
        case ScriptCommand::Kind::frames: editor.step(static_cast<std::uint32_t>(command.count)); return true;
        case ScriptCommand::Kind::seek: editor.seek(command.seconds); return true;
        case ScriptCommand::Kind::select: {
            const InstanceUid uid = editor.find(command.text);
            if (uid == 0) {
                error = "no instance is named \"" + command.text + "\"";
                return false;
            }
            editor.select(uid);
            return true;
        }
        case ScriptCommand::Kind::save:
            return command.text.empty() ? editor.save(&error) : editor.save_as(command.text, &error);
        case ScriptCommand::Kind::open:
            if (editor.open(command.text, &error)) return true;
            if (error.empty()) error = editor.status();
            return false;
        case ScriptCommand::Kind::undo:
            if (!editor.undo()) error = "nothing to undo";
            return error.empty();
        case ScriptCommand::Kind::redo:
            if (!editor.redo()) error = "nothing to redo";
            return error.empty();
        case ScriptCommand::Kind::screenshot:
        case ScriptCommand::Kind::quit: return true;
        default: return run_collider_command(editor, command, error);
    }
}

}  // namespace mote::editor

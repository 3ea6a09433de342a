#pragma once
/// Running a script's commands on the editor's model: everything but what
/// needs the window (a screenshot, quit), so that tests drive whole scripts
/// without one and the window runs the very same code.

#include <string>

#include "editor.hpp"
#include "script.hpp"

namespace mote::editor {

/// Runs `command` on `editor`. `frames N` steps N ticks at once; screenshot
/// and quit do nothing here (the window's runner does them). False, with
/// `error` saying why, when the command failed ("no collider is named x").
bool run_command(Editor& editor, const ScriptCommand& command, std::string& error);

/// Sets one field of `collider` from `assignment`, "FIELD VALUE": name,
/// shape, radius, half_height, half_extents X Y Z, kinematic true|false,
/// restitution, static_friction, dynamic_friction, layer, position X Y Z,
/// orientation X Y Z (degrees), motion none|circle|line, motion.center,
/// motion.radius, motion.angular_speed (degrees/s), motion.axis, motion.phase
/// (degrees), motion.from, motion.to, motion.period, motion.ping_pong. Values
/// are taken as they are (the editor shows their problems); false, with
/// `error`, for an unknown field or a value that does not read.
/// `key` is the field's path (the edit's merge key). (run_command's
/// edit_collider also takes the geometry fields, which go through the
/// editor: heightfield.cell_size X Z, heightfield.height_scale F, mesh PATH.)
bool set_collider_field(SceneCollider& collider, const std::string& assignment, std::string& key, std::string& error);

}  // namespace mote::editor

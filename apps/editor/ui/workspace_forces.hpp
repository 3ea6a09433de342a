#pragma once
// Version 7's forces in the Physics tab (workspace_forces.cpp): gravity's
// direction and scale, drag, the emitter's own force fields, the world
// fields it feels, velocity over lifetime and limit velocity.

#include "mote/emitter_desc.hpp"

#include "field_widgets.hpp"

namespace mote::editor::ui {

/// Gravity's direction and scale (when the mode has gravity) and every other module.
void force_modules(Form& form, Forces& forces);
/// One force field's fields under `path` ("physics.forces.fields[2]"), only
/// those its kind, volume and falloff use; `world`: it has a layer.
void force_field_fields(Form& form, const std::string& path, ForceFieldDesc& field, bool world);

}  // namespace mote::editor::ui

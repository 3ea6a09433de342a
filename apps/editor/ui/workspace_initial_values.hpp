#pragma once
// The Spawning tab's initial values per particle (workspace_initial_values.cpp).

#include "mote/emitter_desc.hpp"

#include "field_widgets.hpp"

namespace mote::editor::ui {

/// Rotation, size and colour tint of new particles; paths "instantiation.rotation..." etc.
void initial_values(Form& form, Instantiation& instantiation);

}  // namespace mote::editor::ui

#pragma once
/// A picture of a look's trail in the Render tab: the strip from head (left)
/// to tail (right), its height the width over the trail, its colour and
/// opacity those over the trail, times the particle's colour at birth when
/// the trail inherits it. Drawn with ImGui's draw list; edits nothing.

#include "mote/render/render_desc.hpp"

namespace mote::editor::ui {

void trail_preview(const char* id, const render::RenderDesc& look);

}  // namespace mote::editor::ui

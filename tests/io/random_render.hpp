#pragma once
// Random render settings (RenderDesc, ViewDesc) for round-trip tests, written
// field by field by hand, independently of src/io/fields_render.hpp, so a
// field the formats forget makes the round trips fail.

#include "mote/render/render_desc.hpp"
#include "mote/render/view_desc.hpp"

#include "random_desc.hpp"

namespace mote::io::testing {

/// Every field random (values anywhere, up to 20 keys per curve: read with
/// validate off); enums over all their modes.
render::RenderDesc any_look(Random& r);
/// Every field random; camera angles as an editor gives them (2 decimals of
/// degrees), so that they survive degrees in JSON exactly.
render::ViewDesc any_view(Random& r);

}  // namespace mote::io::testing

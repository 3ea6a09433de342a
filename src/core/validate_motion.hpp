#pragma once
// validate(EmitterDesc)'s checks of version 7's motion authoring
// (validate_motion.cpp).

#include "mote/checker.hpp"
#include "mote/emitter_desc.hpp"

namespace mote::detail {

void check_motion(Checker& c, const EmitterDesc& desc);

}  // namespace mote::detail

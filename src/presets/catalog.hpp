#pragma once
// The catalog compiled from presets/catalog.json: defined in the catalog.cpp
// that src/presets/CMakeLists.txt generates at configure time.

#include <span>

#include "mote/presets/presets.hpp"

namespace mote::presets::detail {

std::span<const Preset> catalog();

}  // namespace mote::presets::detail

#include "mote/presets/presets.hpp"

#include "catalog.hpp"

namespace mote::presets {

std::span<const Preset> all() { return detail::catalog(); }

const Preset* find(std::string_view name) {
    for (const Preset& p : all()) {
        if (p.name == name) return &p;
    }
    return nullptr;
}

std::string_view to_string(Kind kind) { return kind == Kind::emitter ? "emitter" : "scene"; }

}  // namespace mote::presets

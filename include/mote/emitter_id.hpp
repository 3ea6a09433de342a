#pragma once
/// EmitterId: the handle of an emitter instance in a World, apart from
/// world.hpp so that the event records (mote/events.hpp) can name one.

#include <cstdint>

namespace mote {

/// A handle to an emitter instance: an index and a generation, so a stale
/// handle to a destroyed instance is recognised instead of reaching another.
struct EmitterId {
    std::uint32_t index = 0;
    std::uint32_t generation = 0;  ///< 0 is never issued: EmitterId{} is null
    bool is_null() const { return generation == 0; }
    bool operator==(const EmitterId&) const = default;
};

}  // namespace mote

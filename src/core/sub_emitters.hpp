#pragma once
// Sub-emitters' private parts (mote/sub_emitter.hpp): what a parent's links
// need its event log to record, and the scratch of the pass that spawns the
// children (sub_emitter_phase.cpp).

#include <cstdint>
#include <utility>
#include <vector>

namespace mote::detail {

/// The event kinds a parent's links read, recorded even where its desc's
/// `events` block has them off (event_log.hpp's EventLog::needs).
struct SubEmitterNeeds {
    bool deaths = false;  ///< a death link
    bool hits = false;    ///< a collision link: collider hits and pair contacts
    bool any() const { return deaths || hits; }
};

struct EmitterInstance;

/// After a parent's links change: what its event log records for them and
/// whether its pool counts each particle's children (world_sub_emitters.cpp).
void apply_links(EmitterInstance& parent);

/// Scratch of the pass, kept for its memory: a warm step allocates nothing.
struct SubEmitterScratch {
    std::vector<std::uint32_t> births;                         // pool index per spawn index of the window
    std::vector<std::pair<std::uint32_t, std::uint32_t>> ids;  // (particle id, pool index), sorted
};

}  // namespace mote::detail

#pragma once
// One emitter's gameplay events (mote/events.hpp): the step's records, and
// what one update needs to make them. The phases of an update call in here
// (emitter_update.cpp): begin_update_events after spawn, the hits from the
// world contacts, volume_phase after the motion, before_removal wherever the
// dead are about to leave the pool. With every kind off and no volume met,
// each of these returns at once.

#include <cstdint>
#include <span>
#include <vector>

#include "mote/checker.hpp"
#include "mote/events.hpp"

#include "kernels.hpp"
#include "solvers/pair_impulses.hpp"
#include "sub_emitters.hpp"
#include "volume_set.hpp"
#include "world_contacts.hpp"

namespace mote::detail {

struct EmitterInstance;
struct UpdateFrame;
struct UpdateSettings;
struct MotionOutcome;
struct ScratchColumns;

/// The rules of an emitter's `events` block (validate(EmitterDesc)).
void check_events(Checker& c, const EventSettings& events);

/// A dead flag the volume phase sets: the death is already recorded.
inline constexpr std::uint8_t kDeathRecorded = 2;

struct EventLog {
    // The step's records (cleared by begin_step).
    std::vector<HitEvent> hits;
    std::vector<DeathEvent> deaths;
    std::vector<TriggerEvent> triggers;
    std::uint32_t hits_dropped = 0, deaths_dropped = 0, triggers_dropped = 0;
    EmitterId self;
    /// What the instance's sub-emitter links read, recorded whatever the desc
    /// asks; the records the host did not ask for leave after every update
    /// (trim_to_host), so World::events() shows only what the desc asks.
    SubEmitterNeeds needs;
    EventSettings host;  // the desc's own block, as of the update
    /// Where this update's records begin (the sub-emitter pass reads from here).
    std::uint32_t hits_from = 0, deaths_from = 0;

    // The update's.
    EventSettings settings;
    bool local = false;
    Transform frame;
    double time = 0.0;
    float now = 0.0f;
    bool ages = false;
    ColumnRef lifetime;
    std::vector<PlacedVolume> volumes;  // the kill volumes met, and the triggers when reported
    bool watches_triggers = false;      // a trigger volume is in `volumes`
    std::vector<float> sx, sy, sz;      // while `volumes` is not empty: where each particle began (NaN: born in it)
    std::vector<RangeHits> range_hits;  // the free path's hits, per range
    std::vector<PendingHit> pending;    // the substep path's, per particle
    bool pending_on = false;
    PairImpulseLog pair_impulses;     // the substep path's pair contacts, when alone
    float contact_threshold = -1.0f;  // the update's; negative: contacts are off

    void begin_step(EmitterId id);
    void clear();

    void add(HitEvent e);
    void add(DeathEvent e);
    void add(TriggerEvent e);
};

/// After the sub-emitter pass of an update: the records only the links
/// needed, and those past the host's capacity, leave (counted as dropped when
/// the host asked for their kind).
void trim_to_host(EventLog& log);

/// After spawn and the colliders' placement: the update's settings, the
/// volumes met, where the particles begin (`born_from`: the first particle
/// spawned in this update).
void begin_update_events(EmitterInstance& instance, const UpdateFrame& frame, const UpdateSettings& settings,
                         std::uint32_t born_from);

/// The free path's hit recording for collide_free, or null when off.
const HitRecording* hit_recording(EmitterInstance& instance, HitRecording& storage);
/// After collide_free: its hits, range by range, into the step's records.
void take_free_hits(EmitterInstance& instance);
/// After the substeps: each particle's strongest hit, in pool order.
void take_pending_hits(EmitterInstance& instance);

/// The velocity pass's recording of pair contacts for an emitter alone, or
/// null when its contacts are off.
PairImpulseLog* contact_recording(EmitterInstance& instance);

/// An emitter whose particles sit at `offset` in the columns a velocity pass
/// ran over (0 for an emitter alone; a collision group's member's part).
struct ContactMember {
    EmitterInstance* instance = nullptr;
    std::uint32_t offset = 0;
};
/// After a velocity pass: the pair contacts it kept, into the members' logs,
/// layer by layer (a's emitter's event first); x, y, z: the columns.
void take_pair_contacts(const PairImpulseLog& impulses, std::span<const ContactMember> members, const float* x,
                        const float* y, const float* z);

/// The columns of the update's start positions, to move with the particles
/// in the slots of `scratch` left free (the substep path's reorders).
void move_with_particles(EventLog& log, ScratchColumns& scratch);

/// After the motion: kill volumes kill (flagging the dead, setting
/// `motion.dead_left`), triggers report crossings. `flags_valid`: the dead
/// flags of [0, size) were written by this update.
void volume_phase(EmitterInstance& instance, MotionOutcome& motion, bool flags_valid);

/// Before the particles flagged dead leave the pool: their death events,
/// the triggers they leave, and the pending hits kept in step with the pool.
void before_removal(EmitterInstance& instance);

}  // namespace mote::detail

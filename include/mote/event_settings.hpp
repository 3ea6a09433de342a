#pragma once
/// EventSettings: the `events` block of an EmitterDesc, which gameplay
/// events (mote/events.hpp) an emitter records and which volumes it meets.

#include <cstdint>

namespace mote {

/// Most events of one kind an emitter may keep per step.
inline constexpr std::uint32_t kMaxEventCapacity = 1u << 20;

/// An emitter's events: which kinds are recorded, and how many.
struct EventSettings {
    bool hits = false;      ///< particle-collider hits (HitEvent)
    bool deaths = false;    ///< particle deaths (DeathEvent)
    bool triggers = false;  ///< trigger volume enters and leaves (TriggerEvent)
    /// Particle-particle contacts in inter-collisions, the emitter's own and
    /// its collision group's (a HitEvent naming the other particle, in `hits`
    /// with the same capacity and threshold).
    bool contacts = false;
    /// Hits and contacts whose impulse is below this are not recorded (unit: N s = kg m/s, >= 0).
    float hit_impulse_threshold = 0.0f;
    /// Most events of each kind per step; the rest are counted as dropped. (1 .. kMaxEventCapacity)
    std::uint32_t capacity = 1024;
    /// The volumes (mote/volume.hpp) these particles meet: bit k selects
    /// layer k. Unlike the kinds above it acts even with events off: a kill
    /// volume kills whether or not its deaths are reported.
    std::uint32_t volume_mask = 0xffff'ffffu;
    bool operator==(const EventSettings&) const = default;
};

}  // namespace mote

#pragma once
/// Gameplay events: what an emitter's particles did in the last World::step,
/// read through World::events(id) as spans (docs/events.md). Each kind is
/// switched on in the emitter's `events` block, bounded per emitter per step
/// (`capacity`; those that did not fit are counted) and recorded in an order
/// that depends on the scene alone, never on the thread count. Nothing is
/// recorded, and nothing costs, while a kind is off.

#include <cstdint>
#include <span>

#include "mote/collider.hpp"
#include "mote/emitter_id.hpp"
#include "mote/event_settings.hpp"
#include "mote/math.hpp"
#include "mote/volume.hpp"

namespace mote {

/// No particle: a HitEvent's `other_particle` for a collider hit.
inline constexpr std::uint32_t kNoParticle = 0xffff'ffffu;

/// A particle meeting a world collider. Particle-particle contacts will use
/// the same record with a null `collider` and the other particle named.
struct HitEvent {
    vec3 position{0.0f};  ///< the particle's centre where it touched (world space)
    vec3 normal{0.0f};    ///< the surface's, out of it, towards the particle (world space)
    /// The speed the particle closed on the surface with, relative to its
    /// motion, along the normal (unit: m/s, >= 0).
    float normal_speed = 0.0f;
    /// The particle's mass (Collider::mass, 1 kg for particles without a
    /// collider) times the change of its normal velocity (unit: N s, > 0).
    float impulse = 0.0f;
    double time = 0.0;  ///< the emitter's clock at the end of the update (unit: s)
    EmitterId emitter;
    std::uint32_t particle = 0;  ///< the particle's id (ParticleView::id)
    ColliderId collider;         ///< null for a pair contact
    EmitterId other_emitter;     ///< pair contacts: the other particle's emitter
    std::uint32_t other_particle = kNoParticle;
};

enum class DeathCause : std::uint8_t {
    age,          ///< its lifetime ended
    boundary,     ///< it left a boundary whose effect is kill
    kill_volume,  ///< its centre entered a kill volume
};

struct DeathEvent {
    vec3 position{0.0f};  ///< where it was when it died (world space)
    vec3 velocity{0.0f};
    double time = 0.0;  ///< the emitter's clock at the end of the update (unit: s)
    EmitterId emitter;
    std::uint32_t particle = 0;
    DeathCause cause = DeathCause::age;
    VolumeId volume;  ///< kill_volume: the one it entered
};

enum class TriggerChange : std::uint8_t { enter, leave };

struct TriggerEvent {
    vec3 position{0.0f};  ///< the particle's centre at the end of the update (or its death)
    double time = 0.0;
    EmitterId emitter;
    std::uint32_t particle = 0;
    VolumeId volume;
    TriggerChange change = TriggerChange::enter;
};

/// One emitter's events of the last step, valid until the next call that
/// changes the world.
struct EmitterEvents {
    std::span<const HitEvent> hits;
    std::span<const DeathEvent> deaths;
    std::span<const TriggerEvent> triggers;
    std::uint32_t hits_dropped = 0;  ///< over capacity this step
    std::uint32_t deaths_dropped = 0;
    std::uint32_t triggers_dropped = 0;
};

std::string_view to_string(DeathCause cause);
std::string_view to_string(TriggerChange change);

}  // namespace mote

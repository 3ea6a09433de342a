#pragma once
/// Sub-emitters: one emitter's particles spawn particles of another when they
/// are born, when they die and when they hit something (Unity's sub-emitters,
/// Niagara's event handlers). A link joins a parent instance to a child
/// instance of the same world (World::set_sub_emitters; a scene names the
/// child in the parent's "sub_emitters"). The child is an ordinary emitter:
/// it may spawn on its own too, or be a burst of nothing (rate 0) that only
/// its parents feed. The children of a step's events are born at the end of
/// that step, in the parents' event order, so the result is the same for any
/// thread count (docs/physics.md, "Sub-emitters").

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "mote/emitter_id.hpp"
#include "mote/problem.hpp"

namespace mote {

enum class SubEmitterTrigger : std::uint8_t {
    birth,      ///< a parent particle is spawned
    death,      ///< a parent particle dies, of age, a kill boundary or a kill volume
    collision,  ///< a parent particle hits a world collider or its boundary, or touches another particle
};

/// The most particles one event may spawn, and the most links a parent may have.
inline constexpr std::uint32_t kMaxSubEmitterCount = 10'000;
inline constexpr std::uint32_t kMaxSubEmitters = 8;

struct SubEmitterDesc {
    SubEmitterTrigger trigger = SubEmitterTrigger::death;
    /// Children per event: uniform in [count_min, count_max] (0 .. kMaxSubEmitterCount, max >= min).
    std::uint32_t count_min = 10;
    std::uint32_t count_max = 10;
    float probability = 1.0f;  ///< the chance an event spawns at all (0 .. 1)
    /// Children start at the parent's position; they add this fraction of
    /// the parent's velocity to their own initial velocity (finite; 0: none).
    float inherit_velocity = 0.0f;
    bool inherit_color = false;     ///< take the parent's colour tint (Instantiation::color)
    bool inherit_size = false;      ///< take the parent's size multiplier (Instantiation::size)
    bool inherit_rotation = false;  ///< take the parent's rotation angle (Instantiation::rotation)
    /// The most children one parent particle may make over its life, all its
    /// events together (0: no limit). Collisions may repeat; births and deaths happen once.
    std::uint32_t max_per_parent = 0;
    bool operator==(const SubEmitterDesc&) const = default;
};

/// A parent's link to a child instance of the same world.
struct SubEmitterLink {
    EmitterId child;
    SubEmitterDesc settings;
    bool operator==(const SubEmitterLink&) const = default;
};

/// A link as a scene stores it: the child by its scene emitter's name (the
/// first emitter of that name).
struct SceneSubEmitter {
    std::string emitter;
    SubEmitterDesc settings;
    bool operator==(const SceneSubEmitter&) const = default;
};

std::string_view to_string(SubEmitterTrigger trigger);

/// Problems of one link's settings.
std::vector<Problem> validate(const SubEmitterDesc& desc, const std::string& prefix = "");

}  // namespace mote

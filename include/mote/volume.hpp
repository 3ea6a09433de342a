#pragma once
/// Kill and trigger volumes: regions of the world that act on particle
/// centres (World::create_volume). A kill volume removes every particle whose
/// centre enters it (a death event with cause kill_volume); a trigger volume
/// only reports the particles entering and leaving it (mote/events.hpp).
/// Neither pushes anything: particles pass through. An emitter meets the
/// volumes whose layer is in its `events.volume_mask` (every layer by
/// default), whether or not its particles have a collider.

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "mote/math.hpp"
#include "mote/validate.hpp"

namespace mote {

enum class VolumeKind : std::uint8_t {
    kill,     ///< particles whose centre enters it die
    trigger,  ///< particles entering and leaving it are reported
};

/// The shapes of world colliders but the plane, in the volume's own frame.
enum class VolumeShape : std::uint8_t {
    sphere,   ///< a ball of `radius` around the origin
    box,      ///< an oriented box of `half_extents` around the origin
    capsule,  ///< the points within `radius` of the segment from -half_height to +half_height on local y
};

struct VolumeDesc {
    VolumeKind kind = VolumeKind::trigger;
    VolumeShape shape = VolumeShape::box;
    float radius = 0.5f;       ///< sphere, capsule (unit: m, > 0)
    float half_height = 0.5f;  ///< capsule (unit: m, >= 0)
    vec3 half_extents{0.5f};   ///< box (unit: m, each > 0)
    /// Which bit of an emitter's `events.volume_mask` selects it. (0 .. 31)
    std::uint32_t layer = 0;
    bool operator==(const VolumeDesc&) const = default;
};

/// A handle to a volume, as ColliderId is to a collider.
struct VolumeId {
    std::uint32_t index = 0;
    std::uint32_t generation = 0;  ///< 0 is never issued: VolumeId{} is null
    bool is_null() const { return generation == 0; }
    bool operator==(const VolumeId&) const = default;
};

std::string_view to_string(VolumeKind kind);
std::string_view to_string(VolumeShape shape);

/// Every problem in `desc`; the dimensions are checked for its shape only.
std::vector<Problem> validate(const VolumeDesc& desc, const std::string& prefix = "");

/// One volume of a scene: a named desc at a transform.
struct SceneVolume {
    std::string name;  ///< for people and tools; need not be unique
    VolumeDesc volume;
    Transform transform;
    bool operator==(const SceneVolume&) const = default;
};

/// Problems of one scene volume: its desc, a non-finite transform or a non-unit orientation.
std::vector<Problem> validate(const SceneVolume& volume, const std::string& prefix = "");

}  // namespace mote

#pragma once
/// Force fields: accelerations that vary over space, as Unity's force fields,
/// Niagara's vortex, point attraction and curl noise modules and Houdini's
/// POP forces give them. One ForceFieldDesc serves two places:
///  - an emitter's own fields (Forces::fields), placed in the emitter's frame
///    and moving with it;
///  - world force fields (World::create_force_field, a scene's
///    "force_fields"), placed in the world; an emitter feels those whose layer
///    is in its Forces::field_mask.
/// Every field acts on a particle's centre as an acceleration (unit: m/s^2),
/// whatever its mass, inside the field's volume, scaled by its falloff.
/// docs/physics.md gives each kind's formula.

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "mote/math.hpp"
#include "mote/problem.hpp"

namespace mote {

enum class ForceFieldKind : std::uint8_t {
    directional,  ///< `strength` along `direction`: a wind or a gravity zone
    vortex,       ///< swirls about the axis through the origin along `direction`
    attractor,    ///< towards the origin; a negative strength repels
    turbulence,   ///< curl noise: divergence-free, so smoke curls without bunching up
    drag,         ///< slows particles by `strength` times their velocity: a zone of thick air
};

/// Where a field acts, in its own frame.
enum class FieldVolume : std::uint8_t {
    everywhere,  ///< no bound
    sphere,      ///< a ball of `radius` around the origin
    box,         ///< an oriented box of `half_extents` around the origin
    capsule,     ///< within `radius` of the segment from -half_height to +half_height on local y
};

/// How the strength fades from the volume's middle (its centre, or for a
/// capsule its segment) to its surface. q is the normalised distance: 0 at
/// the middle, 1 on the surface (a box's largest axis ratio). Everywhere
/// volumes have no surface and no falloff.
enum class FieldFalloff : std::uint8_t {
    none,    ///< full strength in the whole volume
    linear,  ///< full up to q = falloff_start, then linearly to 0 at q = 1
    smooth,  ///< as linear, eased by smoothstep
};

/// The most fields an emitter may have of its own (validate() enforces it).
inline constexpr std::uint32_t kMaxEmitterFields = 8;
/// The most octaves of turbulence (validate() enforces it).
inline constexpr std::uint32_t kMaxNoiseOctaves = 8;

struct ForceFieldDesc {
    ForceFieldKind kind = ForceFieldKind::attractor;
    /// directional, attractor, vortex (its tangential push): an acceleration
    /// (unit: m/s^2, finite); turbulence: the noise's amplitude (unit: m/s^2);
    /// drag: a rate (unit: 1/s, >= 0).
    float strength = 1.0f;
    /// directional: where it pushes; vortex: the axis, turned right-handed
    /// (finite, non-zero, normalised on use).
    vec3 direction{0.0f, 1.0f, 0.0f};
    /// vortex: acceleration towards the axis; negative pushes out (unit: m/s^2, finite).
    float axis_pull = 0.0f;
    /// vortex: add the centripetal acceleration (tangential speed^2 / distance)
    /// that keeps a particle at its distance from the axis while it swirls.
    bool keep_orbit = true;
    /// attractor: the pull is strength x (1 m / d)^2, Newton's, instead of the
    /// same at every distance d.
    bool inverse_square = false;
    /// attractor: within this distance of the origin the pull falls linearly
    /// to 0 at the centre, so nothing is flung out of the singularity (unit: m, > 0).
    float softening = 0.1f;
    float frequency = 1.0f;  ///< turbulence: the noise's features per metre (unit: 1/m, > 0)
    std::uint32_t octaves =
        1;              ///< turbulence: each doubles the frequency and halves the amplitude (1 .. kMaxNoiseOctaves)
    vec3 scroll{0.0f};  ///< turbulence: the noise pattern's drift (unit: m/s, finite)
    std::uint32_t noise_seed = 0;  ///< turbulence: another seed, another pattern

    FieldVolume volume = FieldVolume::everywhere;
    float radius = 1.0f;       ///< sphere, capsule (unit: m, > 0)
    float half_height = 0.5f;  ///< capsule (unit: m, >= 0)
    vec3 half_extents{1.0f};   ///< box (unit: m, each > 0)
    FieldFalloff falloff = FieldFalloff::none;
    float falloff_start = 0.0f;  ///< linear, smooth: where the fade begins (0 .. 1, below 1)
    /// World fields: which bit of an emitter's Forces::field_mask selects it.
    /// Ignored for an emitter's own fields. (0 .. 31)
    std::uint32_t layer = 0;
    bool operator==(const ForceFieldDesc&) const = default;
};

/// A handle to a world force field, as ColliderId is to a collider.
struct ForceFieldId {
    std::uint32_t index = 0;
    std::uint32_t generation = 0;  ///< 0 is never issued: ForceFieldId{} is null
    bool is_null() const { return generation == 0; }
    bool operator==(const ForceFieldId&) const = default;
};

std::string_view to_string(ForceFieldKind kind);
std::string_view to_string(FieldVolume volume);
std::string_view to_string(FieldFalloff falloff);

/// Every problem in `desc`; only the fields its kind, volume and falloff use are ranged.
std::vector<Problem> validate(const ForceFieldDesc& desc, const std::string& prefix = "");

/// One world force field of a scene: a named desc at a transform.
struct SceneForceField {
    std::string name;  ///< for people and tools; need not be unique
    ForceFieldDesc field;
    Transform transform;
    bool operator==(const SceneForceField&) const = default;
};

/// Problems of one scene force field: its desc, a non-finite transform or a non-unit orientation.
std::vector<Problem> validate(const SceneForceField& field, const std::string& prefix = "");

}  // namespace mote

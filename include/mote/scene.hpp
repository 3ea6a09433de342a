#pragma once
/// A scene as plain data: the world's stepping settings and the emitter
/// instances placed in it, each following its transform, a constant velocity
/// or a simple scripted parent motion. This is what a scene file stores
/// (docs/file-format.md); the core knows nothing of files.
///
/// Units: metres, seconds; angles in radians (files use degrees).

#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "mote/emitter_desc.hpp"
#include "mote/math.hpp"
#include "mote/validate.hpp"
#include "mote/world.hpp"

namespace mote {

/// The world settings a scene stores: WorldDesc's settings (fields, units,
/// ranges and defaults are WorldSettings'), without the host's task system,
/// which belongs to the program that runs the scene, not to the file.
struct SceneWorld : WorldSettings {
    /// Threads the scene asks for (0: as many as the machine runs); empty
    /// leaves WorldDesc's default. Results do not depend on it, only speed.
    std::optional<std::uint32_t> threads;
    bool operator==(const SceneWorld&) const = default;
};

/// The WorldDesc for these settings, driven by `tasks` (may be null).
WorldDesc to_world_desc(const SceneWorld& world, TaskSystem* tasks = nullptr);
/// The settings of `desc`, its task system dropped.
SceneWorld to_scene_world(const WorldDesc& desc);

/// A scripted motion of an instance's parent, evaluated from the scene clock,
/// so that scenes can show moving emitters (local space, inherited velocity)
/// without a game driving them.
struct ParentMotion {
    enum class Type : std::uint8_t {
        none,    ///< the instance stays at its transform with its velocity
        circle,  ///< around `axis` through `center`, at `radius`, `angular_speed`
        line,    ///< from `from` to `to` in `period`, then back (ping_pong) or again
    };
    Type type = Type::none;

    // circle
    vec3 center{0.0f};    ///< (unit: m)
    float radius = 1.0f;  ///< (unit: m, > 0)
    /// Counter-clockwise about `axis` (right-hand rule); the default is a
    /// quarter turn a second, pi/2. (unit: rad/s, finite)
    float angular_speed = 1.5707964f;
    vec3 axis{0.0f, 1.0f, 0.0f};  ///< (non-zero, normalised on use)
    /// Angle at time 0, from the circle's start direction (see evaluate_motion). (unit: rad)
    float phase = 0.0f;

    // line
    vec3 from{0.0f};            ///< position at time 0 (unit: m)
    vec3 to{1.0f, 0.0f, 0.0f};  ///< (unit: m)
    float period = 2.0f;        ///< time from `from` to `to` (unit: s, > 0)
    bool ping_pong = true;      ///< come back to `from`; otherwise jump back and repeat

    bool operator==(const ParentMotion&) const = default;
};

/// One emitter instance of a scene.
struct SceneEmitter {
    std::string name;     ///< for people and tools; need not be unique
    Transform transform;  ///< placement; motion, when set, replaces its position
    vec3 velocity{0.0f};  ///< parent velocity when motion is none (unit: m/s)
    ParentMotion motion;
    /// The emission resource; instances that name the same file share one.
    std::shared_ptr<EmitterDesc> emitter;
    /// The file `emitter` came from, relative to the scene file, with '/'
    /// separators; empty when the emitter is stored inside the scene.
    std::string emitter_path;
    /// Version 7: the emitters this one's particles spawn particles of (mote/sub_emitter.hpp).
    std::vector<SceneSubEmitter> sub_emitters{};

    /// Compares the emitters by value, not by pointer.
    bool operator==(const SceneEmitter& other) const;
};

/// One world collider of a scene (mote/collider.hpp): the level's floors
/// and obstacles. A host moves kinematic ones through the World; a scripted
/// `motion` moves one without a host (apply_collider_motion).
struct SceneCollider {
    std::string name;  ///< for people and tools; need not be unique
    ColliderDesc collider;
    Transform transform;  ///< placement; motion, when set, replaces its position
    /// The same motions as an instance's parent. Only a kinematic collider may
    /// move: a static one jumps from pose to pose, neither pushing nor
    /// carrying the particles it lands on, which is never what a scene means.
    ParentMotion motion;
    /// A mesh collider's file, relative to the scene file, with '/'
    /// separators (the file formats read it; the core only keeps it).
    std::string mesh_path;
    bool operator==(const SceneCollider&) const = default;
};

struct SceneDesc {
    SceneWorld world;
    std::vector<SceneEmitter> emitters;         ///< in creation order
    std::vector<SceneCollider> colliders;       ///< in creation order: the order particles meet them in
    std::vector<SceneVolume> volumes;           ///< kill and trigger volumes (mote/volume.hpp), in creation order
    std::vector<SceneForceField> force_fields;  ///< version 7: world force fields (mote/force_field.hpp)
    bool operator==(const SceneDesc&) const = default;
};

/// Problems in the world settings; paths relative to `prefix` (e.g. "world").
std::vector<Problem> validate(const SceneWorld& world, const std::string& prefix = "");
/// Problems in a motion's parameters; only those its type uses are ranged.
std::vector<Problem> validate(const ParentMotion& motion, const std::string& prefix = "");
/// Problems of one instance except its emitter's: a missing emitter, a
/// non-finite transform or velocity, a non-unit orientation, its motion.
std::vector<Problem> validate_placement(const SceneEmitter& emitter, const std::string& prefix = "");
/// Problems of the emitters taken together: their spawning.max_particles
/// must sum to at most kMaxWorldParticles (path "emitters"); each
/// sub-emitter link (at most kMaxSubEmitters an emitter) has valid settings
/// and names another emitter of the scene, and no links form a cycle.
std::vector<Problem> validate_totals(const SceneDesc& scene);
/// Problems of one collider: its desc, a non-finite transform or a non-unit
/// orientation, its motion (whose type must be none unless it is kinematic).
std::vector<Problem> validate(const SceneCollider& collider, const std::string& prefix = "");
/// Every problem of the scene: world, placements, emitters and their totals,
/// colliders, with paths as in a scene file ("world.fixed_dt",
/// "emitters[2].emitter.spawning.rate", "colliders[0].radius").
std::vector<Problem> validate(const SceneDesc& scene);

/// Where a parent is and how fast it moves at one time.
struct MotionSample {
    vec3 position{0.0f};  ///< (unit: m)
    vec3 velocity{0.0f};  ///< (unit: m/s)
};

/// The parent's position and velocity at scene time `time` (unit: s).
/// none gives `rest_position` and `rest_velocity`. circle starts (phase 0) at
/// center + radius * u, u = normalize(axis x +z), or axis x +x when the axis
/// is within about 25 degrees of z, and turns about the axis. line moves
/// linearly from `from` at time 0; its velocity is the constant slope (a
/// ping-pong reverses it at the ends).
MotionSample evaluate_motion(const ParentMotion& motion, vec3 rest_position, vec3 rest_velocity, double time);

/// A world built from a scene, with one instance per scene emitter in order.
struct BuiltWorld {
    World world;
    std::vector<EmitterId> ids;         ///< ids[k] is scene.emitters[k]; empty when problems
    std::vector<ColliderId> colliders;  ///< colliders[k] is scene.colliders[k]
    std::vector<Problem> problems;      ///< validate(scene); nothing is built unless empty
    std::vector<VolumeId> volumes;      ///< volumes[k] is scene.volumes[k]
};

/// Builds the world: instances stopped, in scene order, sharing the scene's
/// emitter descs (an edit to one shows in every instance), motion applied at
/// time 0.
BuiltWorld build_world(const SceneDesc& scene, TaskSystem* tasks = nullptr);

/// Creates the scene's colliders in `world`, in order (their descs valid:
/// validate(scene) first), those with a motion where it puts them at scene
/// time `time` (unit: s), at rest there. Returns their ids.
std::vector<ColliderId> create_colliders(World& world, const SceneDesc& scene, double time = 0.0);

/// Where a scene collider is at scene time `time`: its transform, with the
/// position its motion gives (the orientation stays the transform's).
Transform collider_pose(const SceneCollider& collider, double time);
/// Creates the scene's volumes in `world`, in order (valid: validate(scene) first).
std::vector<VolumeId> create_volumes(World& world, const SceneDesc& scene);

/// Sub-emitters (mote/sub_emitter.hpp). The index of the first scene emitter
/// named `name`, or std::size_t(-1) when there is none.
std::size_t scene_emitter_named(const SceneDesc& scene, std::string_view name);
/// The links' problems, as validate(scene) reports them: a name that is no
/// emitter's ("emitters[i].sub_emitters[j].emitter"), a link to itself or
/// around a cycle, invalid settings, too many links.
std::vector<Problem> validate_sub_emitters(const SceneDesc& scene);
/// Sets every instance's links (ids[k] is scene.emitters[k], as build_world
/// and io::resume return them); build_world calls it. Returns the problems
/// of links that could not be set (none after validate(scene)).
std::vector<Problem> link_sub_emitters(World& world, const SceneDesc& scene, std::span<const EmitterId> ids);

/// Sets the transform and velocity of every instance whose emitter has a
/// motion, as evaluated at scene time `time` (unit: s). Call it before each
/// World::step; instances without motion are left to the host.
void apply_motion(World& world, const SceneDesc& scene, std::span<const EmitterId> ids, double time);

/// Sets the transform of every collider with a motion to where it is at
/// scene time `step_end` (unit: s): the end of the World::step about to run,
/// so that a kinematic one moves there over that step and gives the
/// particles it touches its velocity. Call it with apply_motion, before each
/// step of dt from `time`, as apply_collider_motion(world, scene, ids, time + dt).
void apply_collider_motion(World& world, const SceneDesc& scene, std::span<const ColliderId> ids, double step_end);

}  // namespace mote

#pragma once
/// EmitterDesc: the emission resource of thesis section 5.3.4, as plain data.
/// Every field has a default that works; files store it, the editor edits it,
/// and any number of emitter instances share one (reference counted).
/// Units: metres, seconds, kilograms; angles in radians (files use degrees).

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "mote/curve.hpp"
#include "mote/event_settings.hpp"
#include "mote/force_field.hpp"
#include "mote/math.hpp"
#include "mote/spawn_mesh.hpp"
#include "mote/value.hpp"

namespace mote {

/// The most particles one emitter may hold (validate() enforces it). At about
/// 40 bytes a particle this is 4 GB, the most a single effect should ask for.
inline constexpr std::uint32_t kMaxParticlesLimit = 100'000'000u;
/// The most particles a scene's emitters may hold together: the sum of their
/// spawning.max_particles (validate(SceneDesc) enforces it), so that a file of
/// a few lines cannot ask for more memory than one maximal effect.
inline constexpr std::uint64_t kMaxWorldParticles = 100'000'000u;

/// Longest emission cycle, playback.duration (unit: s; about 31 years). Keeps
/// the shots of one cycle countable exactly: duration / burst period < 2^53.
inline constexpr float kMaxDuration = 1e9f;
/// Largest playback.time_multiplier: past it one update's emitter time is
/// longer than any lifetime, and the motion is one huge step.
inline constexpr float kMaxTimeMultiplier = 1000.0f;

/// The work of one update of one emitter is bounded whatever its dt, time
/// multiplier and burst period: it walks at most this many emission cycles...
inline constexpr std::uint64_t kMaxCyclesPerUpdate = 100'000;
/// ... and examines at most this many burst shot instants. The emission time
/// past either cap is skipped (not owed to the next update) and reported in
/// EmitterStats::dropped_time, as World::step reports the time the substep
/// cap drops in StepResult::dropped_time.
inline constexpr std::uint64_t kMaxShotsPerUpdate = 100'000;
/// The highest collision group (Collider::collision_group).
inline constexpr std::uint32_t kMaxCollisionGroup = 65'535;

struct Playback {
    bool loop = true;              ///< restart the emission cycle when it reaches duration
    float duration = 5.0f;         ///< one emission cycle, the thesis's max time (unit: s, > 0, <= kMaxDuration)
    float start_delay = 0.0f;      ///< emitter time before the first spawn after play (unit: s, >= 0)
    float time_multiplier = 1.0f;  ///< scales the emitter's clock (0 .. kMaxTimeMultiplier)
    bool start_on_play = true;     ///< World::play() starts this instance
    /// Start as if one whole cycle (duration) had already run: play()
    /// simulates it in steps of kPrewarmStep (version 7).
    bool prewarm = false;
    bool operator==(const Playback&) const = default;
};

enum class SpawnMode : std::uint8_t {
    single,  ///< one shot of `count` particles at the start of each cycle
    burst,   ///< `count` particles every `burst_period`
    flow,    ///< `rate` particles per second, fractions carried over exactly
};

enum class IntervalMode : std::uint8_t {
    none,          ///< always emitting
    intermittent,  ///< on for `on`, off for `off`, repeating
    custom,        ///< alternating on/off durations from `durations`, repeating
};

/// When, inside a cycle, spawning is allowed. The pattern starts at
/// `offset` seconds into itself when the cycle starts.
struct SpawnInterval {
    IntervalMode mode = IntervalMode::none;
    float on = 1.0f;               ///< (unit: s, > 0) intermittent
    float off = 1.0f;              ///< (unit: s, >= 0) intermittent
    std::vector<float> durations;  ///< custom: on, off, on, off... (unit: s, each >= 0, even count, sum > 0)
    float offset = 0.0f;           ///< phase of the pattern at cycle start (unit: s, >= 0)
    bool operator==(const SpawnInterval&) const = default;
};

/// The step prewarm simulates its cycle in (unit: s): a 60 Hz game's frame.
inline constexpr float kPrewarmStep = 1.0f / 60.0f;
/// The most bursts an emitter's list may hold (validate() enforces it).
inline constexpr std::uint32_t kMaxBursts = 32;

/// One entry of Spawning::bursts (Unity's burst list): at `time` into each
/// emission cycle, then `cycles - 1` more times `interval` apart, spawn a
/// count drawn in [count_min, count_max], each shot happening with
/// `probability`. The draws are counter-based on (burst, cycle, shot), so a
/// shot is the same however the time was cut into updates.
struct Burst {
    float time = 0.0f;             ///< into the cycle (unit: s, >= 0)
    std::uint32_t count_min = 10;  ///< (<= kMaxParticlesLimit)
    std::uint32_t count_max = 10;  ///< (>= count_min)
    std::uint32_t cycles = 1;      ///< shots per emission cycle (0: repeat until the cycle ends)
    float interval = 1.0f;         ///< between shots (unit: s, >= 0.0001)
    float probability = 1.0f;      ///< the chance each shot fires (0 .. 1)
    bool operator==(const Burst&) const = default;
};

struct Spawning {
    std::uint32_t max_particles = 10'000;  ///< live particles at most (1 .. kMaxParticlesLimit)
    SpawnMode mode = SpawnMode::flow;
    std::uint32_t count = 10;   ///< single, burst: particles per shot
    float burst_period = 1.0f;  ///< burst: time between shots (unit: s, > 0)
    float rate = 10.0f;         ///< flow: particles per second (>= 0)
    SpawnInterval interval;
    /// Version 7. Particles per metre the emitter moves (its transform's
    /// position, world space), spread along the path it moved this update,
    /// on top of the mode's; fractions carried over (>= 0; 0: off).
    float rate_over_distance = 0.0f;
    /// Version 7. Shots on top of the mode's, at their times in each cycle (at most kMaxBursts).
    std::vector<Burst> bursts{};
    bool operator==(const Spawning&) const = default;
};

struct Lifetime {
    enum class Mode : std::uint8_t { infinite, fixed, random };
    Mode mode = Mode::fixed;
    float value = 1.5f;  ///< fixed (unit: s, > 0)
    float min = 1.0f;    ///< random (unit: s, > 0)
    float max = 2.0f;    ///< random (unit: s, >= min)
    bool operator==(const Lifetime&) const = default;
};

enum class ShapeType : std::uint8_t {
    point,          ///< at the shape's position
    circle,         ///< anywhere on the disc of `radius`, facing `normal`
    ring,           ///< a band of `ring_width` centred on the circle of `radius`
    sphere,         ///< anywhere inside the ball of `radius`
    hollow_sphere,  ///< a shell from `radius - thickness` to `radius`
    box,            ///< anywhere inside a box of `box_size`
    // Version 7:
    cone,  ///< a cone along +y of the shape's orientation: `radius` at its base, opening by `cone_angle` over
           ///< `cone_length`
    line,  ///< a segment of `line_length` along the shape's x axis, centred on its position
    mesh,  ///< a triangle mesh (`mesh`), sampled by area on its surface, or inside it for volume
};

/// Which part of the shape particles start on (version 7; Unity's "emit from").
enum class EmitFrom : std::uint8_t {
    volume,   ///< anywhere inside (a disc's area, a line's length, a mesh's inside)
    surface,  ///< on its surface: a sphere's shell, a box's faces, a cone's side, a disc's rim
    edge,     ///< on its edges: a box's twelve edges, a disc's or cone base's rim, a mesh's triangle edges
};

/// A mesh spawn shape's triangles (ShapeType::mesh), in the shape's frame.
struct MeshShape {
    /// The file (OBJ, PLY, glTF 2), relative to the folder of the file naming
    /// it; io reads it into `geometry`. Empty when geometry was given directly.
    std::string path;
    std::shared_ptr<const SpawnMesh> geometry;
    float scale = 1.0f;  ///< multiplies the file's coordinates (> 0)
    /// Equal paths and scales, and geometry that is the same object or has the same content.
    bool operator==(const MeshShape& other) const;
};

/// Where new particles appear, relative to the emitter's transform.
struct SpawnShape {
    ShapeType type = ShapeType::point;
    vec3 position{0.0f};                       ///< centre (unit: m)
    quat orientation{1.0f, 0.0f, 0.0f, 0.0f};  ///< orients the box (spheres are symmetric)
    vec3 normal{0.0f, 1.0f, 0.0f};             ///< circle and ring: the disc's normal (non-zero)
    float radius = 1.0f;                       ///< circle, ring, sphere, hollow sphere (unit: m, > 0)
    float ring_width = 0.2f;                   ///< ring: band width (unit: m, 0 .. 2 radius)
    float thickness = 0.2f;                    ///< hollow sphere: shell thickness (unit: m, 0 .. radius)
    vec3 box_size{1.0f};                       ///< box: full edge lengths (unit: m, each >= 0)
    // Version 7:
    EmitFrom emit_from = EmitFrom::volume;  ///< the part of the shape sampled
    float cone_angle = 0.43633232f;         ///< cone: half-angle of its opening (unit: rad, 0 .. 90 degrees exclusive)
    float cone_length = 1.0f;               ///< cone: height of its volume (unit: m, >= 0; 0: its base only)
    float line_length = 1.0f;               ///< line: (unit: m, >= 0)
    MeshShape mesh{};                       ///< mesh: the triangles
    bool operator==(const SpawnShape&) const = default;
};

/// The velocity a particle starts with, in the emitter's frame.
struct InitialVelocity {
    enum class Mode : std::uint8_t {
        none,      ///< starts at rest (before inherited velocity)
        fixed,     ///< `fixed`
        per_axis,  ///< `per_axis`: x, y, z each fixed or random
        /// Version 7: `speed` along the shape's direction at the spawn point
        /// (its surface normal; a cone's side line; +y of a point or a line).
        along_shape,
    };
    Mode mode = Mode::fixed;
    vec3 fixed{0.0f, 2.0f, 0.0f};  ///< (unit: m/s)
    Vec3Value per_axis{FloatValue::random(-1.0f, 1.0f), FloatValue::fixed(2.0f),
                       FloatValue::random(-1.0f, 1.0f)};  ///< (unit: m/s)
    // Version 7:
    FloatValue speed = FloatValue::fixed(2.0f);  ///< along_shape (unit: m/s, finite)
    /// Blends the direction towards a random one (Unity's "randomize direction"): 0 keeps it, 1 is fully random (0 ..
    /// 1).
    float randomize = 0.0f;
    /// Blends the direction towards the one from the shape's centre (Unity's "spherize direction") (0 .. 1).
    float spherize = 0.0f;
    bool operator==(const InitialVelocity&) const = default;
};

/// A particle's spin (version 7): an angle stored per particle only when
/// enabled. Billboards turn in the screen's plane, meshes about the look's
/// spin axis (RenderDesc's orientation).
struct Rotation {
    bool enabled = false;
    FloatValue angle = FloatValue::fixed(0.0f);             ///< at birth (unit: rad; files: degrees)
    FloatValue angular_velocity = FloatValue::fixed(0.0f);  ///< at birth (unit: rad/s; files: degrees/s)
    Curve over_lifetime{};  ///< multiplies the angular velocity over age / lifetime (finite values); empty: 1
    bool operator==(const Rotation&) const = default;
};

/// A size multiplier per particle (version 7), times the look's scale; stored only when enabled.
struct InitialSize {
    bool enabled = false;
    FloatValue value = FloatValue::fixed(1.0f);  ///< (> 0)
    bool operator==(const InitialSize&) const = default;
};

/// A colour tint per particle (version 7), times the look's colour and
/// opacity: between `min` and `max` by one uniform draw (Unity's "random
/// between two colours"); stored only when enabled.
struct InitialColor {
    bool enabled = false;
    vec4 min{1.0f};  ///< linear RGBA (each 0 .. 1)
    vec4 max{1.0f};  ///< linear RGBA (each 0 .. 1)
    bool operator==(const InitialColor&) const = default;
};

struct Instantiation {
    Lifetime lifetime;
    SpawnShape shape;
    InitialVelocity velocity;
    Rotation rotation{};   ///< version 7
    InitialSize size{};    ///< version 7
    InitialColor color{};  ///< version 7
    bool operator==(const Instantiation&) const = default;
};

enum class SimulationSpace : std::uint8_t {
    local,   ///< particles live in the emitter's frame and follow its transform
    global,  ///< particles live in the world once spawned
};

struct Space {
    SimulationSpace space = SimulationSpace::global;
    bool inherit_velocity = false;  ///< add the parent's velocity to new particles
    float inherit_factor = 1.0f;    ///< fraction of the parent's velocity inherited (0 .. 1 usual, finite)
    bool operator==(const Space&) const = default;
};

enum class ForceMode : std::uint8_t { none, gravity, wind, gravity_and_wind };

/// Air resistance (version 7): a = -(linear + quadratic |v|) v. With
/// `by_radius` both are per unit of cross-section over mass, pi r^2 / m (the
/// collider's radius and mass), so big light particles slow the most.
struct Drag {
    float linear = 0.0f;     ///< (unit: 1/s, >= 0; by_radius: kg/(m^2 s))
    float quadratic = 0.0f;  ///< (unit: 1/m, >= 0; by_radius: kg/m^3)
    bool by_radius = false;
    bool operator==(const Drag&) const = default;
};

/// Velocity over lifetime (version 7; Unity's module): added to the motion,
/// not to the stored velocity, so it steers without accumulating.
/// position += (v * speed_modifier(t) + linear * linear_curve(t)) dt, t = age / lifetime.
struct VelocityOverLifetime {
    bool enabled = false;
    vec3 linear{0.0f};       ///< (unit: m/s, finite)
    Curve linear_curve{};    ///< multiplies `linear` (finite values); empty: 1
    bool local = false;      ///< `linear` in the emitter's frame instead of the world's
    Curve speed_modifier{};  ///< multiplies the particle's own velocity in the motion (finite values); empty: 1
    bool operator==(const VelocityOverLifetime&) const = default;
};

/// Limit velocity over lifetime (version 7): speeds above speed x
/// over_lifetime(t) lose `dampen` of the excess each 1/60 s (the same decay
/// at any step: 1 - (1 - dampen)^(60 dt)); dampen 1 clamps at once.
struct LimitVelocity {
    bool enabled = false;
    float speed = 5.0f;     ///< (unit: m/s, >= 0)
    Curve over_lifetime{};  ///< multiplies `speed` (values >= 0); empty: 1
    float dampen = 1.0f;    ///< (0 .. 1)
    bool operator==(const LimitVelocity&) const = default;
};

/// Accelerations: they move every particle the same, whatever its mass.
struct Forces {
    ForceMode mode = ForceMode::gravity;
    float gravity = 9.81f;  ///< magnitude (unit: m/s^2, finite)
    vec3 wind{0.0f};        ///< (unit: m/s^2, finite)
    // Version 7:
    vec3 gravity_direction{0.0f, -1.0f, 0.0f};  ///< world space (finite, non-zero, normalised on use)
    float gravity_scale = 1.0f;                 ///< multiplies gravity (finite)
    Drag drag{};
    std::vector<ForceFieldDesc> fields{};     ///< the emitter's own fields, in its frame (at most kMaxEmitterFields)
    std::uint32_t field_mask = 0xffff'ffffu;  ///< world force fields felt: bit k selects layer k
    VelocityOverLifetime velocity_over_lifetime{};
    LimitVelocity limit_velocity{};
    bool operator==(const Forces&) const = default;
};

enum class BoundaryType : std::uint8_t { none, plane, sphere, box };
enum class BoundaryEffect : std::uint8_t {
    contain,  ///< bounce back inside with `restitution`
    kill,     ///< particles that leave die
};

/// The space particles are kept in. Expressed in the simulation space: the
/// emitter's frame for local emitters, the world for global ones.
/// Boundaries act only on particles that have a collider, as in the thesis.
struct Boundary {
    BoundaryType type = BoundaryType::none;
    BoundaryEffect effect = BoundaryEffect::contain;
    float restitution = 0.8f;             ///< contain: normal speed kept after a bounce (0 .. 1)
    vec3 plane_normal{0.0f, 1.0f, 0.0f};  ///< plane: inside is dot(n, p) >= distance (non-zero, normalised on use)
    float plane_distance = 0.0f;          ///< plane: (unit: m)
    vec3 sphere_center{0.0f};             ///< sphere: (unit: m)
    float sphere_radius = 10.0f;          ///< sphere: (unit: m, > 0)
    vec3 box_min{-10.0f};                 ///< box: (unit: m)
    vec3 box_max{10.0f};                  ///< box: (unit: m, > box_min on every axis)
    /// contain: Coulomb friction of the walls, combined with the particle's
    /// own coefficients by the geometric mean as a world collider's are
    /// (docs/physics.md). Frictionless by default, as before version 3.
    /// (>= 0; dynamic <= static)
    float static_friction = 0.0f;
    float dynamic_friction = 0.0f;
    bool operator==(const Boundary&) const = default;
};

enum class ColliderType : std::uint8_t {
    none,    ///< no collisions, boundaries ignore the particle
    point,   ///< radius 0; pairs touch within `point_contact_distance`
    sphere,  ///< a ball of `radius`
};

struct Collider {
    ColliderType type = ColliderType::none;
    FloatValue mass = FloatValue::fixed(1.0f);         ///< (unit: kg, > 0)
    FloatValue radius = FloatValue::fixed(0.1f);       ///< sphere (unit: m, > 0)
    FloatValue restitution = FloatValue::fixed(0.8f);  ///< (0 .. 1)
    bool inter_collisions = false;                     ///< particles of this emitter collide with each other
    /// Two point colliders closer than this count as touching: points of zero
    /// size "barely collide" (thesis 5.2.1). (unit: m, >= 0)
    float point_contact_distance = 0.001f;
    /// The world colliders (mote/collider.hpp) these particles collide with:
    /// bit k selects the colliders of layer k. Every layer by default.
    std::uint32_t layer_mask = 0xffff'ffffu;
    /// The particles' friction against world colliders, combined with the
    /// surface's coefficients by the geometric mean (docs/physics.md). (>= 0;
    /// dynamic <= static)
    float static_friction = 0.6f;
    float dynamic_friction = 0.5f;
    /// The same coefficients act between two particles of the emitter in
    /// inter-collisions, so a pile keeps its slope instead of spreading flat.
    /// Files of version 2 and older had no friction between particles and
    /// read with this off.
    bool friction_between_particles = true;
    /// Emitters of one collision group (any value but 0) collide with each
    /// other's particles as with their own: one broad phase and one set of
    /// passes over all of them, with the world's quality settings
    /// (docs/physics.md, "Collision groups"). 0: only with its own. Needs
    /// inter_collisions and the global simulation space. (0 .. kMaxCollisionGroup)
    std::uint32_t collision_group = 0;
    bool operator==(const Collider&) const = default;
};

struct Physics {
    Forces forces;
    Boundary boundary;
    Collider collider;
    bool operator==(const Physics&) const = default;
};

struct EmitterDesc {
    Playback playback;
    Spawning spawning;
    Instantiation instantiation;
    Space space;
    Physics physics;
    EventSettings events;    ///< gameplay events and volumes (mote/events.hpp); off by default
    std::uint64_t seed = 1;  ///< keys the emitter's random stream
    bool operator==(const EmitterDesc&) const = default;
};

/// The plane normal for the editor's yaw and pitch (radians): pitch tilts the
/// normal away from +y, yaw turns that tilt about +y starting from +z. A floor
/// (normal +y) is pitch 0, where yaw has no effect (the thesis's gimbal lock).
vec3 plane_normal_from_yaw_pitch(float yaw, float pitch);
/// Inverse of plane_normal_from_yaw_pitch for a non-zero normal: {yaw, pitch}.
struct YawPitch {
    float yaw;
    float pitch;
};
YawPitch yaw_pitch_from_plane_normal(vec3 normal);

}  // namespace mote

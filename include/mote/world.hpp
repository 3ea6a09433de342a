#pragma once
/// The World: emitter instances, stepping and the scene's playback.

#include <cstdint>
#include <memory>
#include <span>
#include <string_view>
#include <vector>

#include "mote/collider.hpp"
#include "mote/emitter_desc.hpp"
#include "mote/emitter_id.hpp"
#include "mote/events.hpp"
#include "mote/force_field.hpp"
#include "mote/particles.hpp"
#include "mote/stats.hpp"
#include "mote/sub_emitter.hpp"
#include "mote/validate.hpp"
#include "mote/volume.hpp"
#include "mote/world_state.hpp"

namespace mote {

class TaskSystem;
class TraceRecorder;  // mote/trace.hpp

/// How World::step turns the host's frame time into physics updates
/// (thesis 5.4.1, Figures 38 to 40).
enum class UpdateMode : std::uint8_t {
    engine_par,       ///< one update with the raw frame dt
    fixed_update,     ///< whole fixed steps accumulated, consumed as one update of their sum
    fixed_time_step,  ///< one update of fixed_dt per whole fixed step accumulated
};

/// How an instance's bounds are computed (thesis 5.4.2).
enum class BoundsMethod : std::uint8_t {
    exact,         ///< min and max over every particle's position and radius
    max_distance,  ///< a cube of the max distance around the emitter: cheaper, looser
};

enum class SolverKind : std::uint8_t {
    reference,  ///< the thesis's all-pairs loop, sequential; the oracle for faster solvers
    grid,  ///< a grid of rows inside each emitter, pairs listed once per build and solved layer parity by layer parity
};

/// How one inter-collision pass applies its corrections.
enum class CollisionScheme : std::uint8_t {
    gauss_seidel,  ///< each pair corrects positions and velocities at once: later pairs see earlier ones
    jacobi,        ///< every pair sees the state before the pass; corrections are averaged, then applied
};

std::string_view to_string(UpdateMode mode);
std::string_view to_string(BoundsMethod method);
std::string_view to_string(SolverKind kind);
std::string_view to_string(CollisionScheme scheme);
std::string_view to_string(PlaybackState state);

/// How a world steps: the settings a scene file stores (mote/scene.hpp's
/// SceneWorld adds only the threads it asks for), with the ranges that
/// validate() enforces. One struct for both, so they cannot drift apart.
struct WorldSettings {
    UpdateMode update_mode = UpdateMode::fixed_time_step;
    float fixed_dt = 1.0f / 60.0f;  ///< fixed_update and fixed_time_step (unit: s, (0, 1])
    /// Most fixed steps one World::step may consume; the rest of a slow
    /// frame's time is dropped so a slow frame cannot spiral. (1 .. 1000)
    std::uint32_t max_substeps = 8;
    SolverKind solver = SolverKind::grid;
    /// Quality: inter-collision passes per substep, each followed by the
    /// boundary. More passes settle piles with less overlap (docs/benchmarks.md
    /// measures how much). The reference solver is always Gauss-Seidel. (1 .. 64)
    std::uint32_t collision_iterations = 2;
    /// Quality: emitters with inter-collisions integrate, collide and bounce
    /// this many times per update, each over an equal share of its dt (spawning
    /// and ageing stay once per update). Small steps let a pile push back
    /// before gravity compresses it: per millisecond they settle piles far
    /// better than more iterations (docs/benchmarks.md). (1 .. 64)
    std::uint32_t collision_substeps = 8;
    /// Fast pairs: detection is discrete, so two particles closing faster
    /// than 2 (r_a + r_b) x substeps / dt can pass through each other between
    /// two substeps. An update whose fastest particles could (two of them
    /// head-on, at its fastest speed each) takes more substeps than
    /// collision_substeps, enough for those to meet, at most this many
    /// (EmitterStats::substeps and safe_closing_speed report what it took).
    /// At or below collision_substeps: never more. Files of version 2 and
    /// older read with 1. (1 .. 64)
    std::uint32_t max_collision_substeps = 64;
    CollisionScheme collision_scheme = CollisionScheme::gauss_seidel;
    BoundsMethod bounds_method = BoundsMethod::exact;
    /// Contacts closing slower than this do not bounce: restitution is taken
    /// as 0, so particles resting on each other or on a boundary settle instead
    /// of jittering from the speed gravity adds every update (Box2D's and
    /// PhysX's bounce threshold). 0 bounces everything. (unit: m/s, >= 0)
    float restitution_threshold = 0.25f;
    /// A deep overlap that a contact had at the start of a substep, such as
    /// particles spawned into each other, is pushed apart at most this fast,
    /// without turning into speed (Unity's "max depenetration velocity";
    /// docs/physics.md). (unit: m/s, > 0)
    float max_depenetration_speed = 10.0f;
    bool operator==(const WorldSettings&) const = default;
};

/// A world: its settings and the threads that run it.
struct WorldDesc : WorldSettings {
    /// The host's job system. Not owned; must outlive the world. When null,
    /// the world runs a ThreadPool of `threads` threads of its own.
    TaskSystem* tasks = nullptr;
    /// Threads for the world's own pool when `tasks` is null, the calling
    /// thread included (1 runs everything on it; 0 takes the machine's
    /// count). (0 .. 256)
    std::uint32_t threads = 1;
};

/// Problems in a WorldDesc, as validate(EmitterDesc) reports them.
std::vector<Problem> validate(const WorldDesc& desc, const std::string& prefix = "");

/// What one World::step did.
struct StepResult {
    std::uint32_t updates = 0;    ///< physics updates run
    double simulated_time = 0.0;  ///< sum of their dts (unit: s)
    double dropped_time = 0.0;    ///< frame time discarded by the substep cap (unit: s)
};

/// Threads: a World is used from one thread at a time; none of its functions
/// may run while another runs, step() included. step() does its parallel work
/// through the TaskSystem and returns when it is all done. Separate Worlds
/// share nothing and may step on separate threads at once. A shared
/// EmitterDesc is read during step(): edit it only between steps (an edit
/// during a step is a data race); instances pick an edit up at their next
/// update. A ParticleView or a stats reference stays valid until the next call
/// that changes the world (a step, a restore, creating or destroying an instance).
class World {
public:
    explicit World(const WorldDesc& desc = {});
    ~World();
    World(World&&) noexcept;
    World& operator=(World&&) noexcept;
    World(const World&) = delete;
    World& operator=(const World&) = delete;

    const WorldDesc& desc() const;
    /// Changes the stepping settings; particles are kept. Invalid settings
    /// are refused and reported.
    std::vector<Problem> set_desc(const WorldDesc& desc);

    // Instances ------------------------------------------------------------

    /// Adds an instance of `desc`, stopped. Several instances may share one
    /// desc; edits to it take effect at their next update.
    EmitterId create_emitter(std::shared_ptr<EmitterDesc> desc, const Transform& transform = {});
    void destroy_emitter(EmitterId id);
    bool is_valid(EmitterId id) const;
    /// Live instances in creation order.
    std::vector<EmitterId> emitters() const;

    std::shared_ptr<EmitterDesc> emitter_desc(EmitterId id) const;
    /// Points the instance at another desc, keeping its particles.
    void set_emitter_desc(EmitterId id, std::shared_ptr<EmitterDesc> desc);
    /// Problems of the instance's desc as of its last update. While its desc
    /// is invalid an instance keeps simulating with the last valid one.
    std::span<const Problem> emitter_problems(EmitterId id) const;

    /// Set by the host every frame: they drive local space and inherited velocity.
    void set_transform(EmitterId id, const Transform& transform);
    void set_velocity(EmitterId id, vec3 velocity);
    Transform transform(EmitterId id) const;
    vec3 velocity(EmitterId id) const;

    // World colliders (mote/collider.hpp) --------------------------------

    /// Adds a collider at `transform`. An invalid desc or transform is
    /// refused: the id is null and `problems` (when given) says why.
    ColliderId create_collider(const ColliderDesc& desc, const Transform& transform = {},
                               std::vector<Problem>* problems = nullptr);
    void destroy_collider(ColliderId id);
    bool is_valid(ColliderId id) const;
    /// Live colliders in creation order: the order particles meet them in.
    std::vector<ColliderId> colliders() const;
    const ColliderDesc& collider_desc(ColliderId id) const;
    /// Replaces the collider's desc; an invalid one is refused and reported.
    std::vector<Problem> set_collider_desc(ColliderId id, const ColliderDesc& desc);
    /// Where the collider is at the end of the next step. A kinematic one
    /// moves there from where it was over the step (its motion pushes and
    /// carries particles); a static one is simply there.
    void set_collider_transform(ColliderId id, const Transform& transform);
    Transform collider_transform(ColliderId id) const;

    // Kill and trigger volumes (mote/volume.hpp), world_volumes.cpp -------

    /// Adds a volume at `transform`; an invalid desc or transform is refused
    /// (null id, `problems` says why). Moved by set_volume_transform, a
    /// volume sweeps from its old pose to the new one over the next step.
    VolumeId create_volume(const VolumeDesc& desc, const Transform& transform = {},
                           std::vector<Problem>* problems = nullptr);
    void destroy_volume(VolumeId id);
    bool is_valid(VolumeId id) const;
    std::vector<VolumeId> volumes() const;  ///< in creation order
    const VolumeDesc& volume_desc(VolumeId id) const;
    std::vector<Problem> set_volume_desc(VolumeId id, const VolumeDesc& desc);
    void set_volume_transform(VolumeId id, const Transform& transform);
    Transform volume_transform(VolumeId id) const;

    // World force fields (mote/force_field.hpp), world_force_fields.cpp ---

    /// Adds a force field at `transform`; an invalid desc or transform is
    /// refused (null id, `problems` says why). Emitters feel it from the next
    /// step on, those whose Forces::field_mask has its layer.
    ForceFieldId create_force_field(const ForceFieldDesc& desc, const Transform& transform = {},
                                    std::vector<Problem>* problems = nullptr);
    void destroy_force_field(ForceFieldId id);
    bool is_valid(ForceFieldId id) const;
    std::vector<ForceFieldId> force_fields() const;  ///< in creation order
    const ForceFieldDesc& force_field_desc(ForceFieldId id) const;
    std::vector<Problem> set_force_field_desc(ForceFieldId id, const ForceFieldDesc& desc);
    void set_force_field_transform(ForceFieldId id, const Transform& transform);
    Transform force_field_transform(ForceFieldId id) const;

    // Sub-emitters (mote/sub_emitter.hpp), world_sub_emitters.cpp ---------

    /// Replaces `parent`'s links. Refused (problems returned, nothing
    /// changed) for a stale id, a child that is not an instance of this
    /// world, a link to itself or a cycle of links, invalid settings, or more
    /// than kMaxSubEmitters links.
    std::vector<Problem> set_sub_emitters(EmitterId parent, std::vector<SubEmitterLink> links);
    std::span<const SubEmitterLink> sub_emitters(EmitterId parent) const;

    // Playback -------------------------------------------------------------

    void play(EmitterId id);  ///< from stopped: start over; from paused: resume
    void pause(EmitterId id);
    void stop(EmitterId id);     ///< clears particles and time
    void restart(EmitterId id);  ///< stop, then play
    PlaybackState state(EmitterId id) const;

    /// Scene play: starts the instances set to start on play and resumes paused ones.
    void play();
    void pause();  ///< pauses every playing instance
    void stop();   ///< stops every instance

    // Simulation -----------------------------------------------------------

    /// Advances the world by the host's frame time (unit: s, >= 0).
    StepResult step(float dt);

    const EmitterStats& stats(EmitterId id) const;

    /// Records every following step into `recorder` (mote/trace.hpp) until
    /// stop_trace: its slices are cleared and its clock starts now. Not
    /// owned; it must outlive the trace. Tracing reads the clock and nothing
    /// else of the simulation, so the state's bits do not change; a step
    /// allocates only if the recorder runs out of its reserved room. Off, a
    /// trace costs one branch per emitter update and a few per step.
    void start_trace(TraceRecorder& recorder);
    void stop_trace();  ///< the recorder keeps the slices of the steps before
    bool tracing() const;
    ParticleView particles(EmitterId id) const;
    /// The instance's gameplay events of the last step (mote/events.hpp), as
    /// its desc's `events` block asks; valid as a ParticleView is.
    EmitterEvents events(EmitterId id) const;

    /// A hash of everything that decides the future: every particle's state,
    /// every random stream, clocks and accumulators. Equal hashes after equal
    /// inputs prove determinism.
    std::uint64_t state_hash() const;

    /// Everything needed to resume this world bit for bit.
    WorldState capture_state() const;
    /// Replaces every instance by those in `state` (new EmitterIds, returned
    /// in the state's order) and puts the world's colliders back where the
    /// state has them (their descs and ids stay; a state without collider
    /// poses leaves them as they are). Problems are reported and nothing
    /// changes if the state is inconsistent (columns of different sizes, a
    /// null desc) or holds poses for another number of colliders.
    std::vector<Problem> restore_state(const WorldState& state, std::vector<EmitterId>* ids = nullptr);

    struct Impl;
    /// For the diagnostics in mote/diagnostics.hpp.
    const Impl& impl_for_diagnostics() const { return *impl_; }

private:
    std::unique_ptr<Impl> impl_;
};

}  // namespace mote

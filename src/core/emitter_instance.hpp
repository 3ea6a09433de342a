#pragma once
// One emitter instance: its handle to the shared desc, the host's transform
// and velocity, playback, random stream, particles and statistics. The
// update in emitter_update.cpp runs the phases of one physics update over it.

#include <cstdint>
#include <memory>
#include <vector>

#include "mote/emitter_desc.hpp"
#include "mote/stats.hpp"
#include "mote/trace.hpp"
#include "mote/validate.hpp"
#include "mote/world.hpp"

#include "event_log.hpp"
#include "forces.hpp"
#include "particle_pool.hpp"
#include "solvers/pool_reorder.hpp"
#include "solvers/solver.hpp"
#include "spawn_shape.hpp"
#include "sub_emitters.hpp"
#include "trace_marks.hpp"
#include "world_colliders.hpp"
#include "world_contacts.hpp"

namespace mote::detail {

/// Per-particle scratch of the updates with inter-collisions: the positions
/// predicted for the substep (moved with the particles by a solver's
/// reorder), and for the substep only what moved them without motion and
/// which walls they touched.
struct ContactScratch {
    std::vector<float> sx, sy, sz;
    std::vector<float> tx, ty, tz;
    std::vector<std::uint32_t> hits;     // cleared by every substep's predict: never moved with the particles
    std::vector<PlacedCollider> placed;  // the world colliders over the current substep
    /// Makes room for `capacity` particles (contents are rewritten every substep).
    void fit(std::uint32_t capacity);
};

struct EmitterInstance {
    std::shared_ptr<EmitterDesc> desc;  // shared and editable by the host
    EmitterDesc active;                 // the last valid version of *desc, the one simulated
    bool has_active = false;
    EmitterDesc rejected;  // the last invalid version seen, so it is validated once
    std::vector<Problem> problems;

    std::uint64_t stream_key = 0;  // desc.seed mixed with the instance's creation ordinal
    std::uint64_t ordinal = 0;

    Transform transform;
    vec3 velocity{0.0f};

    PlaybackState state = PlaybackState::stopped;
    double clock = 0.0;            // emitter time since play (unit: s)
    double flow_carry = 0.0;       // fraction of a flow particle owed
    std::uint64_t next_spawn = 0;  // spawn index of the next particle: the random stream's position
    // Rate over distance (version 7): the fraction of a particle owed, and
    // where the transform was at the end of the last update (none before the
    // first update after play).
    double distance_carry = 0.0;
    vec3 last_position{0.0f};
    bool has_last_position = false;
    MeshTable spawn_mesh;  // a mesh shape's sampling tables, built when the desc is accepted

    ParticlePool pool;
    std::vector<std::uint8_t> dead;  // scratch: flags of the current update
    ContactScratch contacts;
    ForceScratch forces;  // this update's fields, in the simulation space (forces.hpp)
    PoolReorder reorder;
    std::unique_ptr<Solver> solver;
    std::vector<PlacedCollider> placed;  // the world colliders of the current update
    ColliderGrid collider_grid;          // over `placed`
    WorldContactScratch world_contacts;
    EventLog events;  // gameplay events of the last step (event_log.hpp)
    // Sub-emitters (sub_emitter_phase.cpp): this instance's links as a parent,
    // the first spawn index its birth links have not seen yet, and scratch.
    std::vector<SubEmitterLink> links;
    std::uint64_t birth_mark = 0;
    SubEmitterScratch sub;
    EmitterStats stats;
    TraceMark trace;  // its last update's times, while the world traces (trace_marks.hpp)
};

struct UpdateSettings {
    BoundsMethod bounds_method = BoundsMethod::exact;
    float restitution_threshold = 0.0f;
    float max_depenetration_speed = 10.0f;
    std::uint32_t collision_iterations = 1;
    std::uint32_t collision_substeps = 1;
    std::uint32_t max_collision_substeps = 1;
    CollisionScheme collision_scheme = CollisionScheme::gauss_seidel;
    TaskSystem* tasks = nullptr;                  // never null
    const ColliderSet* colliders = nullptr;       // the world's; null when it has none
    StepSpan span;                                // the part of the step this update covers
    const VolumeSet* volumes = nullptr;           // the world's kill and trigger volumes; null when it has none
    const ForceFieldSet* force_fields = nullptr;  // the world's force fields; null when it has none
    bool trace = false;                           // the world traces: finish the update with a TraceMark
    std::uint32_t worker = kTraceStepThread;      // the TaskSystem worker of a small job, for the trace
};

/// Brings `active` up to date with the shared desc: validates it, applies the
/// column and max-particle changes. Called at the start of every update.
void sync_desc(EmitterInstance& instance);

/// One physics update of `dt` seconds of world time.
void update_emitter(EmitterInstance& instance, float dt, const UpdateSettings& settings);

/// Statistics that do not need an update (alive count, parent, state).
void refresh_passive_stats(EmitterInstance& instance);

void play(EmitterInstance& instance);

/// The most updates prewarm runs (Playback::prewarm): 100000 steps of
/// kPrewarmStep, about 28 minutes of emitter time at multiplier 1. A longer
/// cycle is prewarmed for this long only, so play() stays bounded.
inline constexpr std::uint64_t kMaxPrewarmSteps = 100'000;

/// After play() from stopped, with prewarm on: whole updates of kPrewarmStep
/// (the same update as a step's) until the clock has run the start delay
/// and one duration, at most kMaxPrewarmSteps. The caller synced the desc.
/// Returns the updates run.
std::uint64_t prewarm(EmitterInstance& instance, const UpdateSettings& settings);
void pause(EmitterInstance& instance);
void stop(EmitterInstance& instance);

/// The stored lifetime, inverse mass, radius and restitution constants
/// (used where the column is not stored).
float constant_lifetime(const EmitterDesc& desc);
float constant_inv_mass(const EmitterDesc& desc);
float constant_radius(const EmitterDesc& desc);
float constant_restitution(const EmitterDesc& desc);

}  // namespace mote::detail

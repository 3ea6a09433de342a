#pragma once
// Emitters that share a collision group (Collider::collision_group) collide
// with each other's particles: for one update their particles are gathered
// into one set of columns, which one broad phase and one set of pair passes
// serve, while each member's own passes (forces, boundary, world colliders)
// run over its part of those columns with its own settings. The group keeps
// only scratch between updates, so nothing of it is in the world's state.

#include <cstdint>
#include <memory>
#include <vector>

#include "mote/world.hpp"

#include "event_log.hpp"
#include "solvers/pair_impulses.hpp"
#include "solvers/solver.hpp"
#include "trace_marks.hpp"

namespace mote::detail {

struct EmitterInstance;
struct UpdateSettings;

struct CollisionGroup {
    std::uint32_t id = 0;
    /// This update's members, in creation order (the world fills it).
    std::vector<EmitterInstance*> members;

    // Scratch, grown to the peak and kept.
    std::unique_ptr<Solver> solver;
    std::vector<float> x, y, z, vx, vy, vz, sx, sy, sz, tx, ty, tz;
    std::vector<float> radius, inv_mass, restitution, static_friction, dynamic_friction;
    std::vector<std::uint32_t> flags;
    std::vector<std::uint8_t> dead;
    struct Member;
    std::vector<Member> joined;
    // Contact events: each particle's member, each member's threshold.
    std::vector<std::uint32_t> member_of;
    // The cell-order reorder: the group's permutation, a member's part of it, a column's copy.
    std::vector<std::uint32_t> permutation, source;
    std::vector<float> moved_floats;
    std::vector<std::uint32_t> moved_words;
    std::vector<std::uint8_t> moved_bytes;
    std::vector<float> contact_thresholds;
    std::vector<ContactMember> contact_members;
    PairImpulseLog impulses;
    bool contacts = false;
    TraceSpan trace;  // the group's last update, while the world traces

    CollisionGroup();
    ~CollisionGroup();
    CollisionGroup(CollisionGroup&&) noexcept;
    CollisionGroup& operator=(CollisionGroup&&) noexcept;

    /// The members' particles before the update.
    std::uint64_t particles() const;
};

/// One update of every member. Members that cannot move with the others this
/// update (another time multiplier than the first's, no inter-collisions
/// after an edit) update alone.
void update_group(CollisionGroup& group, float dt, const UpdateSettings& settings, SolverKind solver);

}  // namespace mote::detail

#pragma once
// The update of particles that do not collide with each other, fused into a
// single pass: integrate, age, boundary and measurements read and write each
// particle's position and velocity once. With tens of millions of particles
// the update is bound by memory bandwidth, and four separate passes would
// move the same 24 bytes of state four times.
//
// The same pass, with the boundary and measurements switched off, is the
// first half of an update with inter-collisions.

#include <cstdint>
#include <span>

#include "mote/emitter_desc.hpp"

#include "kernels.hpp"
#include "measure.hpp"

namespace mote {
class TaskSystem;
}

namespace mote::detail {

struct FreeUpdate {
    vec3 acceleration{0.0f};
    float dt = 0.0f;
    bool ages = false;  // lifetimes are finite: flag the expired
    ColumnRef lifetime;
    float now = 0.0f;
    const Boundary* boundary = nullptr;  // null: no boundary in this pass
    float restitution_threshold = 0.0f;
    float static_friction = 0.0f;  // the boundary's, combined with the particles' (0: frictionless)
    float dynamic_friction = 0.0f;
    ColumnRef radius;
    bool measure = false;  // max distance, max speed and (with exact_box) the box
    bool exact_box = false;
    vec3 origin{0.0f};
};

struct FreeUpdateResult {
    std::uint32_t expired = 0;
    std::uint32_t boundary_hits = 0;
    Extent extent;
};

/// Runs `u` over every particle of `pool`, in fixed ranges on `tasks`.
FreeUpdateResult run_free_update(ParticlePool& pool, const FreeUpdate& u, std::span<std::uint8_t> dead,
                                 TaskSystem& tasks);

}  // namespace mote::detail

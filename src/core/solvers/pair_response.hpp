#pragma once
// The response of one touching pair (thesis 5.2.1 and 5.2.2, Figures 18 and
// 19, with Newton's restitution): push the two apart along the line between
// their centres by the minimum translation distance, shared by inverse mass;
// then, if they are approaching faster than the restitution threshold, apply
// the impulse
//   j = -(1 + e) (v_rel . n) / (1/m_a + 1/m_b),   e = (e_a + e_b) / 2.
// Slower (resting) contacts instead turn the push into velocity, push / dt, as
// position-based dynamics does (Mueller et al. 2007): the velocity then is the
// motion the contact allowed, so a particle resting on another stops instead
// of keeping the speed gravity gave it, which with the impulse alone builds up
// down a stack and crushes deep piles. Both conserve momentum.
// Written once here so every solver computes exactly the same thing.

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "solvers/solver.hpp"

namespace mote::detail {

/// The restitution of a pair: the mean of the two (see docs/physics.md).
inline float combine_restitution(float a, float b) { return 0.5f * (a + b); }

/// Corrections for particle a; particle b takes the opposite, scaled by its share.
struct PairResponse {
    float nx, ny, nz;      // unit normal from b to a
    float push_a, push_b;  // position correction along n (a) and against it (b)
    float impulse;         // j, applied as +j w_a n to a and -j w_b n to b; 0 if separating
    float velocity_from_push;  // resting contacts: pushes times this are added to the velocities
    float wa, wb;
};

/// Whether a and b touch; if so fills `r`.
inline bool pair_response(const CollisionParticles& p, std::uint32_t a, std::uint32_t b, PairResponse& r) {
    const float reach = p.radius[a] + p.radius[b] + p.contact_margin;
    const float dx = p.x[a] - p.x[b], dy = p.y[a] - p.y[b], dz = p.z[a] - p.z[b];
    const float d2 = dx * dx + dy * dy + dz * dz;
    if (!(d2 < reach * reach)) return false;  // compare squared: no root for the pairs apart

    const float dist = std::sqrt(d2);
    // Coincident particles separate along +y, a on top, so the result is deterministic.
    const float inv = dist > 0.0f ? 1.0f / dist : 0.0f;
    r.nx = dist > 0.0f ? dx * inv : 0.0f;
    r.ny = dist > 0.0f ? dy * inv : 1.0f;
    r.nz = dist > 0.0f ? dz * inv : 0.0f;
    r.wa = p.inv_mass[a];
    r.wb = p.inv_mass[b];
    const float w = r.wa + r.wb;
    const float depth = reach - dist;
    if (!(w > 0.0f)) {
        r.push_a = r.push_b = r.impulse = r.velocity_from_push = 0.0f;
        return true;
    }
    r.push_a = depth * r.wa / w;
    r.push_b = depth * r.wb / w;
    const float vn = (p.vx[a] - p.vx[b]) * r.nx + (p.vy[a] - p.vy[b]) * r.ny + (p.vz[a] - p.vz[b]) * r.nz;
    r.impulse = 0.0f;
    r.velocity_from_push = 0.0f;
    if (p.inverse_dt > 0.0f && -vn < p.restitution_threshold) {
        // Resting contact: the correction becomes the motion, but an old, deep
        // overlap may not fling the pair apart faster than the depenetration limit.
        const float allowed = std::max(-vn, 0.0f) + p.max_depenetration_speed;
        r.velocity_from_push = depth * p.inverse_dt > allowed ? allowed / depth : p.inverse_dt;
    } else if (vn < 0.0f) {
        const float e = -vn < p.restitution_threshold ? 0.0f : combine_restitution(p.restitution[a], p.restitution[b]);
        r.impulse = -(1.0f + e) * vn / w;
    }
    return true;
}

/// Resolves a touching pair in place (Gauss-Seidel). Returns 1 if they touched.
inline std::uint32_t resolve_pair_in_place(CollisionParticles& p, std::uint32_t a, std::uint32_t b) {
    PairResponse r;
    if (!pair_response(p, a, b, r)) return 0;
    p.x[a] += r.nx * r.push_a, p.y[a] += r.ny * r.push_a, p.z[a] += r.nz * r.push_a;
    p.x[b] -= r.nx * r.push_b, p.y[b] -= r.ny * r.push_b, p.z[b] -= r.nz * r.push_b;
    const float ja = r.impulse * r.wa + r.push_a * r.velocity_from_push;
    const float jb = r.impulse * r.wb + r.push_b * r.velocity_from_push;
    p.vx[a] += r.nx * ja, p.vy[a] += r.ny * ja, p.vz[a] += r.nz * ja;
    p.vx[b] -= r.nx * jb, p.vy[b] -= r.ny * jb, p.vz[b] -= r.nz * jb;
    return 1;
}

}  // namespace mote::detail

#pragma once
// The contact of one pair of particles, written once here so every solver
// computes exactly the same thing (thesis 5.2.1 and 5.2.2, Figures 18 and 19,
// as position-based dynamics).
//
// Position pass: a pair closer than r_a + r_b (+ the points' margin) is pushed
// apart along the line between their centres by the minimum translation
// distance, shared by inverse mass. The overlap the substep made (beyond what
// the pair had at its start, s - v dt) is pushed apart at once; an older one
// (a crowded spawn) at most max_depenetration_speed x dt per pass, so
// particles spawned into each other part instead of jumping. A push is motion
// (derive() turns it into velocity), so a particle resting on another stops.
//
// An impact (closing faster than the restitution threshold before the
// substep) is pushed apart without motion: it moves s too. Its bounce comes
// from the velocity pass, and the pushes on what it moved (a Newton's cradle,
// a gas ball hit while touching another) are no motion either, so those
// particles' speeds come from the velocity pass's impulses in turn.
//
// Velocity pass, for each pair that touched during the substep, in the same
// order, with v_n its normal velocity now and v_b the lowest before the
// substep: if it closes faster than the restitution threshold, Newton's law
// sets v_n to -e v_n, e = (e_a + e_b) / 2 (an impulse in turn, as sequential
// impulses do, so momentum hands on along a chain). Otherwise it ends neither
// closing nor separating faster than before the substep: v_n is clamped to
// [0, max(v_b, 0)], so the velocity the pushes made never adds energy. The
// impulse is shared by inverse mass, so momentum is conserved either way.

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

#include "solvers/solver.hpp"

namespace mote::detail {

/// Two particles farther apart than this (a fraction of their contact
/// distance, past rounding) at the start of a substep were not touching.
inline constexpr float kApartSlop = 1e-4f;
/// An old overlap up to this (a fraction of the contact distance: what an
/// unconverged pass leaves in a pile) is pushed apart as motion, as position-
/// based dynamics does; a deeper one (particles spawned into each other) only
/// moves the particles.
inline constexpr float kOverlapSlop = 0.1f;

/// "The pair did not touch in this substep", in a pair's `incoming` slot.
inline constexpr float kNoContact = std::numeric_limits<float>::infinity();

/// The restitution of a pair: the mean of the two (see docs/physics.md).
inline float combine_restitution(float a, float b) { return 0.5f * (a + b); }

/// Reads an optional column either from its array or as one constant, chosen
/// at compile time so the pair loops carry no branch for it.
template <bool Stored>
inline float read(const ColumnRef& c, std::uint32_t i) {
    if constexpr (Stored) {
        return c.data[i];
    } else {
        return c.constant;
    }
}

/// Compile-time shape of an emitter's columns, for the pair kernels.
template <bool RadiusColumn, bool MassColumn, bool MayDie>
struct PairTraits {
    static constexpr bool radius_column = RadiusColumn;
    static constexpr bool mass_column = MassColumn;
    static constexpr bool may_die = MayDie;
};

/// The shares of a correction a and b take: their inverse mass over the
/// pair's. False if neither can move. Equal masses share exactly half.
template <class T>
inline bool shares(const CollisionParticles& p, std::uint32_t a, std::uint32_t b, float& ka, float& kb) {
    if constexpr (T::mass_column) {
        const float wa = p.inv_mass.data[a], wb = p.inv_mass.data[b];
        const float w = wa + wb;
        if (!(w > 0.0f)) return false;
        ka = wa / w;
        kb = wb / w;
        return true;
    } else {
        ka = kb = 0.5f;
        return p.inv_mass.constant > 0.0f;
    }
}

/// The correction of one overlapping pair, along n (from b to a).
struct PairPush {
    float nx, ny, nz;
    float vn;        ///< normal velocity before the substep: < 0 closing
    float push;      ///< separation this pass
    float teleport;  ///< the part of `push` that is not motion (an impact's)
    float ka, kb;    ///< shares of a and b (inverse mass over the pair's)
};

template <class T>
inline float pair_reach(const CollisionParticles& p, std::uint32_t a, std::uint32_t b) {
    return read<T::radius_column>(p.radius, a) + read<T::radius_column>(p.radius, b) + p.contact_margin;
}

/// Whether a and b overlap; if they do (and have mass), fills `out`.
/// `touching` is set when they overlap at all.
template <class T>
inline bool pair_push(const CollisionParticles& p, std::uint32_t a, std::uint32_t b, bool& touching, PairPush& out) {
    const float reach = pair_reach<T>(p, a, b);
    const float dx = p.x[a] - p.x[b], dy = p.y[a] - p.y[b], dz = p.z[a] - p.z[b];
    const float d2 = dx * dx + dy * dy + dz * dz;
    touching = d2 < reach * reach;  // squared: no root for the pairs apart
    if (!touching) return false;
    const float dist = std::sqrt(d2);
    // Coincident particles separate along +y, a on top, so the result is deterministic.
    const float inv = dist > 0.0f ? 1.0f / dist : 0.0f;
    out.nx = dist > 0.0f ? dx * inv : 0.0f;
    out.ny = dist > 0.0f ? dy * inv : 1.0f;
    out.nz = dist > 0.0f ? dz * inv : 0.0f;
    out.vn = (p.vx[a] - p.vx[b]) * out.nx + (p.vy[a] - p.vy[b]) * out.ny + (p.vz[a] - p.vz[b]) * out.nz;
    if (!shares<T>(p, a, b, out.ka, out.kb)) return false;
    const float depth = reach - dist;
    // Where the pair started the substep: the predicted position less the
    // substep's motion.
    const float h = p.dt;
    const float sx = (p.sx[a] - p.vx[a] * h) - (p.sx[b] - p.vx[b] * h);
    const float sy = (p.sy[a] - p.vy[a] * h) - (p.sy[b] - p.vy[b] * h);
    const float sz = (p.sz[a] - p.vz[a] * h) - (p.sz[b] - p.vz[b] * h);
    const float gap = std::sqrt(sx * sx + sy * sy + sz * sz) - reach;  // at the start; < 0: overlapping
    const float old = std::max(-gap, 0.0f);
    const float made = std::max(depth - old, 0.0f);
    out.push = std::min(depth, made + p.max_depenetration_speed * h);
    // An impact (closing faster than the threshold) is pushed apart without
    // motion: the velocity pass gives the pair its bounce from its velocity,
    // which the push must not have changed. So is a pair that was apart at
    // the start and that such a push has brought together (a Newton's
    // cradle): what an impact pushes on gets its speed from the velocity pass
    // too. Other pushes are motion, but for an old overlap deeper than a slop
    // (particles spawned into each other), which is pushed apart without
    // being turned into speed, so they are not fired off.
    const bool impact = out.vn < -p.restitution_threshold;
    const bool carried = ((p.flags[a] | p.flags[b]) & kTeleported) != 0 && gap > kApartSlop * reach;
    const float motion = old <= kOverlapSlop * reach ? out.push : std::min(out.push, made);
    out.teleport = impact || carried ? out.push : out.push - motion;
    return true;
}

/// Adds a move that is no motion to particle i's t.
inline void add_teleport(CollisionParticles& p, std::uint32_t i, float dx, float dy, float dz) {
    p.tx[i] += dx, p.ty[i] += dy, p.tz[i] += dz;
    p.flags[i] |= kTeleported;
}

/// Gauss-Seidel position pass of one pair: applies the push at once.
/// `incoming` keeps the pair's lowest normal velocity before the substep
/// (kNoContact while it has not touched); `first`: the substep's first pass,
/// which writes it for every pair. Returns 1 if they touched.
template <class T, bool First>
inline std::uint32_t solve_pair_position(CollisionParticles& p, std::uint32_t a, std::uint32_t b, float& incoming) {
    if constexpr (T::may_die) {
        if (p.dead[a] | p.dead[b]) {
            if constexpr (First) incoming = kNoContact;
            return 0;
        }
    }
    bool touching = false;
    PairPush c;
    const bool moves = pair_push<T>(p, a, b, touching, c);
    if (!touching) {
        if constexpr (First) incoming = kNoContact;
        return 0;
    }
    incoming = First ? c.vn : std::min(incoming, c.vn);
    if (!moves) return 1;
    const float sa = c.push * c.ka, sb = c.push * c.kb;
    p.x[a] += c.nx * sa, p.y[a] += c.ny * sa, p.z[a] += c.nz * sa;
    p.x[b] -= c.nx * sb, p.y[b] -= c.ny * sb, p.z[b] -= c.nz * sb;
    if (c.teleport > 0.0f) {
        add_teleport(p, a, c.nx * c.teleport * c.ka, c.ny * c.teleport * c.ka, c.nz * c.teleport * c.ka);
        add_teleport(p, b, -c.nx * c.teleport * c.kb, -c.ny * c.teleport * c.kb, -c.nz * c.teleport * c.kb);
    }
    return 1;
}

/// Velocity pass of one pair that touched in this substep (`incoming` <
/// kNoContact): restitution if it closed fast, else no closing left.
template <class T>
inline void solve_pair_velocity(CollisionParticles& p, std::uint32_t a, std::uint32_t b, float incoming) {
    if (!(incoming < kNoContact)) return;
    if constexpr (T::may_die) {
        if (p.dead[a] | p.dead[b]) return;
    }
    const float dx = p.x[a] - p.x[b], dy = p.y[a] - p.y[b], dz = p.z[a] - p.z[b];
    const float d2 = dx * dx + dy * dy + dz * dz;
    const float dist = std::sqrt(d2);
    const float inv = dist > 0.0f ? 1.0f / dist : 0.0f;
    const float nx = dist > 0.0f ? dx * inv : 0.0f;
    const float ny = dist > 0.0f ? dy * inv : 1.0f;
    const float nz = dist > 0.0f ? dz * inv : 0.0f;
    const float vn = (p.vx[a] - p.vx[b]) * nx + (p.vy[a] - p.vy[b]) * ny + (p.vz[a] - p.vz[b]) * nz;
    float target = std::min(std::max(vn, 0.0f), std::max(incoming, 0.0f));
    if (vn < -p.restitution_threshold) {
        const float e = combine_restitution(p.restitution[a], p.restitution[b]);
        target = -e * vn;
    }
    const float dv = target - vn;
    float ka = 0.0f, kb = 0.0f;
    if (dv == 0.0f || !shares<T>(p, a, b, ka, kb)) return;
    const float ja = dv * ka, jb = dv * kb;
    p.vx[a] += nx * ja, p.vy[a] += ny * ja, p.vz[a] += nz * ja;
    p.vx[b] -= nx * jb, p.vy[b] -= ny * jb, p.vz[b] -= nz * jb;
}

/// Whether live a and b touch (the oracle's test, find_contacts).
inline bool pair_touches(const CollisionParticles& p, std::uint32_t a, std::uint32_t b) {
    const float reach = p.radius[a] + p.radius[b] + p.contact_margin;
    const float dx = p.x[a] - p.x[b], dy = p.y[a] - p.y[b], dz = p.z[a] - p.z[b];
    return dx * dx + dy * dy + dz * dz < reach * reach;
}

/// Calls f(traits) with the PairTraits matching the particles' columns.
template <class F>
inline decltype(auto) with_pair_traits(const CollisionParticles& p, F&& f) {
    const bool r = p.radius.data != nullptr, m = p.inv_mass.data != nullptr;
    if (p.may_die) {
        if (r) return m ? f(PairTraits<true, true, true>{}) : f(PairTraits<true, false, true>{});
        return m ? f(PairTraits<false, true, true>{}) : f(PairTraits<false, false, true>{});
    }
    if (r) return m ? f(PairTraits<true, true, false>{}) : f(PairTraits<true, false, false>{});
    return m ? f(PairTraits<false, true, false>{}) : f(PairTraits<false, false, false>{});
}

}  // namespace mote::detail

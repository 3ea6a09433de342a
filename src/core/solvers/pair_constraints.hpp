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
// Friction (friction.hpp): the pair's motion relative to each other along
// the contact plane over the substep, against the pair's depth before the
// pass (Macklin's d: a pile's weight shows as the overlap its contacts keep,
// which a pass's push, often a share of a fresh one, would understate). The
// correction is motion, so derive() turns it into the tangential velocity
// friction leaves. It is shared by inverse mass, as the push is, so momentum
// is kept. Gauss-Seidel passes converge on friction as on the pushes: a ball
// resting on another that a floor holds keeps half its slip per pass, so at
// the default two passes per substep it creeps (docs/physics.md, "Friction").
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

#include "friction.hpp"
#include "material_rules.hpp"
#include "select.hpp"
#include "solvers/solver.hpp"

// The pair kernels run millions of times a frame; a call per pair (GCC keeps
// pair_push out of line otherwise) passes every result through memory.
#if defined(__GNUC__) || defined(__clang__)
#define MOTE_PAIR_INLINE inline __attribute__((always_inline))
#elif defined(_MSC_VER)
#define MOTE_PAIR_INLINE __forceinline
#else
#define MOTE_PAIR_INLINE inline
#endif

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

/// The restitution of a pair: the mean of the two (see docs/physics.md),
/// held to [0, 1]. A particle keeps the restitution it was born with when a
/// live edit turns inter-collisions on, and a desc without them may give any
/// finite value: a pair above 1 would gain speed at every contact until it
/// overflowed.
inline float combine_restitution(float a, float b) { return lesser(greater(0.5f * (a + b), 0.0f), 1.0f); }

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
/// pair's. False if neither can move (both shares are then 0). Equal masses
/// share exactly half. No branch: see pair_push().
template <class T>
MOTE_PAIR_INLINE bool shares(const CollisionParticles& p, std::uint32_t a, std::uint32_t b, float& ka, float& kb) {
    if constexpr (T::mass_column) {
        const float wa = p.inv_mass.data[a], wb = p.inv_mass.data[b];
        const float w = wa + wb;
        const bool moves = w > 0.0f;
        const float divisor = moves ? w : 1.0f;
        ka = moves ? wa / divisor : 0.0f;
        kb = moves ? wb / divisor : 0.0f;
        return moves;
    } else {
        const bool moves = p.inv_mass.constant > 0.0f;
        ka = kb = moves ? 0.5f : 0.0f;
        return moves;
    }
}

/// The correction of one pair, along n (from b to a), computed with selects
/// rather than branches, as the batched kernels compute it in SIMD lanes.
struct PairPush {
    float nx, ny, nz;  ///< 0 unless `moves`
    float vn;          ///< normal velocity before the substep: < 0 closing
    float push;        ///< separation this pass; 0 unless `moves`
    float teleport;    ///< the part of `push` that is not motion (an impact's)
    float fx, fy, fz;  ///< friction: a's tangential motion relative to b to cancel; 0 unless `moves`
    float ka, kb;      ///< shares of a and b (inverse mass over the pair's)
    bool touching;     ///< a live pair that overlaps
    bool moves;        ///< touching, and one of them can move
};

template <class T>
MOTE_PAIR_INLINE float pair_reach(const CollisionParticles& p, std::uint32_t a, std::uint32_t b) {
    return read<T::radius_column>(p.radius, a) + read<T::radius_column>(p.radius, b) + p.contact_margin;
}

/// Whether a and b overlap: pair_push()'s test, for loops that skip far pairs.
template <class T>
MOTE_PAIR_INLINE bool pair_in_reach(const CollisionParticles& p, std::uint32_t a, std::uint32_t b) {
    const float reach = pair_reach<T>(p, a, b);
    const float dx = p.x[a] - p.x[b], dy = p.y[a] - p.y[b], dz = p.z[a] - p.z[b];
    return dx * dx + dy * dy + dz * dz < reach * reach;
}

/// Whether a and b overlap and how far to push them apart.
template <class T>
MOTE_PAIR_INLINE PairPush pair_push(const CollisionParticles& p, std::uint32_t a, std::uint32_t b) {
    PairPush out;
    const float reach = pair_reach<T>(p, a, b);
    const float dx = p.x[a] - p.x[b], dy = p.y[a] - p.y[b], dz = p.z[a] - p.z[b];
    const float d2 = dx * dx + dy * dy + dz * dz;
    bool live = true;
    if constexpr (T::may_die) live = (p.dead[a] | p.dead[b]) == 0;
    out.touching = live & (d2 < reach * reach);  // squared: the root only serves the pairs that touch
    out.moves = shares<T>(p, a, b, out.ka, out.kb) & out.touching;
    const float dist = std::sqrt(d2);
    // Where the pair started the substep: the predicted position less the
    // substep's motion.
    const float h = p.dt;
    const float sx = (p.sx[a] - p.vx[a] * h) - (p.sx[b] - p.vx[b] * h);
    const float sy = (p.sy[a] - p.vy[a] * h) - (p.sy[b] - p.vy[b] * h);
    const float sz = (p.sz[a] - p.vz[a] * h) - (p.sz[b] - p.vz[b] * h);
    const float start = std::sqrt(sx * sx + sy * sy + sz * sz);
    // A fast pair caught with its centres already past each other (they
    // closed by more than one distance this substep: docs/physics.md, "Fast
    // pairs") parts along the line it came from, not through each other.
    const bool crossed = (dx * sx + dy * sy + dz * sz < 0.0f) & (start > 0.0f);
    // Coincident particles separate along +y, a on top, so the result is deterministic.
    const bool apart = dist > 0.0f;
    const float inv = 1.0f / (apart ? dist : 1.0f);
    const float from = 1.0f / (crossed ? start : 1.0f);
    const float nx = crossed ? sx * from : (apart ? dx * inv : 0.0f);
    const float ny = crossed ? sy * from : (apart ? dy * inv : 1.0f);
    const float nz = crossed ? sz * from : (apart ? dz * inv : 0.0f);
    const float along = crossed ? dx * nx + dy * ny + dz * nz : dist;  // < 0 when crossed
    out.vn = (p.vx[a] - p.vx[b]) * nx + (p.vy[a] - p.vy[b]) * ny + (p.vz[a] - p.vz[b]) * nz;
    const float gap = start - reach;  // at the start; < 0: overlapping
    const float depth = reach - along;
    const float old = greater(-gap, 0.0f);
    const float made = greater(depth - old, 0.0f);
    const float push = lesser(depth, made + p.max_depenetration_speed * h);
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
    const float motion = old <= kOverlapSlop * reach ? push : lesser(push, made);
    const float teleport = impact || carried ? push : push - motion;
    // Selects, not products with a mask: a far pair's garbage (NaN, infinity)
    // never reaches a particle.
    out.nx = out.moves ? nx : 0.0f, out.ny = out.moves ? ny : 0.0f, out.nz = out.moves ? nz : 0.0f;
    out.push = out.moves ? push : 0.0f;
    out.teleport = out.moves ? teleport : 0.0f;
    out.fx = out.fy = out.fz = 0.0f;
    if (p.static_friction > 0.0f) {
        float mu_s = p.static_friction, mu_d = p.dynamic_friction;
        if (p.particle_static_friction != nullptr) {  // a collision group's materials
            mu_s = combine_friction(p.particle_static_friction[a], p.particle_static_friction[b]);
            mu_d = combine_friction(p.particle_dynamic_friction[a], p.particle_dynamic_friction[b]);
        }
        // a's motion relative to b over the substep, along the contact plane.
        const float rx = dx - sx, ry = dy - sy, rz = dz - sz;
        const float rn = rx * nx + ry * ny + rz * nz;
        const float ux = rx - rn * nx, uy = ry - rn * ny, uz = rz - rn * nz;
        const float slide = std::sqrt(ux * ux + uy * uy + uz * uz);
        const float scale = friction_scale(slide, out.moves ? depth : 0.0f, mu_s, mu_d);
        out.fx = out.moves ? ux * scale : 0.0f, out.fy = out.moves ? uy * scale : 0.0f;
        out.fz = out.moves ? uz * scale : 0.0f;
    }
    return out;
}

/// Adds a move that is no motion to particle i's t.
MOTE_PAIR_INLINE void add_teleport(CollisionParticles& p, std::uint32_t i, float dx, float dy, float dz) {
    p.tx[i] += dx, p.ty[i] += dy, p.tz[i] += dz;
    p.flags[i] |= kTeleported;
}

/// Gauss-Seidel position pass of one pair: applies the push at once.
/// `incoming` keeps the pair's lowest normal velocity before the substep
/// (kNoContact while it has not touched); `first`: the substep's first pass,
/// which writes it for every pair. Returns 1 if they touched. The batched
/// kernels (pair_batch_kernel.inl) do the same, lane by lane.
template <class T, bool First>
MOTE_PAIR_INLINE std::uint32_t solve_pair_position(CollisionParticles& p, std::uint32_t a, std::uint32_t b,
                                                   float& incoming) {
    const PairPush c = pair_push<T>(p, a, b);
    const float before = First ? kNoContact : incoming;
    incoming = c.touching ? lesser(before, c.vn) : before;
    if (!c.moves) return c.touching ? 1u : 0u;
    const float sa = c.push * c.ka, sb = c.push * c.kb;
    p.x[a] += c.nx * sa - c.fx * c.ka, p.y[a] += c.ny * sa - c.fy * c.ka, p.z[a] += c.nz * sa - c.fz * c.ka;
    p.x[b] += c.fx * c.kb - c.nx * sb, p.y[b] += c.fy * c.kb - c.ny * sb, p.z[b] += c.fz * c.kb - c.nz * sb;
    if (c.teleport > 0.0f) {
        const float ta = c.teleport * c.ka, tb = c.teleport * c.kb;
        add_teleport(p, a, c.nx * ta, c.ny * ta, c.nz * ta);
        add_teleport(p, b, -(c.nx * tb), -(c.ny * tb), -(c.nz * tb));
    }
    return 1;
}

/// What the velocity pass did to a pair: the change of its normal velocity
/// along n (from b to a); dv 0: nothing.
struct PairBounce {
    float dv = 0.0f;
    float nx = 0.0f, ny = 0.0f, nz = 0.0f;
};

/// Velocity pass of one pair that touched in this substep (`incoming` <
/// kNoContact): restitution if it closed fast, else no closing left.
template <class T>
MOTE_PAIR_INLINE PairBounce solve_pair_velocity(CollisionParticles& p, std::uint32_t a, std::uint32_t b,
                                                float incoming) {
    bool touched = incoming < kNoContact;
    if constexpr (T::may_die) touched = touched & ((p.dead[a] | p.dead[b]) == 0);
    if (!touched) return {};
    const float dx = p.x[a] - p.x[b], dy = p.y[a] - p.y[b], dz = p.z[a] - p.z[b];
    const float d2 = dx * dx + dy * dy + dz * dz;
    const float dist = std::sqrt(d2);
    const bool apart = dist > 0.0f;
    const float inv = 1.0f / (apart ? dist : 1.0f);
    const float nx = apart ? dx * inv : 0.0f, ny = apart ? dy * inv : 1.0f, nz = apart ? dz * inv : 0.0f;
    const float vn = (p.vx[a] - p.vx[b]) * nx + (p.vy[a] - p.vy[b]) * ny + (p.vz[a] - p.vz[b]) * nz;
    const float e = combine_restitution(p.restitution[a], p.restitution[b]);
    const float kept = lesser(greater(vn, 0.0f), greater(incoming, 0.0f));
    const float target = vn < -p.restitution_threshold ? -e * vn : kept;
    float ka = 0.0f, kb = 0.0f;
    if (!shares<T>(p, a, b, ka, kb)) return {};
    const float dv = target - vn;
    const float ja = dv * ka, jb = dv * kb;
    p.vx[a] += nx * ja, p.vy[a] += ny * ja, p.vz[a] += nz * ja;
    p.vx[b] -= nx * jb, p.vy[b] -= ny * jb, p.vz[b] -= nz * jb;
    return {dv, nx, ny, nz};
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

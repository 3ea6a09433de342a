// The contacts of particles with world colliders (world_contacts.hpp). Each
// particle is independent of the others, so the passes run in fixed ranges;
// the colliders are met in their creation order, the same for any number of
// threads.

#include "world_contacts.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <span>

#include "mote/tasks.hpp"

#include "collider_shapes.hpp"
#include "ranges.hpp"
#include "select.hpp"

namespace mote::detail {
namespace {

constexpr std::uint32_t kRange = kWorldContactRange;
constexpr float kInf = std::numeric_limits<float>::infinity();

template <class Out, class Fn>
void run_ranges(std::uint32_t n, TaskSystem& tasks, std::vector<Out>& outs, Fn&& fn) {
    detail::run_ranges<kRange>(n, tasks, outs, std::forward<Fn>(fn));
}
// How close a sphere must start to a surface to count as touching it
// already, rather than to be swept onto it.
float touching_slop(float r) { return 1e-6f + 1e-4f * r; }

bool meets(const Aabb& box, vec3 a, vec3 b, float r) {
    const vec3 lo = glm::min(a, b) - r, hi = glm::max(a, b) + r;
    return lo.x <= box.max.x && hi.x >= box.min.x && lo.y <= box.max.y && hi.y >= box.min.y && lo.z <= box.max.z &&
           hi.z >= box.min.z;
}

struct SurfaceContact {
    vec3 position{0.0f};          // where the particle's centre ends, touching
    vec3 normal{0.0f};            // out of the surface
    vec3 surface_velocity{0.0f};  // of the surface's point there, over the step
    bool swept = false;           // met on the way (else it ended inside and was pushed out)
    float at = 1.0f;              // swept: the fraction of the step at which it touched
};

// A sphere of radius r going from a (the collider at its start pose) to b
// (at its end pose) in `dt`: where it first touches, or where it is pushed
// out to if it ends inside.
bool find_contact(const PlacedCollider& c, vec3 a, vec3 b, float r, float dt, SurfaceContact& out) {
    const quat inverse0 = glm::inverse(c.q0), inverse1 = glm::inverse(c.q1);
    const vec3 la = inverse0 * (a - c.p0), lb = inverse1 * (b - c.p1);
    const float slop = touching_slop(r);
    vec3 local;
    vec3 normal;
    bool hit = false;
    if (surface(c.shape, la).distance - r > slop) {
        const float t = sweep(c.shape, la, lb, r, slop);
        if (t <= 1.0f) {
            local = la + (lb - la) * t;
            normal = surface(c.shape, local).normal;
            hit = true;
            out.swept = true;
            out.at = t;
        }
    }
    if (!hit) {
        const SurfacePoint s = surface(c.shape, lb);
        if (!(s.distance < r)) return false;
        local = lb + s.normal * (r - s.distance);
        normal = s.normal;
    }
    out.position = c.p1 + c.q1 * local;
    out.normal = c.q1 * normal;
    const vec3 before = c.p0 + c.q0 * local;
    out.surface_velocity = dt > 0.0f ? (out.position - before) / dt : vec3{0.0f};
    return true;
}

// The velocity after an impulsive contact: relative to the surface, the
// normal part bounces (restitution e above the threshold, none below) and
// the tangential part loses at most mu times the normal change, all of it
// while that is under mu_s times the change (Coulomb): then it `sticks`.
vec3 respond(vec3 v, const SurfaceContact& contact, const PlacedCollider& c, float threshold, bool& sticks) {
    const vec3 n = contact.normal;
    const vec3 relative = v - contact.surface_velocity;
    const float vn = glm::dot(n, relative);
    sticks = false;
    if (!(vn < 0.0f)) return v;
    const float change = vn < -threshold ? -(1.0f + c.restitution) * vn : -vn;
    vec3 tangential = relative - vn * n;
    const float vt = glm::length(tangential);
    sticks = vt <= c.static_friction * change;
    tangential = sticks ? vec3{0.0f} : tangential * (1.0f - c.dynamic_friction * change / vt);
    return contact.surface_velocity + n * (vn + change) + tangential;
}

// The part of the way from `from` to `to` along the surface, relative to
// the surface's own motion: what a stuck particle must not travel.
vec3 slide(vec3 from, vec3 to, const SurfaceContact& contact, float dt) {
    const vec3 way = (to - from) - contact.surface_velocity * dt;
    return way - glm::dot(way, contact.normal) * contact.normal;
}

// The colliders near the path of a sphere, met in order: those whose boxes
// meet the path's box, looked up again whenever a contact moves the path out
// of the box looked up, so the result depends on the geometry alone, not on
// the grid's cells.
class NearColliders {
public:
    NearColliders(const WorldContactPass& pass, float r, std::vector<std::uint32_t>& scratch)
        : pass_(pass), r_(r), scratch_(scratch) {}

    /// Calls f(k) for each collider k near the path from a to b, where f may
    /// move the path (a and b are references to the caller's).
    template <class F>
    void each(const vec3& a, const vec3& b, F&& f) {
        vec3 lo = glm::min(a, b) - r_, hi = glm::max(a, b) + r_;
        std::span<const std::uint32_t> found = pass_.grid->candidates(lo, hi, scratch_);
        for (std::size_t j = 0; j < found.size(); ++j) {
            const std::uint32_t k = found[j];
            if (!pass_.grid->meets(k, glm::min(a, b) - r_, glm::max(a, b) + r_)) continue;
            if (!f(k)) continue;
            const vec3 now_lo = glm::min(a, b) - r_, now_hi = glm::max(a, b) + r_;
            if (glm::all(glm::greaterThanEqual(now_lo, lo)) && glm::all(glm::lessThanEqual(now_hi, hi))) continue;
            lo = now_lo, hi = now_hi;
            found = pass_.grid->candidates(lo, hi, scratch_);
            j = std::size_t(std::upper_bound(found.begin(), found.end(), k) - found.begin()) - 1;
        }
    }

private:
    const WorldContactPass& pass_;
    float r_;
    std::vector<std::uint32_t>& scratch_;
};

struct FreeOut {
    std::uint32_t hits = 0;
    float d2 = 0.0f, s2 = 0.0f;
    vec3 lo{kInf}, hi{-kInf};
};

// As the boundary's bounce rule in derive (contact_passes.cpp): closing
// faster than the threshold bounces with e; slower, it ends neither closing
// nor leaving faster than it came.
float off_surface(float before, float now, float e, float threshold) {
    return now < -threshold ? -e * now : lesser(greater(now, 0.0f), greater(before, 0.0f));
}

// The particles of [begin, end) whose paths may meet a collider, in order:
// the grid's filter over the range, then the flagged, eight at a time (most
// eights have none). In the calling thread's memory, until its next call.
std::span<const std::uint32_t> near_particles(const ColliderGrid& grid, const PathColumns& paths, std::uint32_t begin,
                                              std::uint32_t end) {
    thread_local std::vector<std::uint32_t> flags, near;  // reused: no allocation once warm
    const std::uint32_t count = end - begin;
    flags.resize(kRange + 8);
    near.resize(kRange + 8);
    grid.near_paths(paths, begin, end, flags.data());
    std::fill_n(flags.data() + count, 8, 0u);
    std::uint32_t n = 0;
    for (std::uint32_t j = 0; j < count; j += 8) {
        const std::uint32_t* f = flags.data() + j;
        if ((f[0] | f[1] | f[2] | f[3] | f[4] | f[5] | f[6] | f[7]) == 0) continue;
        for (std::uint32_t t = 0; t < 8; ++t) near[n] = begin + j + t, n += f[t];
    }
    return {near.data(), n};
}

}  // namespace

namespace {

// Where one particle's hits go: its range's list, or nowhere.
struct HitTarget {
    RangeHits* range = nullptr;  // null: hits are not recorded
    const HitRecording* recording = nullptr;
    std::uint32_t particle = 0;
    float mass = 0.0f;
};

// A contact's hit event, when its impulse makes one: `before` and `after`
// are the particle's velocities around the response.
void record_hit(const HitTarget& target, const SurfaceContact& contact, const PlacedCollider& c, vec3 before,
                vec3 after) {
    if (target.range == nullptr) return;
    const vec3 n = contact.normal;
    const float impulse = target.mass * glm::dot(n, after - before);
    if (!(impulse > 0.0f) || impulse < target.recording->threshold) return;
    RangeHits& out = *target.range;
    if (out.count++ >= target.recording->room) return;
    if (out.kept.size() == out.kept.capacity()) out.kept.reserve(target.recording->reserve);
    HitEvent e;
    e.position = contact.position;
    e.normal = n;
    e.normal_speed = greater(-glm::dot(n, before - contact.surface_velocity), 0.0f);
    e.impulse = impulse;
    e.particle = target.particle;
    e.collider = c.id;
    out.kept.push_back(e);
}

// One particle of the update without inter-collisions against the colliders
// near its path: where it ends and its velocity. Returns whether it touched.
bool collide_one(vec3 start, vec3& x, vec3& v, float r, float dt, vec3 acceleration, const WorldContactPass& pass,
                 std::vector<std::uint32_t>& scratch, const HitTarget& target) {
    bool touched = false;
    NearColliders(pass, r, scratch).each(start, x, [&](std::uint32_t k) {
        const PlacedCollider& c = pass.colliders[k];
        SurfaceContact contact;
        if (!find_contact(c, start, x, r, dt, contact)) return false;
        bool sticks = false;
        if (contact.swept) {
            // It hit on the way: bounce with the velocity it had then, and fly
            // the rest of the update from there, as the boundary's mirror does,
            // so that a bounce neither gains nor loses height.
            const float rest = (1.0f - contact.at) * dt;
            const vec3 met = v - acceleration * rest;
            const vec3 after = respond(met, contact, c, pass.restitution_threshold, sticks);
            record_hit(target, contact, c, met, after);
            const vec3 flown = contact.position + after * rest + 0.5f * acceleration * rest * rest;
            const SurfacePoint s = surface(c.shape, glm::inverse(c.q1) * (flown - c.p1));
            const bool lands = sticks || s.distance < r;  // the rest would take it back in
            x = lands ? contact.position : flown;
            v = lands ? after : after + acceleration * rest;
        } else {
            // It ended inside and is pushed out. Stuck while resting, it stays
            // where it was on the surface (or where the surface took it);
            // sliding, it went as far as the velocity friction left it.
            const vec3 before = v;
            v = respond(v, contact, c, pass.restitution_threshold, sticks);
            record_hit(target, contact, c, before, v);
            const vec3 change = v - before;
            const vec3 braked = (change - glm::dot(change, contact.normal) * contact.normal) * dt;
            x = contact.position - (sticks ? slide(start, contact.position, contact, dt) : -braked);
        }
        start = x;  // a later collider sees the particle from where this one left it
        touched = true;
        return true;
    });
    return touched;
}

}  // namespace

FreeContactResult collide_free(ParticlePool& pool, ColumnRef radius, const float* sx, const float* sy, const float* sz,
                               const std::uint8_t* dead, float dt, vec3 acceleration, const WorldContactPass& pass,
                               vec3 origin, TaskSystem& tasks, const HitRecording* hits) {
    thread_local std::vector<FreeOut> outs;
    if (hits != nullptr) {
        std::vector<RangeHits>& ranges = *hits->ranges;
        const std::size_t needed = (pool.size + kRange - 1) / kRange;
        if (ranges.size() < needed) ranges.resize(needed);
        for (RangeHits& r : ranges) r.kept.clear(), r.count = 0;
    }
    run_ranges(pool.size, tasks, outs, [&](std::uint32_t begin, std::uint32_t end, FreeOut& out) {
        HitTarget target;
        if (hits != nullptr) target.range = &(*hits->ranges)[begin / kRange], target.recording = hits;
        // First the particles whose path may meet a collider, in one pass
        // without branches (most are far from all of them); then those few,
        // one by one.
        thread_local std::vector<std::uint32_t> scratch;  // reused: no allocation once warm
        scratch.reserve(pass.grid->scratch_capacity());   // on the first update, not when a first long path needs it
        const PathColumns paths{sx, sy, sz, pool.x.data(), pool.y.data(), pool.z.data(), radius, dead};
        const std::span<const std::uint32_t> near_any = near_particles(*pass.grid, paths, begin, end);
        for (const std::uint32_t i : near_any) {
            vec3 x{pool.x[i], pool.y[i], pool.z[i]};
            vec3 v{pool.vx[i], pool.vy[i], pool.vz[i]};
            if (target.range != nullptr) target.particle = pool.id[i], target.mass = 1.0f / hits->inv_mass[i];
            if (!collide_one({sx[i], sy[i], sz[i]}, x, v, radius[i], dt, acceleration, pass, scratch, target)) continue;
            pool.x[i] = x.x, pool.y[i] = x.y, pool.z[i] = x.z;
            pool.vx[i] = v.x, pool.vy[i] = v.y, pool.vz[i] = v.z;
            ++out.hits;
            const vec3 o = x - origin;
            out.d2 = greater(out.d2, glm::dot(o, o));
            out.s2 = greater(out.s2, glm::dot(v, v));
            out.lo = glm::min(out.lo, x), out.hi = glm::max(out.hi, x);
        }
    });
    FreeContactResult r;
    r.extent.box = {vec3{kInf}, vec3{-kInf}};
    for (const FreeOut& o : outs) {
        r.hits += o.hits;
        r.extent.max_distance2 = greater(r.extent.max_distance2, o.d2);
        r.extent.max_speed2 = greater(r.extent.max_speed2, o.s2);
        r.extent.box.min = glm::min(r.extent.box.min, o.lo);
        r.extent.box.max = glm::max(r.extent.box.max, o.hi);
    }
    return r;
}

void WorldContactScratch::fit(std::uint32_t capacity) {
    if (collider.size() >= capacity) return;
    collider.resize(capacity);
    normal_speed.resize(capacity);
}

std::uint32_t project_world(CollisionParticles& p, const WorldContactPass& pass, WorldContactScratch& scratch,
                            bool first, TaskSystem& tasks) {
    const float h = p.dt;
    thread_local std::vector<std::uint32_t> outs;
    run_ranges(p.count, tasks, outs, [&](std::uint32_t begin, std::uint32_t end, std::uint32_t& moved) {
        thread_local std::vector<std::uint32_t> nearby;
        nearby.reserve(pass.grid->scratch_capacity());
        if (first) std::fill(scratch.collider.begin() + begin, scratch.collider.begin() + end, 0u);
        // Only the particles whose substep's path may meet a collider (the
        // filter computes the start as below, bit for bit).
        const PathColumns paths{p.sx, p.sy, p.sz, p.x, p.y, p.z, p.radius, p.dead, p.vx, p.vy, p.vz, h};
        for (const std::uint32_t i : near_particles(*pass.grid, paths, begin, end)) {
            const float r = p.radius[i];
            const vec3 u{p.vx[i], p.vy[i], p.vz[i]};  // the velocity predicted for the substep
            const vec3 start = vec3{p.sx[i], p.sy[i], p.sz[i]} - u * h;
            vec3 q{p.x[i], p.y[i], p.z[i]};
            bool touched = false;
            NearColliders(pass, r, nearby).each(start, q, [&](std::uint32_t k) {
                const PlacedCollider& c = pass.colliders[k];
                SurfaceContact contact;
                if (!meets(c.bounds, start, q, r) || !find_contact(c, start, q, r, h, contact)) return false;
                const vec3 n = contact.normal;
                const float push = glm::dot(contact.position - q, n);
                vec3 to = contact.position;
                // Positional friction: the motion along the surface, relative to it.
                const vec3 along = slide(start, to, contact, h);
                const float length = glm::length(along);
                const float depth = greater(push, 0.0f);
                if (length <= c.static_friction * depth) {
                    to -= along;
                } else if (length > 0.0f) {
                    to -= along * lesser(1.0f, c.dynamic_friction * depth / length);
                }
                const float before = glm::dot(n, u - contact.surface_velocity);
                const bool impact = before < -pass.restitution_threshold || (p.flags[i] & kTeleported) != 0;
                if (impact && depth > 0.0f) {
                    p.tx[i] += n.x * depth, p.ty[i] += n.y * depth, p.tz[i] += n.z * depth;
                    p.flags[i] |= kTeleported;
                }
                if (scratch.collider[i] == 0) {
                    scratch.collider[i] = k + 1;
                    scratch.normal_speed[i] = before;
                }
                q = to;
                touched = true;
                return true;
            });
            if (touched) {
                p.x[i] = q.x, p.y[i] = q.y, p.z[i] = q.z;
                ++moved;
            }
        }
    });
    std::uint32_t moved = 0;
    for (std::uint32_t m : outs) moved += m;
    return moved;
}

namespace {

// The substep path's hit rule: one hit per particle per update, its
// strongest contact (the impact, not the resting contacts after it); ties
// keep the earlier substep.
void keep_strongest(const WorldContactScratch& scratch, std::uint32_t i, float inv_mass, vec3 q, vec3 n, float after,
                    ColliderId collider) {
    const float before = scratch.normal_speed[i];
    const float impulse = (after - before) / inv_mass;
    PendingHit& best = scratch.pending[i];
    if (!(impulse > 0.0f) || impulse < scratch.hit_threshold || !(impulse > best.impulse)) return;
    best.impulse = impulse;
    best.normal_speed = greater(-before, 0.0f);
    best.position = q;
    best.normal = n;
    best.collider = collider;
}

}  // namespace

std::uint32_t bounce_world(CollisionParticles& p, const WorldContactPass& pass, const WorldContactScratch& scratch,
                           TaskSystem& tasks) {
    const float h = p.dt;
    thread_local std::vector<std::uint32_t> outs;
    run_ranges(p.count, tasks, outs, [&](std::uint32_t begin, std::uint32_t end, std::uint32_t& count) {
        for (std::uint32_t i = begin; i < end; ++i) {
            const std::uint32_t k = scratch.collider[i];
            if (k == 0 || (p.dead != nullptr && p.dead[i] != 0)) continue;
            const PlacedCollider& c = pass.colliders[k - 1];
            const vec3 q{p.x[i], p.y[i], p.z[i]};
            const vec3 local = glm::inverse(c.q1) * (q - c.p1);
            const vec3 n = c.q1 * surface(c.shape, local).normal;
            const vec3 surface_velocity = h > 0.0f ? (q - (c.p0 + c.q0 * local)) / h : vec3{0.0f};
            vec3 v{p.vx[i], p.vy[i], p.vz[i]};
            const float now = glm::dot(n, v - surface_velocity);
            const float after = off_surface(scratch.normal_speed[i], now, c.restitution, pass.restitution_threshold);
            v += n * (after - now);
            if (scratch.pending != nullptr) keep_strongest(scratch, i, p.inv_mass[i], q, n, after, c.id);
            p.vx[i] = v.x, p.vy[i] = v.y, p.vz[i] = v.z;
            ++count;
        }
    });
    std::uint32_t count = 0;
    for (std::uint32_t c : outs) count += c;
    return count;
}

}  // namespace mote::detail
